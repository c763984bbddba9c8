// BehaviorTreeFactory: the registry of node types and tree definitions, and the builder of Trees.
//   BehaviorTreeFactory factory;                        // built-in nodes are registered
//   factory.registerNodeType<MoveTo>("MoveTo");         // your own node
//   factory.registerBehaviorTreeFromFile("task.xml");
//   Tree tree = factory.createTree("MainTree");
//   tree.tickWhileRunning();
// Node plugins: a shared library with SERVOTREE_REGISTER_NODES(factory) { ... }, loaded by
// registerFromPlugin(). XML format: docs/trees.md.
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <vector>

#include "servotree/bt/action_node.hpp"
#include "servotree/bt/control_node.hpp"
#include "servotree/bt/decorator_node.hpp"
#include "servotree/bt/tree.hpp"

namespace servotree::bt {

/// Creates one node from its instance name and configuration (the builder may keep the config).
using NodeBuilder = std::function<TreeNode::Ptr(const std::string& name, NodeConfig config)>;

namespace detail {
template <typename T, typename = void>
struct HasProvidedPorts : std::false_type {};
template <typename T>
struct HasProvidedPorts<T, std::void_t<decltype(T::providedPorts())>> : std::true_type {};
template <typename T, typename = void>
struct HasChildrenRange : std::false_type {};
template <typename T>
struct HasChildrenRange<T, std::void_t<decltype(T::childrenRange())>> : std::true_type {};
template <typename T>
NodeType nodeTypeOf() {
  if constexpr (std::is_base_of_v<ConditionNode, T>) return NodeType::Condition;
  else if constexpr (std::is_base_of_v<ActionNodeBase, T>) return NodeType::Action;
  else if constexpr (std::is_base_of_v<DecoratorNode, T>) return NodeType::Decorator;
  else if constexpr (std::is_base_of_v<ControlNode, T>) return NodeType::Control;
  else return NodeType::Undefined;
}
}  // namespace detail

struct TreeRegistry;     // the parsed <BehaviorTree>s (engine-private)
struct DocumentSummary;  // what the last loaded document declared (engine-private)

class BehaviorTreeFactory {
 public:
  /// A factory with every built-in node type registered.
  BehaviorTreeFactory();
  ~BehaviorTreeFactory();
  BehaviorTreeFactory(const BehaviorTreeFactory&) = delete;
  BehaviorTreeFactory& operator=(const BehaviorTreeFactory&) = delete;

  /// Registers a node type; the ID must be new. Throws LogicError otherwise.
  void registerBuilder(TreeNodeManifest manifest, NodeBuilder builder);
  void unregisterBuilder(const std::string& id);

  /// Registers T (constructible from (name, config, extra...)); its ports come from
  /// T::providedPorts() if T has one, and a control node's allowed number of children from
  /// T::childrenRange() ({min, max}, max -1 for no limit) if it has one.
  template <typename T, typename... ExtraArgs>
  void registerNodeType(const std::string& id, ExtraArgs... extra) {
    static_assert(std::is_base_of_v<TreeNode, T>, "registerNodeType: T must derive from TreeNode");
    TreeNodeManifest manifest;
    manifest.type = detail::nodeTypeOf<T>();
    manifest.registration_id = id;
    if constexpr (detail::HasProvidedPorts<T>::value) manifest.ports = T::providedPorts();
    if constexpr (detail::HasChildrenRange<T>::value) {
      manifest.min_children = T::childrenRange().first;
      manifest.max_children = T::childrenRange().second;
    }
    registerBuilder(std::move(manifest), [extra...](const std::string& name, NodeConfig config) {
      return TreeNode::Ptr(new T(name, std::move(config), extra...));
    });
  }

  /// A synchronous action from a lambda: NodeStatus(TreeNode& self).
  void registerSimpleAction(const std::string& id, SimpleTickFunctor tick, PortsList ports = {});
  /// A condition from a lambda.
  void registerSimpleCondition(const std::string& id, SimpleTickFunctor tick, PortsList ports = {});

  /// Loads a node plugin (a shared library built with SERVOTREE_REGISTER_NODES) and lets it
  /// register its nodes. Throws RuntimeError naming the library and what failed.
  void registerFromPlugin(const std::filesystem::path& library);

  /// Names usable in scripts and enum ports, e.g. registerScriptingEnum("RED", 1).
  void registerScriptingEnum(const std::string& name, std::int64_t value);
  template <typename E>
  void registerScriptingEnums(std::initializer_list<std::pair<const char*, E>> values) {
    for (const auto& [name, value] : values) registerScriptingEnum(name, static_cast<std::int64_t>(value));
  }

  /// Reads every <BehaviorTree> (and <include>d file, and <TreeNodesModel>) of an XML file.
  /// Throws TreeLoadError naming the file and line.
  void registerBehaviorTreeFromFile(const std::filesystem::path& file);
  void registerBehaviorTreeFromText(const std::string& xml);
  /// IDs of the trees registered so far, sorted.
  std::vector<std::string> registeredBehaviorTrees() const;
  void clearRegisteredBehaviorTrees();
  /// The tree the last loaded document names in main_tree_to_execute (or its only tree);
  /// throws TreeLoadError if that document has several trees and names none.
  std::string mainTreeId() const;

  /// Instantiates tree `tree_id` with `blackboard` as its root blackboard.
  Tree createTree(const std::string& tree_id, Blackboard::Ptr blackboard = Blackboard::create());
  /// Reads one document (and its includes) and instantiates its main tree. The document's
  /// trees are not registered, so the same text can be loaded again; for subtrees from other
  /// files, register them and use createTree().
  Tree createTreeFromFile(const std::filesystem::path& file, Blackboard::Ptr blackboard = Blackboard::create());
  Tree createTreeFromText(const std::string& xml, Blackboard::Ptr blackboard = Blackboard::create());

  /// Every registered node type, by ID.
  const std::map<std::string, TreeNodeManifest>& manifests() const { return manifests_; }
  /// IDs of the node types registered by the engine itself.
  const std::vector<std::string>& builtinNodes() const { return builtin_ids_; }
  /// A <root><TreeNodesModel> document Groot2 imports (built-in nodes only if asked).
  std::string writeTreeNodesModelXML(bool include_builtin = false) const;

  // Used by the XML loader.
  const std::shared_ptr<EnumsTable>& enums() const { return enums_; }
  /// A node type's manifest and builder, looked up by ID in one hash probe; null if unknown.
  struct Registration {
    const TreeNodeManifest* manifest;
    NodeBuilder builder;
  };
  const Registration* findRegistration(const std::string& id) const {
    auto it = registrations_.find(id);
    return it == registrations_.end() ? nullptr : &it->second;
  }

 private:
  std::map<std::string, TreeNodeManifest> manifests_;
  std::unordered_map<std::string, Registration> registrations_;
  std::vector<std::string> builtin_ids_;
  std::shared_ptr<EnumsTable> enums_;
  std::unique_ptr<TreeRegistry> registry_;
  std::unique_ptr<DocumentSummary> last_document_;
  std::vector<std::string> loaded_plugins_;
};

/// Registers every built-in node type (controls, decorators, leaves) in `factory`.
void registerBuiltinNodes(BehaviorTreeFactory& factory);

}  // namespace servotree::bt

/// In a node plugin: SERVOTREE_REGISTER_NODES(factory) { factory.registerNodeType<MyNode>("MyNode"); }
#define SERVOTREE_REGISTER_NODES(factory_name) \
  extern "C" __attribute__((visibility("default"))) void servotree_register_nodes( \
      servotree::bt::BehaviorTreeFactory& factory_name)
