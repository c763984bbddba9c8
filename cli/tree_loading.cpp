#include "tree_loading.hpp"

#include <algorithm>
#include <iostream>

#include "servotree/nodes/register.hpp"
#include "servotree/nodes/task_plugin.hpp"

namespace servotree::cli {

std::unique_ptr<bt::BehaviorTreeFactory> makeFactory(const std::vector<std::string>& plugins,
                                                     nodes::TaskContextPtr context) {
  auto factory = std::make_unique<bt::BehaviorTreeFactory>();
  if (!context) context = std::make_shared<nodes::TaskContext>();
  nodes::registerTaskNodes(*factory, context);
  for (const auto& plugin : plugins) nodes::loadTaskPlugin(*factory, plugin, context);
  return factory;
}

std::string loadTreeFile(bt::BehaviorTreeFactory& factory, const std::string& file, const std::string& requested) {
  factory.registerBehaviorTreeFromFile(file);
  if (requested.empty()) return factory.mainTreeId();
  const auto trees = factory.registeredBehaviorTrees();
  if (std::find(trees.begin(), trees.end(), requested) == trees.end()) {
    std::string known;
    for (const auto& id : trees) known += (known.empty() ? "" : ", ") + id;
    throw bt::TreeLoadError(file, 0, "--tree " + requested + ": no such tree (trees: " + known + ")");
  }
  return requested;
}

void reportError(const std::exception& error) { std::cerr << error.what() << "\n"; }

std::set<std::string> treeBlackboardKeys(const std::string& file, const std::string& tree_id) {
  auto factory = makeFactory({});
  const std::string id = loadTreeFile(*factory, file, tree_id);
  auto blackboard = bt::Blackboard::create();
  const bt::Tree tree = factory->createTree(id, blackboard);
  const std::vector<std::string> keys = blackboard->getKeys();
  return {keys.begin(), keys.end()};
}

}  // namespace servotree::cli
