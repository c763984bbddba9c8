// Reading tree XML into a TreeRegistry: documents, <include>s, <BehaviorTree>s and the
// SubTree models of <TreeNodesModel>. Instantiation is in tree_builder.hpp.
#pragma once

#include <filesystem>
#include <string>

#include "servotree/bt/factory.hpp"
#include "tree_definition.hpp"

namespace servotree::bt::xml {

/// The ID a node element stands for: its tag, or its ID attribute in the explicit
/// <Action ID="..."/> form. Throws TreeLoadError if that form has no ID.
std::string nodeIdOf(const tinyxml2::XMLElement& element, const std::string& file);

/// Reads one XML document given as `text`. `file` names it in messages; `base_dir` is where
/// relative <include> paths start. Checks node IDs and child counts against `factory`.
DocumentSummary loadDocument(TreeRegistry& registry, const BehaviorTreeFactory& factory,
                             const std::string& text, const std::string& file,
                             const std::filesystem::path& base_dir);

/// Reads a whole file; TreeLoadError if it cannot be read.
std::string readFile(const std::filesystem::path& path, const std::string& included_from = {}, int line = 0);

}  // namespace servotree::bt::xml
