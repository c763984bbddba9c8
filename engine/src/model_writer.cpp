// The <TreeNodesModel> document Groot2 imports to know the node types and their ports.
#include <tinyxml2.h>

#include <algorithm>

#include "node_model_xml.hpp"
#include "servotree/bt/factory.hpp"

namespace servotree::bt {

namespace detail {

void appendNodeModel(tinyxml2::XMLDocument& doc, tinyxml2::XMLElement& model, const TreeNodeManifest& manifest) {
  auto* element = doc.NewElement(std::string(toString(manifest.type)).c_str());
  element->SetAttribute("ID", manifest.registration_id.c_str());
  for (const auto& [name, port] : manifest.ports) {
    const char* tag = port.direction() == PortDirection::INPUT    ? "input_port"
                      : port.direction() == PortDirection::OUTPUT ? "output_port"
                                                                  : "inout_port";
    auto* port_element = doc.NewElement(tag);
    port_element->SetAttribute("name", name.c_str());
    if (port.isStronglyTyped()) port_element->SetAttribute("type", port.typeName().c_str());
    if (port.defaultValue()) port_element->SetAttribute("default", port.defaultValue()->c_str());
    if (!port.description().empty()) port_element->SetText(port.description().c_str());
    element->InsertEndChild(port_element);
  }
  if (!manifest.description.empty()) {
    auto* metadata = doc.NewElement("MetadataFields");
    auto* item = doc.NewElement("Metadata");
    item->SetAttribute("description", manifest.description.c_str());
    metadata->InsertEndChild(item);
    element->InsertEndChild(metadata);
  }
  model.InsertEndChild(element);
}

}  // namespace detail

std::string BehaviorTreeFactory::writeTreeNodesModelXML(bool include_builtin) const {
  tinyxml2::XMLDocument doc;
  auto* root = doc.NewElement("root");
  root->SetAttribute("BTCPP_format", "4");
  doc.InsertFirstChild(root);
  auto* model = doc.NewElement("TreeNodesModel");
  root->InsertEndChild(model);
  for (const auto& [id, manifest] : manifests_) {
    const bool builtin = std::find(builtin_ids_.begin(), builtin_ids_.end(), id) != builtin_ids_.end();
    if ((builtin && !include_builtin) || manifest.type == NodeType::SubTree) continue;
    detail::appendNodeModel(doc, *model, manifest);
  }
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

}  // namespace servotree::bt
