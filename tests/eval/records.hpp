// What the eval library's tests share: a scratch folder, reading a file, and small hand-made
// episode records whose figures can be counted by hand.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "servotree/eval/config.hpp"

namespace servotree::eval_test {

/// An empty folder of the test's own under the build tree.
inline std::filesystem::path scratch(const std::string& name) {
  const std::filesystem::path p = std::filesystem::path(SERVOTREE_BINARY_DIR) / "test_eval_lib_tmp" / name;
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
}

inline std::string readText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// One step as `servotree run --result` reports it (docs/eval.md, "steps"): the demo of
/// `block` selected and `in_hand` carried; every field the rows and steps.csv read.
inline nlohmann::json step(int index, const std::string& verdict, const std::string& block, const std::string& in_hand,
                           int servo_steps, const std::string& failed_type = "", const std::string& reason = "") {
  return {{"step", index},
          {"in_hand", in_hand},
          {"selected_demo", block.empty() ? "" : block + "_demo"},
          {"selected_block", block},
          {"distance", "reprojection"},
          {"candidates", {{{"name", block + "_demo"}, {"object", block}, {"score", 0.25}},
                          {{"name", "other_demo"}, {"object", "other"}, {"score", nullptr}}}},
          {"servo_steps", servo_steps},
          {"ticks", 10 * servo_steps},
          {"failed_node", failed_type.empty() ? "" : failed_type + "_node"},
          {"failed_type", failed_type},
          {"reason", reason},
          {"verdict", verdict},
          {"select_wall_s", 0.5},
          {"wall_s", 2.0}};
}

/// The record of a finished episode of three blocks with `steps`, `inserted` of them in the box.
inline nlohmann::json episode(std::uint64_t seed, const std::string& variant, const std::vector<nlohmann::json>& steps,
                              int inserted, double wall_s = 60.0) {
  nlohmann::json result = {{"steps", steps},
                           {"inserted", inserted},
                           {"blocks", {"cube", "cylinder", "prism"}},
                           {"tree_status", inserted == 3 ? "SUCCESS" : "FAILURE"},
                           {"faults_fired", 0},
                           {"time_split_s", {{"total", 50.0}, {"physics", 30.0}, {"other", 20.0}}}};
  return {{"seed", seed}, {"variant", variant}, {"exit_status", inserted == 3 ? 0 : 1}, {"wall_s", wall_s},
          {"result", result}};
}

/// An evaluation of seeds 1-3 and variants a and b.
inline eval::EvalConfig config() {
  eval::EvalConfig c;
  c.tree = "/trees/shape_sorting.xml";
  c.tree_hash = "abc123";
  c.scene = "shape_sorting";
  c.seeds = {1, 2, 3};
  c.demos = "/pools/sorting";
  c.sets = {"weights=w.mlp"};
  c.variants = {{"a", {"distance=reprojection"}}, {"b", {"distance=random"}}};
  return c;
}

/// The hand-made evaluation's finished episodes, in the configuration's order (seed 3 of b
/// is not finished):
///   a: seed 1 inserts all three; seed 2's first step is not grasped (the servo gave up), the
///      others insert; seed 3's second block slips from the fingers.  first 2/3, all 1/3, 7/9 blocks.
///   b: seed 1's first step carries the wrong block into a hole (and stops); seed 2 inserts all.
///      first 1/2, all 1/2, 3/6 blocks.
inline std::vector<nlohmann::json> episodes() {
  return {
      episode(1, "a", {step(1, "inserted", "cube", "cube", 10), step(2, "inserted", "prism", "prism", 14),
                       step(3, "inserted", "cylinder", "cylinder", 8)}, 3),
      episode(1, "b", {step(1, "wrong_hole", "cube", "prism", 12)}, 0),
      episode(2, "a", {step(1, "not_grasped", "cube", "", 40, "ServoToFrame", "did not converge"),
                       step(2, "inserted", "cube", "cube", 16), step(3, "inserted", "prism", "prism", 12)}, 2),
      episode(2, "b", {step(1, "inserted", "prism", "prism", 20), step(2, "inserted", "cube", "cube", 10),
                       step(3, "inserted", "cylinder", "cylinder", 6)}, 3),
      episode(3, "a", {step(1, "inserted", "cube", "cube", 30),
                       step(2, "dropped", "prism", "prism", 22, "Insert", "dropped while carrying, at 0.31 m"),
                       step(3, "inserted", "cylinder", "cylinder", 10)}, 2),
  };
}

}  // namespace servotree::eval_test
