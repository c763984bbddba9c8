// What `run`, `validate` and `nodes` share: a factory with the user's plugins registered, and the one way load errors are reported ("FILE:LINE: what").
#pragma once

#include <memory>
#include <set>
#include <string>
#include <vector>

#include "servotree/bt/factory.hpp"
#include "servotree/nodes/task_context.hpp"

namespace servotree::cli {

/// A factory with the built-in nodes and the task nodes bound to `context` (an empty context when
/// none is given: the trees load and validate, and a task node fails when ticked without a
/// robot), then each plugin of `plugins` loaded (task plugins get the same context). Throws
/// servotree::bt::RuntimeError naming the plugin that failed.
std::unique_ptr<bt::BehaviorTreeFactory> makeFactory(const std::vector<std::string>& plugins,
                                                     nodes::TaskContextPtr context = nullptr);

/// Registers `file` and returns the ID to run: `requested` if given, else the main tree.
std::string loadTreeFile(bt::BehaviorTreeFactory& factory, const std::string& file, const std::string& requested);

/// The root blackboard keys the ports of tree `tree_id` of `file` read or write (a SubTree's
/// remapped ports included). Throws as loadTreeFile() does.
std::set<std::string> treeBlackboardKeys(const std::string& file, const std::string& tree_id);

/// Prints the message of an exception from loading or running a tree to stderr.
void reportError(const std::exception& error);

}  // namespace servotree::cli
