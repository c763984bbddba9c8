#include "eval_report.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>

namespace servotree::cli::eval {
namespace {

namespace fs = std::filesystem;

// The step verdicts, in the order the summary lists them.
const std::vector<std::string> kVerdicts = {"inserted", "wrong_hole", "dropped", "not_grasped", "out_of_time"};
// The failure causes (docs/eval.md, "Failure causes"), in the order the failure plot stacks them.
const std::vector<std::string> kCauses = {"wrong_block",   "servo_failed",     "converged_off", "no_selection",
                                          "grasp_slipped", "forced_drop",      "insertion_missed", "out_of_time"};

// Why a step failed, from its row alone: what the simulator saw and which node gave up.
std::string causeOf(const nlohmann::json& r) {
  const std::string verdict = r["verdict"], in_hand = r["in_hand"], selected = r["selected_block"];
  const std::string type = r.value("failed_type", ""), reason = r["reason"];
  if (verdict == "inserted") return "";
  if (verdict == "out_of_time") return "out_of_time";
  if (!in_hand.empty() && !selected.empty() && in_hand != selected) return "wrong_block";
  if (verdict == "wrong_hole") return "insertion_missed";
  if (verdict == "dropped") {
    if (reason.find("dropped while carrying") != std::string::npos)
      return r["faults_fired"].get<int>() > 0 ? "forced_drop" : "grasp_slipped";
    return "insertion_missed";  // carried to the box and released, but not in it
  }
  // Never grasped: nothing selected, the fingers closed on nothing, or the servo gave up.
  if (type == "SelectDemo" || selected.empty()) return "no_selection";
  if (type == "Grasp") return "converged_off";
  return "servo_failed";
}

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string number(double value, int digits) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << value;
  return out.str();
}

std::string percent(double rate) { return number(100.0 * rate, 0) + " %"; }

nlohmann::json rate(long k, long n) {
  const Interval ci = wilson(k, n);
  return {{"successes", k}, {"episodes", n}, {"rate", n ? double(k) / double(n) : 0.0},
          {"wilson95_low", ci.low}, {"wilson95_high", ci.high}};
}

std::string scoresText(const nlohmann::json& candidates) {
  std::string text;
  for (const nlohmann::json& c : candidates)
    text += (text.empty() ? "" : ";") + c.value("name", "") + "=" +
            (c["score"].is_number() ? number(c["score"].get<double>(), 3) : std::string("inf"));
  return text;
}

void writeCsv(const fs::path& file, const std::vector<nlohmann::json>& rows) {
  static const std::vector<std::string> columns = {
      "seed", "variant", "step", "in_hand", "selected_demo", "selected_block", "distance", "scores", "servo_steps",
      "ticks", "failed_node", "reason", "verdict", "cause", "episode_inserted", "blocks", "tree_status", "faults_fired", "select_wall_s", "wall_s"};
  std::ostringstream out;
  for (std::size_t c = 0; c < columns.size(); ++c) out << (c ? "," : "") << columns[c];
  out << "\n";
  for (const nlohmann::json& r : rows) {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const std::string& name = columns[c];
      std::string text;
      if (name == "scores") text = scoresText(r["candidates"]);
      else if (name == "wall_s" || name == "select_wall_s") text = number(r.value(name, 0.0), 3);
      else if (r[name].is_string()) text = r[name].get<std::string>();
      else text = r[name].dump();
      out << (c ? "," : "") << csvField(text);
    }
    out << "\n";
  }
  writeAtomically(file, out.str());
}

void writeJsonLines(const fs::path& file, const std::vector<nlohmann::json>& rows) {
  std::ostringstream out;
  for (const nlohmann::json& r : rows) out << r.dump() << "\n";
  writeAtomically(file, out.str());
}

