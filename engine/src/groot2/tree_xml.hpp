// The instantiated tree as Groot2 asks for it: every tree instance as a <BehaviorTree> whose
// nodes carry their uid (`_uid`, the key of the status buffer) and SubTree nodes and instances
// their path (`_fullpath`), then a <TreeNodesModel> of the node types used.
#pragma once

#include <string>

#include "servotree/bt/tree.hpp"

namespace servotree::bt::groot2 {

/// The XML document Groot2 expects in the reply to a full-tree request.
std::string instantiatedTreeXml(const Tree& tree);

/// The name Groot2 uses for a tree instance in blackboard requests: its path, or its tree ID
/// for the main tree.
std::string instanceName(const Tree::Subtree& subtree);

}  // namespace servotree::bt::groot2
