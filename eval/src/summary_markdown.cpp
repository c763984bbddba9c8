#include "summary_markdown.hpp"

#include <algorithm>
#include <filesystem>
#include <ostream>
#include <sstream>
#include <vector>

#include "servotree/eval/rows.hpp"
#include "text.hpp"

namespace servotree::eval {
namespace {

std::string percent(double rate) { return fixed(100.0 * rate, 0) + " %"; }

// The header cells of a table's count columns `names`, after its `leading` columns, and the
// line under the header.
void countHeader(std::ostream& md, const std::vector<std::string>& names, int leading) {
  for (const std::string& name : names) md << " " << name << " |";
  md << "\n|";
  for (std::size_t i = 0; i < std::size_t(leading) + names.size(); ++i) md << "---|";
  md << "\n";
}

// The count cells of one row: `counts[name]` for each of `names`.
void countCells(std::ostream& md, const nlohmann::json& counts, const std::vector<std::string>& names) {
  for (const std::string& name : names) md << " " << counts[name] << " |";
  md << "\n";
}

}  // namespace

std::string summaryMarkdown(const EvalConfig& config, const nlohmann::json& summary) {
  std::ostringstream md;
  md << "# Evaluation summary\n\n"
     << "Tree `" << std::filesystem::path(config.tree).filename().string() << "`, scene `" << config.scene << "`, "
     << config.seeds.size() << " seeds (" << config.seeds.front() << "-" << config.seeds.back() << "), pool `"
     << config.demos << "`" << (config.fault.empty() ? "" : ", fault `" + config.fault + "`") << ".\n\n";
  if (!config.demos_from_evaluated_scenes.empty())
    md << "**Not an honest figure:** " << config.demos_from_evaluated_scenes.size()
       << " demo(s) of the pool come from scenes scored here (run with --allow-demo-scenes; config.json lists "
          "them).\n\n";
  md << "| variant | episodes | first block | 95 % interval | all blocks | 95 % interval |\n"
     << "|---|---|---|---|---|---|\n";
  for (const nlohmann::json& v : summary["variants"]) {
    const nlohmann::json &f = v["first_block"], &a = v["all_blocks"];
    md << "| " << v["name"].get<std::string>() << " | " << v["episodes"] << " | " << f["successes"] << "/"
       << f["episodes"] << " (" << percent(f["rate"]) << ") | " << percent(f["wilson95_low"]) << " - "
       << percent(f["wilson95_high"]) << " | " << a["successes"] << "/" << a["episodes"] << " (" << percent(a["rate"])
       << ") | " << percent(a["wilson95_low"]) << " - " << percent(a["wilson95_high"]) << " |\n";
  }
  for (const nlohmann::json& v : summary["variants"])
    if (v.value("unfinished", 0L) > 0)
      md << "\n" << v["name"].get<std::string>() << ": " << v["unfinished"]
         << " episode(s) did not finish (a crash, no readable result or the time limit; each counted as a failure, "
            "its log under logs/).\n";
  md << "\nBlocks inserted at the end of the episodes, out of all blocks (the paper's \"all objects\" rate):\n\n"
     << "| variant | blocks inserted | 95 % interval |\n|---|---|---|\n";
  for (const nlohmann::json& v : summary["variants"]) {
    const nlohmann::json& b = v["blocks_inserted"];
    md << "| " << v["name"].get<std::string>() << " | " << b["successes"] << "/" << b["blocks"] << " ("
       << percent(b["rate"]) << ") | " << percent(b["wilson95_low"]) << " - " << percent(b["wilson95_high"]) << " |\n";
  }
  md << "\nStep verdicts (every step of every episode):\n\n| variant | steps |";
  countHeader(md, kVerdicts, 2);
  for (const nlohmann::json& v : summary["variants"]) {
    md << "| " << v["name"].get<std::string>() << " | " << v["steps"] << " |";
    countCells(md, v["verdicts"], kVerdicts);
  }
  md << "\nFailure causes of the failed steps (docs/eval.md, \"Failure causes\"):\n\n| variant |";
  countHeader(md, kCauses, 1);
  for (const nlohmann::json& v : summary["variants"]) {
    md << "| " << v["name"].get<std::string>() << " |";
    countCells(md, v["causes"], kCauses);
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
      md << " " << (i < v["servo_steps_by_step"].size() ? fixed(v["servo_steps_by_step"][i]["mean"], 0) + " (n " +
                                                             v["servo_steps_by_step"][i]["steps"].dump() + ")"
                                                       : std::string("-"))
         << " |";
    md << "\n";
  }
  const nlohmann::json& t = summary["timing"];
  md << "\nMean selection time (SelectDemo's view and ranking, per step with a selection):";
  for (const auto& [variant, seconds] : t["select_wall_s_mean"].items())
    md << " " << variant << " " << fixed(seconds, 3) << " s;";
  md << "\n";
  md << "\nWall time: " << fixed(t["episode_wall_s_mean"], 1) << " s per episode on average (median "
     << fixed(t.value("episode_wall_s_median", 0.0), 1) << " s), "
     << fixed(t["episode_wall_s_total"].get<double>() / 60.0, 1) << " min of episodes in all.\n";
  const nlohmann::json& split = t["episode_split_s_mean"];
  if (split["episodes"].get<long>() > 0) {
    md << "\nWhere an episode's time goes (mean seconds per episode, inside its worker; docs/eval.md, \"Time "
          "split\"):\n\n| total | setup | physics | rendering | flow | fit | ranking | other |\n"
          "|---|---|---|---|---|---|---|---|\n|";
    for (const char* stage : {"total", "setup", "physics", "rendering", "flow", "fit", "ranking", "other"})
      md << " " << fixed(split.value(stage, 0.0), 2) << " |";
    md << "\n";
  }
  return md.str();
}

}  // namespace servotree::eval
