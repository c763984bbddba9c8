// Turns a TreeDefinition into nodes (see tree_builder.hpp). Mirrors BehaviorTree.CPP v4:
// ports given as attributes, defaults for the rest, "{key}" entries created with the port's
// type, SubTree remapping / _autoremap / literals into the subtree's own blackboard.
#include "tree_builder.hpp"

#include <algorithm>
#include <cstring>
#include <set>

#include "servotree/bt/limits.hpp"
#include "servotree/bt/subtree_node.hpp"
#include "suggest.hpp"
#include "xml_loader.hpp"

namespace servotree::bt::xml {
namespace {

using tinyxml2::XMLElement;

struct Location {
  const std::string& file;
  int line;
};

/// Numbers of any arithmetic type convert into each other (checked when read), so ports of
/// different number types may share an entry.
bool isArithmetic(std::type_index type) {
  static const std::set<std::type_index> numbers = {
      typeid(bool), typeid(char), typeid(signed char), typeid(unsigned char), typeid(short), typeid(unsigned short),
      typeid(int), typeid(unsigned), typeid(long), typeid(unsigned long), typeid(long long),
      typeid(unsigned long long), typeid(float), typeid(double)};
  return numbers.count(type) != 0;
}

[[noreturn]] void fail(const Location& where, const std::string& message) {
  throw TreeLoadError(where.file, where.line, message);
}

class TreeBuilder {
 public:
  TreeBuilder(const TreeRegistry& registry, const BehaviorTreeFactory& factory, Tree& tree)
      : registry_(registry), factory_(factory), tree_(tree) {}

  /// Instantiates `definition` under `blackboard`; returns the root node of the instance.
  /// `depth` is the level of the instance's root below the tree's root (1 for the main tree).
  TreeNode* instantiate(const TreeDefinition& definition, Blackboard::Ptr blackboard, const std::string& instance_path,
                        std::vector<std::string>& call_stack, int depth) {
    const std::size_t index = tree_.addSubtree({definition.id, instance_path, blackboard, {}});
    const XMLElement& root = *definition.element->FirstChildElement();
    const char* root_name = root.Attribute("name");
    const std::string name = root_name ? root_name : nodeIdOf(root, definition.file);
    return buildNode(root, definition, index, instance_path.empty() ? name : instance_path + "/" + name, call_stack,
                     depth);
  }