std::string markdown(const EvalConfig& config, const nlohmann::json& summary) {
  std::ostringstream md;
  md << "# Evaluation summary\n\n"
     << "Tree `" << fs::path(config.tree).filename().string() << "`, scene `" << config.scene << "`, "
     << config.seeds.size() << " seeds (" << config.seeds.front() << "-" << config.seeds.back() << "), pool `"
     << config.demos << "`" << (config.fault.empty() ? "" : ", fault `" + config.fault + "`") << ".\n\n"
     << "| variant | episodes | first block | 95 % interval | all blocks | 95 % interval |\n"
     << "|---|---|---|---|---|---|\n";
  for (const nlohmann::json& v : summary["variants"]) {
    const nlohmann::json &f = v["first_block"], &a = v["all_blocks"];
    md << "| " << v["name"].get<std::string>() << " | " << v["episodes"] << " | " << f["successes"] << "/"
       << f["episodes"] << " (" << percent(f["rate"]) << ") | " << percent(f["wilson95_low"]) << " - "
       << percent(f["wilson95_high"]) << " | " << a["successes"] << "/" << a["episodes"] << " (" << percent(a["rate"])
       << ") | " << percent(a["wilson95_low"]) << " - " << percent(a["wilson95_high"]) << " |\n";
  }
  md << "\nBlocks inserted at the end of the episodes, out of all blocks (the paper's \"all objects\" rate):\n\n"
     << "| variant | blocks inserted | 95 % interval |\n|---|---|---|\n";
  for (const nlohmann::json& v : summary["variants"]) {
    const nlohmann::json& b = v["blocks_inserted"];
    md << "| " << v["name"].get<std::string>() << " | " << b["successes"] << "/" << b["blocks"] << " ("
       << percent(b["rate"]) << ") | " << percent(b["wilson95_low"]) << " - " << percent(b["wilson95_high"]) << " |\n";
  }
  md << "\nStep verdicts (every step of every episode):\n\n| variant | steps |";
  for (const std::string& v : kVerdicts) md << " " << v << " |";
  md << "\n|---|---|";
  for (std::size_t i = 0; i < kVerdicts.size(); ++i) md << "---|";
  md << "\n";
  for (const nlohmann::json& v : summary["variants"]) {
    md << "| " << v["name"].get<std::string>() << " | " << v["steps"] << " |";
    for (const std::string& verdict : kVerdicts) md << " " << v["verdicts"][verdict] << " |";
    md << "\n";
  }
  md << "\nFailure causes of the failed steps (docs/eval.md, \"Failure causes\"):\n\n| variant |";
  for (const std::string& c : kCauses) md << " " << c << " |";
  md << "\n|---|";
  for (std::size_t i = 0; i < kCauses.size(); ++i) md << "---|";
  md << "\n";
  for (const nlohmann::json& v : summary["variants"]) {
    md << "| " << v["name"].get<std::string>() << " |";
    for (const std::string& c : kCauses) md << " " << v["causes"][c] << " |";
    md << "\n";
  }
  md << "\nMean servo steps per step index:\n\n| variant |";
  std::size_t longest = 0;
  for (const nlohmann::json& v : summary["variants"]) longest = std::max(longest, v["servo_steps_by_step"].size());
  for (std::size_t i = 1; i <= longest; ++i) md << " step " << i << " |";
  md << "\n|---|";
  for (std::size_t i = 0; i < longest; ++i) md << "---|";
  md << "\n";
  for (const nlohmann::json& v : summary["variants"]) {
    md << "| " << v["name"].get<std::string>() << " |";
    for (std::size_t i = 0; i < longest; ++i)
      md << " " << (i < v["servo_steps_by_step"].size() ? number(v["servo_steps_by_step"][i]["mean"], 0) + " (n " +
                                                             v["servo_steps_by_step"][i]["steps"].dump() + ")"
                                                       : std::string("-"))
         << " |";
    md << "\n";
  }
  const nlohmann::json& t = summary["timing"];
  md << "\nMean selection time (SelectDemo's view and ranking, per step with a selection):";
  for (const auto& [variant, seconds] : t["select_wall_s_mean"].items())
    md << " " << variant << " " << number(seconds, 3) << " s;";
  md << "\n";
  md << "\nWall time: " << number(t["episode_wall_s_mean"], 1) << " s per episode on average, "
     << number(t["episode_wall_s_total"].get<double>() / 60.0, 1) << " min of episodes in all.\n";
  const nlohmann::json& split = t["episode_split_s_mean"];
  if (split["episodes"].get<long>() > 0) {
    md << "\nWhere an episode's time goes (mean seconds per episode, inside its worker; docs/eval.md, \"Time "
          "split\"):\n\n| total | setup | physics | rendering | flow | fit | ranking | other |\n"
          "|---|---|---|---|---|---|---|---|\n|";
    for (const char* stage : {"total", "setup", "physics", "rendering", "flow", "fit", "ranking", "other"})
      md << " " << number(split.value(stage, 0.0), 2) << " |";
    md << "\n";
  }
  return md.str();
}

