// What one evaluation is (docs/eval.md): the tree, scene, seeds, pool, settings, variants and
// fault that make its episodes, stored as DIR/config.json so that a rerun resumes only the same
// evaluation and `eval merge` only joins shards of the same one.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace servotree::eval {

/// A named set of blackboard values (`--variant rep:distance=reprojection`).
struct Variant {
  std::string name;
  std::vector<std::string> sets;  ///< "key=value", applied after the evaluation's --set
};

struct Shard {
  int index = 1;  ///< 1..count
  int count = 1;
};

struct EvalConfig {
  std::string tree;       ///< absolute path
  std::string tree_id;    ///< --tree-id, empty: the file's main tree
  std::string tree_hash;  ///< of the tree file and the files it includes: a changed tree is another evaluation
  std::string scene;
  std::vector<std::uint64_t> seeds;
  std::string demos;  ///< absolute path of the pool; empty: the default pool
  std::vector<std::string> sets;
  std::vector<Variant> variants;  ///< never empty: one variant "default" when none was given
  std::string fault;
  std::string flow = "dis";
  std::string depth_noise = "off";  ///< run --depth-noise
  std::string colour_balance = "off";  ///< run --colour-balance
  std::vector<std::string> vary;    ///< run --vary NAME[:STRENGTH], in order
  bool features = false;  ///< --features: rows carry every candidate's distances; training.csv is written
  /// The pool's demos recorded in an evaluated scene ("circle_3 (seed 1003)"), run anyway with
  /// --allow-demo-scenes; empty in an honest evaluation (eval/demo_origins.hpp).
  std::vector<std::string> demos_from_evaluated_scenes;
  Shard shard;

  /// The episodes of the whole evaluation, seed-major: (seed, variant index).
  std::vector<std::pair<std::uint64_t, int>> allEpisodes() const;
  /// The episodes of this shard: every count-th of allEpisodes(), from index - 1.
  std::vector<std::pair<std::uint64_t, int>> shardEpisodes() const;

  nlohmann::json toJson() const;
  /// Throws std::invalid_argument "not an evaluation configuration: ..." when `j` is not one,
  /// naming the field that is missing or of the wrong type.
  static EvalConfig fromJson(const nlohmann::json& j);
};

/// The fields in which two configurations differ ("seeds", "variants", ...), shard included
/// only when `with_shard`.
std::vector<std::string> differences(const EvalConfig& a, const EvalConfig& b, bool with_shard);

}  // namespace servotree::eval
