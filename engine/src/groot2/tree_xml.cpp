// Writes the instantiated tree for Groot2 (see tree_xml.hpp).
#include "groot2/tree_xml.hpp"

#include <tinyxml2.h>

#include <map>

#include "node_model_xml.hpp"
#include "servotree/bt/control_node.hpp"
#include "servotree/bt/subtree_node.hpp"

namespace servotree::bt::groot2 {
namespace {

using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

class Writer {
 public:
  explicit Writer(XMLDocument& doc) : doc_(doc) {}

  /// Writes `node` and its children under `parent`; a SubTree's content is its own instance.
  void node(const TreeNode& node, XMLElement& parent) {
    XMLElement* element = doc_.NewElement(node.registrationName().c_str());
    element->SetAttribute("name", node.name().c_str());
    element->SetAttribute("_uid", node.uid());
    const NodeConfig& config = node.config();
    for (const auto& [port, value] : config.input_ports) element->SetAttribute(port.c_str(), value.c_str());
    for (const auto& [port, value] : config.output_ports)
      if (!config.input_ports.count(port)) element->SetAttribute(port.c_str(), value.c_str());
    for (const auto& [condition, code] : config.pre_conditions)
      element->SetAttribute(std::string(attributeName(condition)).c_str(), code.c_str());
    for (const auto& [condition, code] : config.post_conditions)
      element->SetAttribute(std::string(attributeName(condition)).c_str(), code.c_str());
    if (config.manifest) used_[config.manifest->registration_id] = config.manifest;
    parent.InsertEndChild(element);

    if (const auto* subtree = dynamic_cast<const SubTreeNode*>(&node)) {
      element->SetAttribute("ID", subtree->subtreeId().c_str());
      element->SetAttribute("_fullpath", node.fullPath().c_str());
      return;
    }
    if (const auto* control = dynamic_cast<const ControlNode*>(&node)) {
      for (const TreeNode* child : control->children()) this->node(*child, *element);
    } else if (const auto* decorator = dynamic_cast<const DecoratorNode*>(&node)) {
      if (decorator->child()) this->node(*decorator->child(), *element);
    }
  }

  void models(XMLElement& root) {
    XMLElement* model = doc_.NewElement("TreeNodesModel");
    for (const auto& [id, manifest] : used_)
      if (manifest->type != NodeType::SubTree) detail::appendNodeModel(doc_, *model, *manifest);
    root.InsertEndChild(model);
  }

 private:
  XMLDocument& doc_;
  std::map<std::string, const TreeNodeManifest*> used_;
};

}  // namespace

std::string instanceName(const Tree::Subtree& subtree) {
  return subtree.instance_path.empty() ? subtree.tree_id : subtree.instance_path;
}

std::string instantiatedTreeXml(const Tree& tree) {
  XMLDocument doc;
  XMLElement* root = doc.NewElement("root");
  root->SetAttribute("BTCPP_format", "4");
  doc.InsertFirstChild(root);
  Writer writer(doc);
  for (const Tree::Subtree& subtree : tree.subtrees()) {
    XMLElement* element = doc.NewElement("BehaviorTree");
    element->SetAttribute("ID", subtree.tree_id.c_str());
    element->SetAttribute("_fullpath", subtree.instance_path.c_str());
    root->InsertEndChild(element);
    if (!subtree.nodes.empty()) writer.node(*subtree.nodes.front(), *element);
  }
  if (!tree.subtrees().empty()) root->SetAttribute("main_tree_to_execute", tree.subtrees().front().tree_id.c_str());
  writer.models(*root);
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

}  // namespace servotree::bt::groot2
