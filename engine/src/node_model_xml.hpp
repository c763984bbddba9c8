// One node type's entry in a <TreeNodesModel> (its kind, ID, ports and description), shared
// by the factory's model document and the tree the Groot2 publisher sends.
#pragma once

#include <tinyxml2.h>

#include "servotree/bt/tree_node.hpp"

namespace servotree::bt::detail {

/// Appends <Action ID="..."> (or Condition, Control, Decorator) with its ports to `model`.
void appendNodeModel(tinyxml2::XMLDocument& doc, tinyxml2::XMLElement& model, const TreeNodeManifest& manifest);

}  // namespace servotree::bt::detail