 private:
  /// Builds the node of `element` (and its children) at `path`, unique within the tree.
  TreeNode* buildNode(const XMLElement& element, const TreeDefinition& definition, std::size_t subtree_index,
                      std::string path, std::vector<std::string>& call_stack, int depth) {
    const Location where{definition.file, element.GetLineNum()};
    // Building (and later ticking) recurses once per level: a chain of thousands of nested
    // SubTrees would overflow the stack.
    if (depth > limits::kMaxTreeDepth)
      fail(where, "the tree is more than " + std::to_string(limits::kMaxTreeDepth) +
                      " levels deep here, counting the levels inside SubTrees (SubTree chain: " + describeChain(call_stack) +
                      ")");
    const std::string id = nodeIdOf(element, definition.file);
    Blackboard::Ptr blackboard = tree_.subtrees()[subtree_index].blackboard;

    const BehaviorTreeFactory::Registration* registration = factory_.findRegistration(id);
    if (!registration) fail(where, "unknown node type '" + id + "'");
    const TreeNodeManifest& manifest = *registration->manifest;

    NodeConfig config;
    config.blackboard = blackboard;
    config.enums = factory_.enums();
    config.manifest = &manifest;
    config.uid = nextUid(where);
    config.tree_id = definition.id;
    config.file = definition.file;
    config.line = where.line;
    const char* name_attr = element.Attribute("name");
    const std::string name = name_attr ? name_attr : id;
    config.path = std::move(path);
    chargeText(where, name.size() + config.path.size());

    const bool is_subtree = id == "SubTree";
    for (auto* attr = element.FirstAttribute(); attr; attr = attr->Next()) {
      const std::string key = attr->Name();
      chargeText(where, std::strlen(attr->Value()));
      if (key == "name" || key == "ID") continue;
      if (!key.empty() && key.front() == '_') {
        if (readConditionAttribute(config, key, attr->Value())) continue;
        if (is_subtree && key == "_autoremap") continue;
        fail(where, "unknown attribute '" + key + "' (special attributes are _skipIf, _failureIf, _successIf, _while, "
                    "_onSuccess, _onFailure, _post, _onHalted" + std::string(is_subtree ? ", _autoremap" : "") + ")");
      }
      if (is_subtree) continue;  // SubTree ports are remappings, handled below
      auto port = manifest.ports.find(key);
      if (port == manifest.ports.end()) {
        std::vector<std::string> names;
        for (const auto& [port_name, info] : manifest.ports) names.push_back(port_name);
        fail(where, "node '" + name + "' (" + id + ") has no port '" + key + "'" + detail::didYouMean(key, names) +
                        "; its ports are: " + detail::joinNames(names));
      }
      addPortValue(config, key, port->second, attr->Value(), where);
      checkLiteral(config, key, port->second, attr->Value(), where, name, id);
    }
    if (!is_subtree) {
      for (const auto& [port_name, info] : manifest.ports) {
        const bool given = config.input_ports.count(port_name) || config.output_ports.count(port_name);
        if (!given && info.defaultValue()) addPortValue(config, port_name, info, *info.defaultValue(), where);
      }
    }

    TreeNode::Ptr node;
    try {
      node = registration->builder(name, std::move(config));
    } catch (const TreeLoadError&) {
      throw;
    } catch (const std::exception& e) {
      // Node constructors that name themselves (describe()) already carry "FILE:LINE: ".
      std::string message = e.what();
      const std::string located = where.file + ":" + std::to_string(where.line) + ": ";
      if (message.compare(0, located.size(), located) == 0) fail(where, message.substr(located.size()));
      fail(where, "cannot create node '" + name + "' (" + id + "): " + message);
    }
    if (!node) fail(where, "the builder of '" + id + "' returned no node");
    if (!node->config().pre_conditions.empty() || !node->config().post_conditions.empty())
      attachConditions(*node, where);
    node->attachToTree(tree_.context());
    TreeNode* raw = node.get();
    tree_.subtreeAt(subtree_index).nodes.push_back(std::move(node));

    if (is_subtree) {
      buildSubtree(element, *static_cast<SubTreeNode*>(raw), blackboard, where, call_stack, depth);
      return raw;
    }
    if (!element.FirstChildElement()) {
      if (raw->type() == NodeType::Decorator) fail(where, "decorator '" + name + "' (" + id + ") needs exactly one child");
      if (raw->type() == NodeType::Control) fail(where, "control node '" + name + "' (" + id + ") needs at least one child");
      return raw;
    }
    auto* control = dynamic_cast<ControlNode*>(raw);
    auto* decorator = control ? nullptr : dynamic_cast<DecoratorNode*>(raw);
    if (!control && !decorator) fail(where, "'" + id + "' is a leaf and cannot have children");
    // Sibling paths must differ: a name used twice gets the child's uid appended.
    std::vector<std::string> sibling_names;
    for (auto* child = element.FirstChildElement(); child; child = child->NextSiblingElement()) {
      if (decorator && decorator->child()) fail(where, "decorator '" + name + "' (" + id + ") needs exactly one child");
      const char* child_name_attr = child->Attribute("name");
      const std::string child_name = child_name_attr ? child_name_attr : nodeIdOf(*child, definition.file);
      std::string child_path = raw->fullPath() + "/" + child_name;
      if (std::find(sibling_names.begin(), sibling_names.end(), child_name) != sibling_names.end())
        child_path += "::" + std::to_string(next_uid_);
      sibling_names.push_back(child_name);
      TreeNode* child_node = buildNode(*child, definition, subtree_index, std::move(child_path), call_stack, depth + 1);
      if (control) control->addChild(child_node);
      else decorator->setChild(child_node);
    }
    return raw;
  }