// The three plots, drawn by gnuplot from data files beside them.
std::string writePlots(const fs::path& dir, const nlohmann::json& summary) {
  const fs::path data = dir / "plots";
  fs::create_directories(data);
  std::ofstream success(data / "success.dat"), failures(data / "failures.dat"), servo(data / "servo_steps.dat");
  success << "# variant first first_low first_high all all_low all_high (percent)\n";
  // Header lines without '#': they name the columns for gnuplot's columnhead().
  failures << "variant";
  for (const std::string& c : kCauses) failures << " " << c;
  failures << "\n";
  servo << "step";
  for (const nlohmann::json& v : summary["variants"]) servo << " " << v["name"].get<std::string>();
  servo << "\n";
  std::size_t longest = 0;
  for (const nlohmann::json& v : summary["variants"]) {
    const nlohmann::json &f = v["first_block"], &a = v["all_blocks"];
    success << v["name"].get<std::string>();
    for (const nlohmann::json* r : {&f, &a})
      success << " " << 100.0 * (*r)["rate"].get<double>() << " " << 100.0 * (*r)["wilson95_low"].get<double>() << " "
              << 100.0 * (*r)["wilson95_high"].get<double>();
    success << "\n";
    failures << v["name"].get<std::string>();
    for (const std::string& cause : kCauses) failures << " " << v["causes"][cause];
    failures << "\n";
    longest = std::max(longest, v["servo_steps_by_step"].size());
  }
  for (std::size_t i = 0; i < longest; ++i) {
    servo << i + 1;
    for (const nlohmann::json& v : summary["variants"])
      servo << " " << (i < v["servo_steps_by_step"].size() ? number(v["servo_steps_by_step"][i]["mean"], 2) : "NaN");
    servo << "\n";
  }
  success.close();
  failures.close();
  servo.close();
  const std::size_t variants = summary["variants"].size();
  std::ofstream gp(data / "plots.gp");
  gp << "# Drawn by servotree eval; rerun with: gnuplot plots/plots.gp (in the evaluation folder)\n"
     << "set terminal pngcairo size 800,480 font 'sans,11'\n"
     << "set termoption noenhanced\nset datafile missing 'NaN'\nset key outside right top\nset grid ytics\n"
     << "set xtics rotate by -25 offset -1,0\n"  // variant names side by side would overlap
     << "set output 'success.png'\nset title 'Success per variant (95 % Wilson interval)'\n"
     << "set ylabel 'success (%)'\nset yrange [0:105]\nset style data histogram\n"
     << "set style histogram errorbars gap 2 lw 1.5\nset style fill solid 0.7 border -1\nset boxwidth 0.9\n"
     << "plot 'plots/success.dat' using 2:3:4:xtic(1) title 'first block', '' using 5:6:7 title 'all blocks'\n"
     << "set output 'failures.png'\nset title 'Failure causes per variant'\nset ylabel 'failed steps'\n"
     << "set yrange [0:*]\nset style histogram rowstacked\nset boxwidth 0.6\n"
     << "plot for [c=2:" << kCauses.size() + 1 << "] 'plots/failures.dat' using c:xtic(1) title columnhead(c)\n"
     << "set output 'servo_steps.png'\nset title 'Mean servo steps per step index'\nset style data linespoints\n"
     << "set xtics norotate offset 0,0\nset xlabel 'step'\nset ylabel 'servo steps'\nset xtics 1\nset yrange [0:*]\n"
     << "plot for [c=2:" << variants + 1 << "] 'plots/servo_steps.dat' using 1:c title columnhead(c) lw 2 pt 7\n";
  gp.close();
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0)
    return "gnuplot not found: no plots drawn (install Debian's gnuplot-nox, then run gnuplot plots/plots.gp in " +
           dir.string() + ")";
  const std::string command = "cd '" + dir.string() + "' && gnuplot plots/plots.gp > plots/gnuplot.log 2>&1";
  if (std::system(command.c_str()) != 0)
    return "gnuplot failed drawing the plots; see " + (data / "gnuplot.log").string();
  return "";
}

