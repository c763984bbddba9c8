// What `run`, `validate` and `nodes` share: a factory with the user's plugins registered, and the one way load errors are reported ("FILE:LINE: what").
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "servotree/bt/factory.hpp"

namespace servotree::cli {

/// A factory with the built-in nodes, then each plugin of `plugins` loaded.
/// Throws servotree::bt::RuntimeError naming the plugin that failed.
std::unique_ptr<bt::BehaviorTreeFactory> makeFactory(const std::vector<std::string>& plugins);

/// Registers `file` and returns the ID to run: `requested` if given, else the main tree.
std::string loadTreeFile(bt::BehaviorTreeFactory& factory, const std::string& file, const std::string& requested);

/// Prints the message of an exception from loading or running a tree to stderr.
void reportError(const std::exception& error);

}  // namespace servotree::cli
