// `servotree validate TREE.xml`: load and instantiate a tree without ticking it.
#include <iostream>

#include "args.hpp"
#include "command.hpp"
#include "tree_loading.hpp"

namespace servotree::cli {
namespace {

int validateTree(const std::vector<std::string>& args) {
  std::string file, tree_id;
  std::vector<std::string> plugins;
  ArgParser parser("servotree validate TREE.xml [options]",
                   "Loads a tree file and builds the tree (node types, ports, scripts, subtrees)\n"
                   "without ticking it. Exit status: 0 valid, 2 invalid (FILE:LINE: what on stderr).");
  parser.positional("TREE.xml", &file, "the tree file");
  parser.option("--tree", &tree_id, "ID", "the <BehaviorTree> to check (default: main_tree_to_execute)");
  parser.repeated("--plugin", &plugins, "LIB.so", "load node types from a plugin");
  if (auto exit_code = parser.parseOrExit(args, "servotree validate")) return *exit_code;
  try {
    auto factory = makeFactory(plugins);
    const std::string id = loadTreeFile(*factory, file, tree_id);
    bt::Tree tree = factory->createTree(id);
    std::cout << file << ": OK, tree '" << id << "' has " << tree.nodeCount() << " nodes in "
              << tree.subtrees().size() << " tree instance(s)\n";
  } catch (const std::exception& e) {
    reportError(e);
    return kInvalidInput;
  }
  return kSuccess;
}

const bool registered = registerCommand({"validate", "check a tree file without running it", &validateTree});

}  // namespace
}  // namespace servotree::cli