// The learned distance's training set: per step, the followed (selected) candidate's three
// distances and whether the step inserted its block. The other candidates were not followed, so
// whether following them would have succeeded is unknown; they are left out.
void writeTrainingSet(const fs::path& file, const std::vector<nlohmann::json>& rows) {
  std::ostringstream out;
  out << "# servotree eval --features: one line per step, the selected demo's distances; success = step inserted\n"
      << "point_quality_m,colour_quality,reprojection,success\n";
  out << std::setprecision(10);
  for (const nlohmann::json& r : rows) {
    if (!r.contains("features")) continue;
    for (const nlohmann::json& f : r["features"]) {
      if (f.value("name", "") != r.value("selected_demo", "") || !f["reprojection"].is_number()) continue;
      out << f["point_quality_m"].get<double>() << "," << f["colour_quality"].get<double>() << ","
          << f["reprojection"].get<double>() << "," << (r["verdict"] == "inserted" ? 1 : 0) << "\n";
    }
  }
  writeAtomically(file, out.str());
}

}  // namespace

Interval wilson(long successes, long n) {
  if (n <= 0) return {};
  const double z = 1.959963984540054, p = double(successes) / double(n), z2 = z * z, nn = double(n);
  const double centre = (p + z2 / (2 * nn)) / (1 + z2 / nn);
  const double half = z / (1 + z2 / nn) * std::sqrt(p * (1 - p) / nn + z2 / (4 * nn * nn));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

fs::path episodeFile(const fs::path& dir, const std::string& variant, std::uint64_t seed) {
  return dir / "episodes" / variant / (std::to_string(seed) + ".json");
}

nlohmann::json readEpisode(const fs::path& dir, const std::string& variant, std::uint64_t seed) {
  std::ifstream in(episodeFile(dir, variant, seed));
  if (!in) return nullptr;
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object() || j.value("variant", "") != variant || j.value("seed", std::uint64_t(0)) != seed ||
      !j.contains("result") || !j["result"].contains("steps") || !j["result"]["steps"].is_array())
    return nullptr;
  return j;
}

void writeAtomically(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  const fs::path tmp = file.parent_path() / ("." + file.filename().string() + ".tmp-" + std::to_string(::getpid()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) throw std::runtime_error(tmp.string() + ": cannot write");
  }
  std::error_code ec;
  fs::rename(tmp, file, ec);
  if (ec) throw std::runtime_error(file.string() + ": cannot rename the finished file into place: " + ec.message());
}

std::vector<nlohmann::json> rowsOf(const EvalConfig& config, const std::vector<nlohmann::json>& episodes) {
  std::vector<nlohmann::json> rows;
  for (const nlohmann::json& e : episodes) {
    const nlohmann::json& result = e["result"];
    for (const nlohmann::json& step : result["steps"]) {
      nlohmann::json row = {{"seed", e["seed"]}, {"variant", e["variant"]}};
      for (auto it = step.begin(); it != step.end(); ++it) row[it.key()] = it.value();
      row["episode_inserted"] = result.value("inserted", 0);
      row["blocks"] = result.contains("blocks") ? result["blocks"].size() : 0;
      row["tree_status"] = result.value("tree_status", "");
      row["faults_fired"] = result.value("faults_fired", 0);
      row["cause"] = causeOf(row);
      rows.push_back(row);
    }
  }
  (void)config;
  return rows;
}

// The mean of the episodes' time splits (`servotree run`'s result, "time_split_s"), stage by
// stage; episodes recorded before the split existed are left out of it.
nlohmann::json meanTimeSplit(const std::vector<nlohmann::json>& episodes) {
  std::map<std::string, double> sum;
  long count = 0;
  for (const nlohmann::json& e : episodes) {
    if (!e.contains("result") || !e["result"].contains("time_split_s")) continue;
    ++count;
    for (const auto& [stage, seconds] : e["result"]["time_split_s"].items()) sum[stage] += seconds.get<double>();
  }
  nlohmann::json mean = {{"episodes", count}};
  for (const auto& [stage, seconds] : sum) mean[stage] = seconds / double(count);
  return mean;
}