  void buildSubtree(const XMLElement& element, SubTreeNode& node, const Blackboard::Ptr& parent_blackboard,
                    const Location& where, std::vector<std::string>& call_stack, int depth) {
    const std::string subtree_id = element.Attribute("ID");
    auto definition = registry_.trees.find(subtree_id);
    if (definition == registry_.trees.end()) {
      std::vector<std::string> ids;
      for (const auto& [tree_id, def] : registry_.trees) ids.push_back(tree_id);
      fail(where, "SubTree ID '" + subtree_id + "' is not a registered tree" + detail::didYouMean(subtree_id, ids) +
                      "; trees: " + detail::joinNames(ids));
    }
    for (const auto& caller : call_stack) {
      if (caller == subtree_id) {
        fail(where, "recursive SubTree: " + describeChain(call_stack) + " -> " + subtree_id);
      }
    }
    node.setSubtreeId(subtree_id);
    Blackboard::Ptr blackboard = Blackboard::create(parent_blackboard);
    std::set<std::string> remapped;
    for (auto* attr = element.FirstAttribute(); attr; attr = attr->Next()) {
      const std::string key = attr->Name();
      if (key == "name" || key == "ID") continue;
      if (key == "_autoremap") {
        try {
          blackboard->enableAutoRemapping(convertFromString<bool>(attr->Value()));
        } catch (const std::exception& e) {
          fail(where, std::string("_autoremap: ") + e.what());
        }
        continue;
      }
      if (!key.empty() && key.front() == '_') continue;  // conditions, handled by the node
      remapPort(*blackboard, key, attr->Value(), TypeInfo(), where);
      remapped.insert(key);
    }
    if (auto model = registry_.subtree_models.find(subtree_id); model != registry_.subtree_models.end()) {
      for (const auto& [port_name, info] : model->second.ports) {
        if (remapped.count(port_name)) continue;
        if (info.defaultValue()) remapPort(*blackboard, port_name, *info.defaultValue(), info, where);
      }
    }
    call_stack.push_back(subtree_id);
    TreeNode* child = instantiate(*definition->second, blackboard, node.fullPath(), call_stack, depth + 1);
    call_stack.pop_back();
    node.setChild(child);
  }

  void remapPort(Blackboard& blackboard, const std::string& port, const std::string& value, const TypeInfo& type,
                 const Location& where) {
    if (auto key = blackboardKeyOf(value, port)) {
      blackboard.addSubtreeRemapping(port, std::string(*key));
      return;
    }
    try {
      if (type.isStronglyTyped()) blackboard.createEntry(port, type);
      blackboard.set(port, value);
    } catch (const std::exception& e) {
      fail(where, "SubTree port '" + port + "': " + e.what());
    }
  }

  void addPortValue(NodeConfig& config, const std::string& port, const PortInfo& info, const std::string& value,
                    const Location& where) {
    const bool is_pointer = blackboardKeyOf(value, port).has_value();
    if (info.direction() == PortDirection::OUTPUT && !is_pointer)
      fail(where, "output port '" + port + "' needs a blackboard key such as {" + port + "}, got '" + value + "'");
    if (info.direction() != PortDirection::OUTPUT) config.input_ports[port] = value;
    if (info.direction() != PortDirection::INPUT) config.output_ports[port] = value;
    if (!is_pointer) return;
    const std::string key(*blackboardKeyOf(value, port));
    auto existing = config.blackboard->getEntry(key);
    if (existing && existing->info.isStronglyTyped() && info.isStronglyTyped() &&
        existing->info.type() != info.type() && existing->info.type() != typeid(std::string) &&
        info.type() != typeid(std::string) && !(isArithmetic(existing->info.type()) && isArithmetic(info.type()))) {
      fail(where, "port '" + port + "' has type " + info.typeName() + ", but blackboard entry '" + key +
                      "' is used elsewhere with type " + existing->info.typeName());
    }
    if (!existing) config.blackboard->createEntry(key, info);
  }

  /// A literal given to a typed input port must convert to the port's type, so that a bad
  /// value is found when the tree is loaded (and by `validate`), not at the first tick.
  /// Values from the blackboard ("{key}") are checked when they are read.
  static void checkLiteral(const NodeConfig& config, const std::string& port, const PortInfo& info,
                           const std::string& value, const Location& where, const std::string& name,
                           const std::string& id) {
    if (info.direction() == PortDirection::OUTPUT || !info.isStronglyTyped() || !info.converter()) return;
    if (blackboardKeyOf(value, port)) return;
    // Enum ports read the names registered with registerScriptingEnum().
    if (config.enums && config.enums->count(value)) return;
    try {
      info.parseString(value);
    } catch (const std::exception& e) {
      fail(where, "node '" + quoteForMessage(name, 60) + "' (" + id + ") in tree '" + config.tree_id + "', port '" + port +
                      "' (" + info.typeName() + "): " + e.what());
    }
  }

