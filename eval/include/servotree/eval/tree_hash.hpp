// The tree's fingerprint in an evaluation's configuration: a tree file edited between two runs
// makes them two evaluations, so their episodes never mix.
#pragma once

#include <string>

namespace servotree::eval {

/// Hash (hex; FNV-1a, 64 bit) of the tree file's name and text and of every file it includes
/// (`<include path="...">`), recursively, each file once.
std::string hashTreeFiles(const std::string& tree_file);

}  // namespace servotree::eval
