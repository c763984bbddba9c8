// The command-line texts that make an evaluation's configuration (`servotree eval --seeds
// --variant --shard --set`), read into its fields; each error names the option and its text.
#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "servotree/eval/config.hpp"

namespace servotree::eval {

/// The options of `servotree eval` that name files and lists, as typed.
struct EvalOptions {
  std::string tree, seeds, demos, out, jobs = "1", shard = "1/1";
  std::vector<std::string> variants;  ///< every --variant, in order
};

/// Checks `options` in this order, stopping at the first wrong one with `error` set: --tree,
/// --scene (config.scene), --seeds, --demos and --out all given; the tree file exists
/// (config.tree becomes its absolute path, config.tree_hash its hash); the seeds; the pool
/// folder exists (config.demos, absolute); -j a number of workers from 1 to 64 (`jobs`); the
/// shard. The variants are left to parseVariants().
bool readOptions(const EvalOptions& options, EvalConfig& config, int& jobs, std::string& error);

/// "A-B" (both included), "A,B,C" or a mix ("1000-1049,1100") as util::parseSeedList reads it;
/// false with `error` set ("--seeds 'TEXT': " and what is wrong).
bool parseSeeds(const std::string& text, std::vector<std::uint64_t>& seeds, std::string& error);
/// "NAME:key=value,key=value"; false with `error` set.
bool parseVariant(const std::string& text, Variant& variant, std::string& error);
/// Every --variant text in order, a name given twice refused; one variant "default" when
/// `texts` is empty. False with `error` set.
bool parseVariants(const std::vector<std::string>& texts, std::vector<Variant>& variants, std::string& error);
/// "I/N" with 1 <= I <= N; false with `error` set.
bool parseShard(const std::string& text, Shard& shard, std::string& error);
/// The key of "key=value"; empty if there is no '='.
std::string settingKey(const std::string& setting);

/// The first of the configuration's --set and --variant values (in that order) that is not
/// key=value or whose key is not one of `keys` (the root blackboard keys the tree reads): the
/// message saying so, listing `keys`; empty when every value is fine.
std::string unknownSetting(const EvalConfig& config, const std::set<std::string>& keys);

}  // namespace servotree::eval