  static bool readConditionAttribute(NodeConfig& config, const std::string& key, const char* value) {
    for (std::size_t i = 0; i < std::size_t(PreCond::COUNT_); ++i) {
      if (key == attributeName(static_cast<PreCond>(i))) {
        config.pre_conditions[static_cast<PreCond>(i)] = value;
        return true;
      }
    }
    for (std::size_t i = 0; i < std::size_t(PostCond::COUNT_); ++i) {
      if (key == attributeName(static_cast<PostCond>(i))) {
        config.post_conditions[static_cast<PostCond>(i)] = value;
        return true;
      }
    }
    return false;
  }

  static void attachConditions(TreeNode& node, const Location& where) {
    std::array<ScriptFunction, std::size_t(PreCond::COUNT_)> pre;
    std::array<ScriptFunction, std::size_t(PostCond::COUNT_)> post;
    auto parse = [&](const std::string& code, std::string_view attribute) -> ScriptFunction {
      if (code.empty()) return {};
      try {
        return parseScript(code);
      } catch (const ScriptError& e) {
        fail(where, std::string(attribute) + ": " + e.what());
      }
    };
    const NodeConfig& config = node.config();
    for (const auto& [condition, code] : config.pre_conditions)
      pre[std::size_t(condition)] = parse(code, attributeName(condition));
    for (const auto& [condition, code] : config.post_conditions)
      post[std::size_t(condition)] = parse(code, attributeName(condition));
    node.setConditionScripts(std::move(pre), std::move(post));
  }

  std::uint16_t nextUid(const Location& where) {
    if (next_uid_ > limits::kMaxTreeNodes)
      fail(where, "the tree has more than " + std::to_string(limits::kMaxTreeNodes) + " nodes");
    return next_uid_++;
  }

  /// Counts `bytes` of text a node instance keeps against limits::kMaxTreeTextBytes.
  void chargeText(const Location& where, std::size_t bytes) {
    text_bytes_ += bytes;
    if (text_bytes_ > limits::kMaxTreeTextBytes)
      fail(where, "the tree would keep more than " + std::to_string(limits::kMaxTreeTextBytes >> 20) +
                      " MiB of names, paths and port values (SubTrees used many times copy theirs each time)");
  }

  /// "A -> B -> C", or its two ends when the chain is long.
  static std::string describeChain(const std::vector<std::string>& chain) {
    constexpr std::size_t kShown = 3;
    std::string text;
    for (std::size_t i = 0; i < chain.size(); ++i) {
      if (chain.size() > 2 * kShown && i == kShown) {
        text += " -> ... (" + std::to_string(chain.size() - 2 * kShown) + " more)";
        i = chain.size() - kShown - 1;
        continue;
      }
      text += (i ? " -> " : "") + quoteForMessage(chain[i], 40);
    }
    return text;
  }

  const TreeRegistry& registry_;
  const BehaviorTreeFactory& factory_;
  Tree& tree_;
  std::uint16_t next_uid_ = 1;
  std::size_t text_bytes_ = 0;
};

}  // namespace

Tree buildTree(const TreeRegistry& registry, const BehaviorTreeFactory& factory, const std::string& tree_id,
               Blackboard::Ptr blackboard) {
  auto definition = registry.trees.find(tree_id);
  if (definition == registry.trees.end()) {
    std::vector<std::string> ids;
    for (const auto& [id, def] : registry.trees) ids.push_back(id);
    throw TreeLoadError("<factory>", 0, "no tree with ID '" + tree_id + "' is registered" + detail::didYouMean(tree_id, ids) +
                                            "; trees: " + detail::joinNames(ids));
  }
  Tree tree;
  tree.setSourceFile(definition->second->file);
  TreeBuilder builder(registry, factory, tree);
  std::vector<std::string> call_stack{tree_id};
  builder.instantiate(*definition->second, blackboard ? blackboard : Blackboard::create(), "", call_stack, 1);
  return tree;
}

}  // namespace servotree::bt::xml
