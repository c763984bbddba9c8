#include "servotree/eval/summary.hpp"

#include <algorithm>
#include <cstdint>
#include <map>
#include <string>
#include <utility>

#include "servotree/eval/episode_record.hpp"
#include "servotree/eval/rows.hpp"
#include "servotree/eval/statistics.hpp"

namespace servotree::eval {
namespace {

nlohmann::json rate(long k, long n) {
  const Interval ci = wilson(k, n);
  return {{"successes", k}, {"episodes", n}, {"rate", n ? double(k) / double(n) : 0.0},
          {"wilson95_low", ci.low}, {"wilson95_high", ci.high}};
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

// The median of the episodes' wall times (the middle one, or the mean of the middle two); 0
// without episodes. The retries of a tree show in it without the pull of a few long episodes.
double medianWallSeconds(const std::vector<nlohmann::json>& episodes) {
  std::vector<double> walls;
  for (const nlohmann::json& e : episodes) walls.push_back(e.value("wall_s", 0.0));
  if (walls.empty()) return 0.0;
  std::sort(walls.begin(), walls.end());
  const std::size_t mid = walls.size() / 2;
  return walls.size() % 2 ? walls[mid] : (walls[mid - 1] + walls[mid]) / 2.0;
}

}  // namespace

nlohmann::json summarise(const EvalConfig& config, const std::vector<nlohmann::json>& rows,
                         const std::vector<nlohmann::json>& episodes) {
  nlohmann::json variants = nlohmann::json::array();
  nlohmann::json select_means = nlohmann::json::object();  // wall times stay out of the variants' figures
  double wall_total = 0;
  for (const nlohmann::json& e : episodes) wall_total += e.value("wall_s", 0.0);
  for (const Variant& variant : config.variants) {
    std::map<std::uint64_t, bool> all_inserted;  // per episode (seed)
    std::map<std::uint64_t, std::pair<long, long>> blocks;  // per episode: inserted, in the scene
    // Every episode of the variant counts, those with no step row (unfinished ones, a tree that
    // ended before its first step) as failures.
    long n = 0, unfinished = 0;
    for (const nlohmann::json& e : episodes) {
      if (e["variant"] != variant.name) continue;
      ++n;
      unfinished += isUnfinished(e);
    }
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
                        {"unfinished", unfinished},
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
          {"protocol", {{"demos_from_evaluated_scenes", config.demos_from_evaluated_scenes},
                        {"honest", config.demos_from_evaluated_scenes.empty()}}},
          {"timing", {{"episode_wall_s_total", wall_total},
                      {"episode_wall_s_mean", episodes.empty() ? 0.0 : wall_total / double(episodes.size())},
                      {"episode_wall_s_median", medianWallSeconds(episodes)},
                      {"episode_split_s_mean", meanTimeSplit(episodes)},
                      {"select_wall_s_mean", select_means}}}};
}

}  // namespace servotree::eval