nlohmann::json summarise(const EvalConfig& config, const std::vector<nlohmann::json>& rows,
                         const std::vector<nlohmann::json>& episodes) {
  nlohmann::json variants = nlohmann::json::array();
  nlohmann::json select_means = nlohmann::json::object();  // wall times stay out of the variants' figures
  double wall_total = 0;
  for (const nlohmann::json& e : episodes) wall_total += e.value("wall_s", 0.0);
  for (const Variant& variant : config.variants) {
    std::map<std::uint64_t, bool> all_inserted;  // per episode (seed)
    std::map<std::uint64_t, std::pair<long, long>> blocks;  // per episode: inserted, in the scene
    long first = 0, steps = 0;
    std::map<std::string, long> verdicts, causes;
    for (const std::string& v : kVerdicts) verdicts[v] = 0;
    for (const std::string& c : kCauses) causes[c] = 0;
    std::vector<std::pair<double, long>> servo;  // per step index: sum, count
    double select_s = 0;
    long selections = 0;
    for (const nlohmann::json& r : rows) {
      if (r["variant"] != variant.name) continue;
      const std::uint64_t seed = r["seed"];
      all_inserted[seed] = r["episode_inserted"] == r["blocks"];
      blocks[seed] = {r["episode_inserted"].get<long>(), r["blocks"].get<long>()};
      const long step = r["step"];
      first += step == 1 && r["verdict"] == "inserted";
      ++steps;
      ++verdicts[r["verdict"].get<std::string>()];
      if (!r["selected_demo"].get<std::string>().empty()) {
        select_s += r.value("select_wall_s", 0.0);
        ++selections;
      }
      if (!r["cause"].get<std::string>().empty()) ++causes[r["cause"].get<std::string>()];
      if (servo.size() < std::size_t(step)) servo.resize(std::size_t(step));
      servo[std::size_t(step - 1)].first += r["servo_steps"].get<double>();
      ++servo[std::size_t(step - 1)].second;
    }
    long all = 0;
    for (const auto& [seed, ok] : all_inserted) all += ok;
    const long n = long(all_inserted.size());
    long blocks_in = 0, blocks_all = 0;
    for (const auto& [seed, b] : blocks) {
      blocks_in += b.first;
      blocks_all += b.second;
    }
    nlohmann::json per_block = rate(blocks_in, blocks_all);
    per_block["blocks"] = per_block["episodes"];
    per_block.erase("episodes");
    nlohmann::json by_step = nlohmann::json::array();
    for (const auto& [sum, count] : servo)
      by_step.push_back({{"steps", count}, {"mean", count ? sum / double(count) : 0.0}});
    variants.push_back({{"name", variant.name},
                        {"sets", variant.sets},
                        {"episodes", n},
                        {"first_block", rate(first, n)},
                        {"all_blocks", rate(all, n)},
                        {"blocks_inserted", per_block},
                        {"steps", steps},
                        {"verdicts", verdicts},
                        {"causes", causes},
                        {"servo_steps_by_step", by_step}});
    select_means[variant.name] = selections ? select_s / double(selections) : 0.0;
  }
  return {{"variants", variants},
          {"episodes", episodes.size()},
          {"timing", {{"episode_wall_s_total", wall_total},
                      {"episode_wall_s_mean", episodes.empty() ? 0.0 : wall_total / double(episodes.size())},
                      {"episode_split_s_mean", meanTimeSplit(episodes)},
                      {"select_wall_s_mean", select_means}}}};
}

std::string writeReport(const fs::path& dir, const EvalConfig& config, const std::vector<nlohmann::json>& episodes) {
  const std::vector<nlohmann::json> rows = rowsOf(config, episodes);
  const nlohmann::json summary = summarise(config, rows, episodes);
  writeCsv(dir / "steps.csv", rows);
  writeJsonLines(dir / "steps.jsonl", rows);
  writeAtomically(dir / "summary.json", summary.dump(2) + "\n");
  writeAtomically(dir / "summary.md", markdown(config, summary));
  if (config.features) writeTrainingSet(dir / "training.csv", rows);
  return writePlots(dir, summary);
}

}  // namespace servotree::cli::eval
