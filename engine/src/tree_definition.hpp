// What the factory keeps of the XML it has read: each <BehaviorTree> (with the document that
// holds it) and the SubTree port models from <TreeNodesModel>. Private to the engine.
#pragma once

#include <tinyxml2.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "servotree/bt/ports.hpp"

namespace servotree::bt {

struct TreeDefinition {
  std::string id;
  std::string file;  ///< where it was read from ("<string>" for text)
  int line = 0;
  std::shared_ptr<tinyxml2::XMLDocument> document;  ///< keeps `element` alive
  const tinyxml2::XMLElement* element = nullptr;    ///< the <BehaviorTree> element
};

/// A SubTree's ports as declared in a <TreeNodesModel>.
struct SubtreeModel {
  std::string file;
  int line = 0;
  PortsList ports;
};

struct TreeRegistry {
  std::map<std::string, std::shared_ptr<TreeDefinition>> trees;
  std::map<std::string, SubtreeModel> subtree_models;
};

/// What one top-level document (with its includes) declared.
struct DocumentSummary {
  std::string file;
  int root_line = 0;
  std::string main_tree;               ///< main_tree_to_execute, or the only tree
  std::vector<std::string> tree_ids;   ///< trees defined in the top-level document itself
};

}  // namespace servotree::bt
