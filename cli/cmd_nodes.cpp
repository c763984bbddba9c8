// `servotree nodes`: the registered node types and their ports, as text or as a Groot2 model.
#include <iostream>

#include "args.hpp"
#include "command.hpp"
#include "tree_loading.hpp"

namespace servotree::cli {
namespace {

int listNodes(const std::vector<std::string>& args) {
  std::vector<std::string> plugins;
  bool xml = false, all = false;
  ArgParser parser("servotree nodes [--plugin LIB.so]... [--xml [--all]]",
                   "Lists the registered node types with their ports. --xml writes a <TreeNodesModel>\n"
                   "document that Groot2 imports (non-built-in nodes, or all with --all).");
  parser.repeated("--plugin", &plugins, "LIB.so", "load node types from a plugin");
  parser.flag("--xml", &xml, "write a Groot2 <TreeNodesModel> document");
  parser.flag("--all", &all, "with --xml: include the built-in nodes");
  if (auto exit_code = parser.parseOrExit(args, "servotree nodes")) return *exit_code;
  std::unique_ptr<bt::BehaviorTreeFactory> factory;
  try {
    factory = makeFactory(plugins);
  } catch (const std::exception& e) {
    reportError(e);
    return kInvalidInput;
  }
  if (xml) {
    std::cout << factory->writeTreeNodesModelXML(all);
    return kSuccess;
  }
  for (const auto& [id, manifest] : factory->manifests()) {
    std::cout << id << " (" << manifest.type << ")\n";
    for (const auto& [name, port] : manifest.ports) {
      std::cout << "    " << bt::toString(port.direction()) << " " << name << " : " << port.typeName();
      if (port.defaultValue()) std::cout << " = " << *port.defaultValue();
      if (!port.description().empty()) std::cout << "  -- " << port.description();
      std::cout << "\n";
    }
  }
  return kSuccess;
}

const bool registered = registerCommand({"nodes", "list the node types and their ports", &listNodes});

}  // namespace
}  // namespace servotree::cli
