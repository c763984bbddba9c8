// Instantiating a registered tree: one node per element, one blackboard per SubTree instance,
// ports checked against the node's manifest, condition scripts parsed.
#pragma once

#include "servotree/bt/factory.hpp"
#include "tree_definition.hpp"

namespace servotree::bt::xml {

/// Builds tree `tree_id`; every error is a TreeLoadError at the element it is about.
Tree buildTree(const TreeRegistry& registry, const BehaviorTreeFactory& factory, const std::string& tree_id,
               Blackboard::Ptr blackboard);

}  // namespace servotree::bt::xml
