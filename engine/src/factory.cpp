// BehaviorTreeFactory: node registry, tree documents, plugins, and creating Trees.
#include "servotree/bt/factory.hpp"

#include <dlfcn.h>

#include <algorithm>

#include "servotree/bt/subtree_node.hpp"
#include "suggest.hpp"
#include "tree_builder.hpp"
#include "tree_definition.hpp"
#include "xml_loader.hpp"

namespace servotree::bt {

BehaviorTreeFactory::BehaviorTreeFactory()
    : enums_(std::make_shared<EnumsTable>()),
      registry_(std::make_unique<TreeRegistry>()),
      last_document_(std::make_unique<DocumentSummary>()) {
  TreeNodeManifest subtree;
  subtree.type = NodeType::SubTree;
  subtree.registration_id = "SubTree";
  subtree.description = "Runs the <BehaviorTree> named by ID with a blackboard of its own.";
  registerBuilder(std::move(subtree), [](const std::string& name, NodeConfig config) {
    return TreeNode::Ptr(new SubTreeNode(name, std::move(config)));
  });
  registerBuiltinNodes(*this);
  for (const auto& [id, manifest] : manifests_) builtin_ids_.push_back(id);
}

BehaviorTreeFactory::~BehaviorTreeFactory() = default;

void BehaviorTreeFactory::registerBuilder(TreeNodeManifest manifest, NodeBuilder builder) {
  const std::string id = manifest.registration_id;
  if (id.empty()) throw LogicError("registerBuilder: a node type needs a non-empty ID");
  if (manifests_.count(id)) throw LogicError("node type '" + id + "' is already registered");
  if (!builder) throw LogicError("registerBuilder: node type '" + id + "' has no builder");
  auto stored = manifests_.emplace(id, std::move(manifest)).first;
  registrations_.emplace(id, Registration{&stored->second, std::move(builder)});
}

void BehaviorTreeFactory::unregisterBuilder(const std::string& id) {
  registrations_.erase(id);
  manifests_.erase(id);
  builtin_ids_.erase(std::remove(builtin_ids_.begin(), builtin_ids_.end(), id), builtin_ids_.end());
}

void BehaviorTreeFactory::registerSimpleAction(const std::string& id, SimpleTickFunctor tick, PortsList ports) {
  registerBuilder({NodeType::Action, id, std::move(ports), {}},
                  [tick](const std::string& name, NodeConfig config) {
                    return TreeNode::Ptr(new SimpleActionNode(name, std::move(config), tick));
                  });
}

void BehaviorTreeFactory::registerSimpleCondition(const std::string& id, SimpleTickFunctor tick, PortsList ports) {
  registerBuilder({NodeType::Condition, id, std::move(ports), {}},
                  [tick](const std::string& name, NodeConfig config) {
                    return TreeNode::Ptr(new SimpleConditionNode(name, std::move(config), tick));
                  });
}

void BehaviorTreeFactory::registerFromPlugin(const std::filesystem::path& library) {
  const std::string path = library.string();
  if (std::find(loaded_plugins_.begin(), loaded_plugins_.end(), path) != loaded_plugins_.end()) return;
  if (!std::filesystem::exists(library)) throw RuntimeError("plugin '" + path + "': file not found");
  // A path without a '/' would make dlopen search the system library path instead.
  const std::string open_path = library.has_parent_path() ? path : "./" + path;
  // Never closed: nodes built from the plugin may outlive this factory.
  void* handle = dlopen(open_path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) throw RuntimeError("plugin '" + path + "': cannot load: " + dlerror());
  using RegisterFunction = void (*)(BehaviorTreeFactory&);
  auto entry = reinterpret_cast<RegisterFunction>(dlsym(handle, "servotree_register_nodes"));
  if (!entry)
    throw RuntimeError("plugin '" + path + "': no entry point servotree_register_nodes "
                       "(define it with SERVOTREE_REGISTER_NODES(factory) { ... })");
  try {
    entry(*this);
  } catch (const std::exception& e) {
    throw RuntimeError("plugin '" + path + "': " + e.what());
  }
  loaded_plugins_.push_back(path);
}

void BehaviorTreeFactory::registerScriptingEnum(const std::string& name, std::int64_t value) {
  if (auto it = enums_->find(name); it != enums_->end() && it->second != value)
    throw LogicError("scripting enum '" + name + "' is already registered with value " + std::to_string(it->second));
  (*enums_)[name] = value;
}

void BehaviorTreeFactory::registerBehaviorTreeFromFile(const std::filesystem::path& file) {
  const std::string text = xml::readFile(file);
  *last_document_ = xml::loadDocument(*registry_, *this, text, file.string(), file.parent_path());
}

void BehaviorTreeFactory::registerBehaviorTreeFromText(const std::string& xml) {
  *last_document_ = xml::loadDocument(*registry_, *this, xml, "<string>", std::filesystem::current_path());
}

std::vector<std::string> BehaviorTreeFactory::registeredBehaviorTrees() const {
  std::vector<std::string> ids;
  for (const auto& [id, definition] : registry_->trees) ids.push_back(id);
  return ids;
}

void BehaviorTreeFactory::clearRegisteredBehaviorTrees() {
  *registry_ = TreeRegistry();
  *last_document_ = DocumentSummary();
}

namespace {
/// The tree a document says to run; TreeLoadError if it does not say and has several.
std::string mainTreeOf(const DocumentSummary& document) {
  if (!document.main_tree.empty()) return document.main_tree;
  if (document.tree_ids.empty())
    throw TreeLoadError(document.file.empty() ? "<factory>" : document.file, document.root_line,
                        "the document defines no <BehaviorTree>");
  throw TreeLoadError(document.file, document.root_line,
                      "the document defines several trees (" + detail::joinNames(document.tree_ids) +
                          ") but <root> has no main_tree_to_execute to say which one to run");
}
}  // namespace

std::string BehaviorTreeFactory::mainTreeId() const { return mainTreeOf(*last_document_); }

Tree BehaviorTreeFactory::createTree(const std::string& tree_id, Blackboard::Ptr blackboard) {
  return xml::buildTree(*registry_, *this, tree_id, std::move(blackboard));
}

Tree BehaviorTreeFactory::createTreeFromFile(const std::filesystem::path& file, Blackboard::Ptr blackboard) {
  TreeRegistry registry;
  const DocumentSummary document = xml::loadDocument(registry, *this, xml::readFile(file), file.string(), file.parent_path());
  return xml::buildTree(registry, *this, mainTreeOf(document), std::move(blackboard));
}

Tree BehaviorTreeFactory::createTreeFromText(const std::string& xml, Blackboard::Ptr blackboard) {
  TreeRegistry registry;
  const DocumentSummary document =
      xml::loadDocument(registry, *this, xml, "<string>", std::filesystem::current_path());
  return xml::buildTree(registry, *this, mainTreeOf(document), std::move(blackboard));
}

}  // namespace servotree::bt
