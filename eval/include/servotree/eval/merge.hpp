// `servotree eval merge` (docs/eval.md, "Shards and merging"): the shards of one evaluation,
// each run into a folder of its own with --shard I/N, joined into one folder whose rows,
// summary and plots are exactly those of an unsharded run.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "servotree/eval/config.hpp"

namespace servotree::eval {

/// The shards to merge, read from their folders.
struct Shards {
  std::vector<std::string> dirs;    ///< the shards' folders, as given
  std::vector<EvalConfig> configs;  ///< their configurations, in the same order
  EvalConfig merged;                ///< the whole evaluation: theirs, shard 1/1

  /// The N of the shards' I/N (fewer than N shards merge into a result of their episodes only).
  int count() const { return configs.empty() ? 0 : configs.front().shard.count; }
};

/// Reads the shards' configurations and checks that they can be merged: the same evaluation
/// (but for the shard), the same N, no shard twice, every episode finished. False with `error`
/// (naming the folder) otherwise.
bool readShards(const std::vector<std::string>& dirs, Shards& shards, std::string& error);

/// Copies every shard's episode records into `dir` (claimed for shards.merged). Throws
/// std::runtime_error when a record cannot be written.
void copyEpisodes(const Shards& shards, const std::filesystem::path& dir);

}  // namespace servotree::eval
