// Reads tree documents (see xml_loader.hpp). Every error names the file and the line of the
// element it is about; tinyxml2 keeps the real line numbers of the user's file.
#include "xml_loader.hpp"

#include <cstring>
#include <fstream>
#include <set>

#include "servotree/bt/limits.hpp"
#include "suggest.hpp"
#include "xml_tag_scanner.hpp"

namespace servotree::bt::xml {
namespace {

using tinyxml2::XMLElement;

bool isExplicitKind(std::string_view tag) {
  return tag == "Action" || tag == "Condition" || tag == "Control" || tag == "Decorator";
}

std::string describeXmlError(const tinyxml2::XMLDocument& doc) {
  std::string detail = doc.ErrorStr() ? doc.ErrorStr() : "";
  if (auto colon = detail.find(": "); colon != std::string::npos) detail = detail.substr(colon + 2);
  std::string what;
  switch (doc.ErrorID()) {
    case tinyxml2::XML_ERROR_EMPTY_DOCUMENT: return "malformed XML: the document is empty";
    case tinyxml2::XML_ERROR_MISMATCHED_ELEMENT: what = "a closing tag does not match the open element"; break;
    case tinyxml2::XML_ERROR_PARSING_ELEMENT: what = "malformed element"; break;
    case tinyxml2::XML_ERROR_PARSING_ATTRIBUTE: what = "malformed attribute"; break;
    case tinyxml2::XML_ERROR_PARSING_TEXT: what = "malformed text"; break;
    case tinyxml2::XML_ERROR_PARSING_COMMENT: what = "unterminated comment"; break;
    case tinyxml2::XML_ERROR_PARSING_CDATA: what = "malformed CDATA section"; break;
    case tinyxml2::XML_ERROR_PARSING_DECLARATION: what = "malformed declaration"; break;
    case tinyxml2::XML_ERROR_PARSING_UNKNOWN: what = "malformed markup"; break;
    default: what = doc.ErrorName() ? doc.ErrorName() : "parse error";
  }
  return "malformed XML: " + what + (detail.empty() ? "" : " (" + detail + ")");
}

std::vector<std::string> keysOf(const std::map<std::string, TreeNodeManifest>& manifests) {
  std::vector<std::string> keys;
  for (const auto& [id, manifest] : manifests) keys.push_back(id);
  return keys;
}

int countChildElements(const XMLElement& element) {
  int count = 0;
  for (auto* child = element.FirstChildElement(); child; child = child->NextSiblingElement()) ++count;
  return count;
}

/// Checks node IDs and child counts of one tree, so that a bad tree fails when it is loaded.
void verifyElement(const XMLElement& element, const std::string& file, const BehaviorTreeFactory& factory,
                   const TreeRegistry& registry) {
  const std::string id = nodeIdOf(element, file);
  const int line = element.GetLineNum();
  const int children = countChildElements(element);
  if (id == "SubTree") {
    if (!element.Attribute("ID")) throw TreeLoadError(file, line, "<SubTree> needs an ID attribute naming a <BehaviorTree>");
    if (children != 0) throw TreeLoadError(file, line, "<SubTree> cannot have child elements");
    return;
  }
  auto it = factory.manifests().find(id);
  if (it == factory.manifests().end()) {
    std::string hint = registry.trees.count(id)
                           ? " ('" + id + "' is a tree: write <SubTree ID=\"" + id + "\"/>)"
                           : detail::didYouMean(id, keysOf(factory.manifests()));
    throw TreeLoadError(file, line, "unknown node type '" + id + "'" + hint);
  }
  const std::string tag = element.Name();
  if (isExplicitKind(tag) && tag != toString(it->second.type))
    throw TreeLoadError(file, line, "<" + tag + " ID=\"" + id + "\">: '" + id + "' is " +
                                        (it->second.type == NodeType::Action ? "an " : "a ") +
                                        std::string(toString(it->second.type)) + " node, not " + tag);
  switch (it->second.type) {
    case NodeType::Action:
    case NodeType::Condition:
      if (children != 0)
        throw TreeLoadError(file, line, "'" + id + "' is a leaf (" + std::string(toString(it->second.type)) +
                                            ") and cannot have children");
      break;
    case NodeType::Decorator:
      if (children != 1)
        throw TreeLoadError(file, line, "decorator '" + id + "' needs exactly one child, it has " +
                                            std::to_string(children));
      break;
    case NodeType::Control: {
      const int min = it->second.min_children, max = it->second.max_children;
      if (children < min || (max >= 0 && children > max)) {
        const std::string wanted = min == max       ? "exactly " + std::to_string(min)
                                   : max < 0        ? "at least " + std::to_string(min)
                                                    : std::to_string(min) + " to " + std::to_string(max);
        throw TreeLoadError(file, line, "control node '" + id + "' needs " + wanted + (min == 1 && max < 0 ? " child" : " children") +
                                            ", it has " + std::to_string(children));
      }
      break;
    }
    default: break;
  }
  for (auto* child = element.FirstChildElement(); child; child = child->NextSiblingElement())
    verifyElement(*child, file, factory, registry);
}

TypeInfo typeFromName(const char* name) {
  const std::string type = name ? name : "";
  if (type == "int") return TypeInfo::create<int>();
  if (type == "unsigned int" || type == "unsigned") return TypeInfo::create<unsigned>();
  if (type == "long" || type == "int64_t" || type == "long long") return TypeInfo::create<long long>();
  if (type == "double") return TypeInfo::create<double>();
  if (type == "float") return TypeInfo::create<float>();
  if (type == "bool") return TypeInfo::create<bool>();
  if (type == "std::string" || type == "string") return TypeInfo::create<std::string>();
  return TypeInfo();
}

void readTreeNodesModel(const XMLElement& model, const std::string& file, TreeRegistry& registry) {
  for (auto* node = model.FirstChildElement(); node; node = node->NextSiblingElement()) {
    if (std::string(node->Name()) != "SubTree") continue;  // models of other nodes are for editors
    const char* id = node->Attribute("ID");
    if (!id) throw TreeLoadError(file, node->GetLineNum(), "<SubTree> model needs an ID attribute");
    SubtreeModel subtree{file, node->GetLineNum(), {}};
    for (auto* port = node->FirstChildElement(); port; port = port->NextSiblingElement()) {
      const std::string tag = port->Name();
      PortDirection direction;
      if (tag == "input_port") direction = PortDirection::INPUT;
      else if (tag == "output_port") direction = PortDirection::OUTPUT;
      else if (tag == "inout_port") direction = PortDirection::INOUT;
      else throw TreeLoadError(file, port->GetLineNum(), "unknown element <" + tag + "> in a SubTree model (expected input_port, output_port or inout_port)");
      const char* name = port->Attribute("name");
      if (!name) throw TreeLoadError(file, port->GetLineNum(), "<" + tag + "> needs a name attribute");
      PortInfo info(direction, typeFromName(port->Attribute("type")));
      if (const char* def = port->Attribute("default")) info.setDefaultValue(def);
      if (const char* text = port->GetText()) info.setDescription(text);
      subtree.ports.emplace(name, std::move(info));
    }
    registry.subtree_models[id] = std::move(subtree);
  }
}

/// What one document load carries through its includes: the chain of files being read (to
/// find cycles) and every file read so far (each is read once however often it is included,
/// so that files including the next one twice cost one read each, not 2^n).
struct IncludeState {
  std::vector<std::string> stack;
  std::set<std::string> loaded;
};

/// Refuses attribute values and texts over limits::kMaxLiteralBytes, at their element.
void checkLiteralSizes(const XMLElement& element, const std::string& file) {
  constexpr std::size_t limit = limits::kMaxLiteralBytes;
  for (auto* attr = element.FirstAttribute(); attr; attr = attr->Next()) {
    const std::size_t size = std::strlen(attr->Value());
    if (size > limit)
      throw TreeLoadError(file, attr->GetLineNum(),
                          "attribute '" + quoteForMessage(attr->Name()) + "' of <" + quoteForMessage(element.Name()) +
                              "> is " + std::to_string(size) + " bytes long; a value may have at most " +
                              std::to_string(limit) + " bytes (1 MiB)");
  }
  for (auto* child = element.FirstChild(); child; child = child->NextSibling()) {
    if (const XMLElement* child_element = child->ToElement()) {
      checkLiteralSizes(*child_element, file);
    } else if (child->ToText() && std::strlen(child->Value()) > limit) {
      throw TreeLoadError(file, child->GetLineNum(),
                          "the text in <" + quoteForMessage(element.Name()) + "> is " +
                              std::to_string(std::strlen(child->Value())) + " bytes long; a value may have at most " +
                              std::to_string(limit) + " bytes (1 MiB)");
    }
  }
}

DocumentSummary loadWithStack(TreeRegistry& registry, const BehaviorTreeFactory& factory, const std::string& text,
                              const std::string& file, const std::filesystem::path& base_dir, IncludeState& includes) {
  if (text.size() > limits::kMaxDocumentBytes)
    throw TreeLoadError(file, 0, "the document is " + std::to_string(text.size()) + " bytes; a tree document may have at most " +
                                     std::to_string(limits::kMaxDocumentBytes) + " bytes (16 MiB)");
  auto doc = std::make_shared<tinyxml2::XMLDocument>();
  doc->Parse(text.data(), text.size());
  if (doc->Error()) {
    if (doc->ErrorID() == tinyxml2::XML_ERROR_MISMATCHED_ELEMENT) {
      if (auto mismatch = findTagMismatch(text)) {
        throw TreeLoadError(file, mismatch->line,
                            "malformed XML: </" + mismatch->closing_name + "> does not close an open element" +
                                (mismatch->open_name.empty() ? std::string()
                                                             : " (<" + mismatch->open_name + "> from line " +
                                                                   std::to_string(mismatch->open_line) + " is still open)"));
      }
    }
    throw TreeLoadError(file, doc->ErrorLineNum(), describeXmlError(*doc));
  }
  const XMLElement* root = doc->RootElement();
  if (!root) throw TreeLoadError(file, 0, "malformed XML: no root element");
  if (std::string(root->Name()) != "root")
    throw TreeLoadError(file, root->GetLineNum(), "the outermost element must be <root>, not <" + std::string(root->Name()) + ">");
  checkLiteralSizes(*root, file);
  if (const char* format = root->Attribute("BTCPP_format"); format && std::string(format) != "4")
    throw TreeLoadError(file, root->GetLineNum(), "BTCPP_format=\"" + quoteForMessage(format) + "\" is not supported; servotree reads format 4");

  DocumentSummary summary{file, root->GetLineNum(), {}, {}};
  std::vector<const XMLElement*> new_trees;
  for (auto* child = root->FirstChildElement(); child; child = child->NextSiblingElement()) {
    const std::string tag = child->Name();
    const int line = child->GetLineNum();
    if (tag == "include") {
      if (child->Attribute("ros_pkg"))
        throw TreeLoadError(file, line, "<include ros_pkg=...> needs ROS, which servotree does not use; give a path relative to this file");
      const char* path = child->Attribute("path");
      if (!path) throw TreeLoadError(file, line, "<include> needs a path attribute");
      std::filesystem::path resolved = std::filesystem::path(path).is_absolute() ? std::filesystem::path(path) : base_dir / path;
      resolved = resolved.lexically_normal();
      const std::string label = resolved.string();
      std::error_code ignored;
      const std::string identity = std::filesystem::weakly_canonical(resolved, ignored).string();
      for (const auto& open : includes.stack)
        if (open == identity)
          throw TreeLoadError(file, line, "<include path=\"" + quoteForMessage(path) + "\"> includes itself (include cycle)");
      if (!includes.loaded.insert(identity).second) continue;  // its trees are registered already
      if (includes.stack.size() >= std::size_t(limits::kMaxIncludeDepth))
        throw TreeLoadError(file, line, "<include path=\"" + quoteForMessage(path) + "\"> is nested more than " +
                                            std::to_string(limits::kMaxIncludeDepth) + " includes deep (from " +
                                            quoteForMessage(includes.stack.front()) + ")");
      const std::string included = readFile(resolved, file, line);
      includes.stack.push_back(identity);
      loadWithStack(registry, factory, included, label, resolved.parent_path(), includes);
      includes.stack.pop_back();
    } else if (tag == "BehaviorTree") {
      const char* id = child->Attribute("ID");
      if (!id || !*id) throw TreeLoadError(file, line, "<BehaviorTree> needs an ID attribute");
      if (auto it = registry.trees.find(id); it != registry.trees.end())
        throw TreeLoadError(file, line, "tree '" + std::string(id) + "' is defined twice (first at " + it->second->file +
                                            ":" + std::to_string(it->second->line) + ")");
      const int children = countChildElements(*child);
      if (children != 1)
        throw TreeLoadError(file, line, "<BehaviorTree ID=\"" + std::string(id) + "\"> needs exactly one child element, it has " +
                                            std::to_string(children));
      auto definition = std::make_shared<TreeDefinition>();
      definition->id = id;
      definition->file = file;
      definition->line = line;
      definition->document = doc;
      definition->element = child;
      registry.trees.emplace(id, std::move(definition));
      summary.tree_ids.push_back(id);
      new_trees.push_back(child);
    } else if (tag == "TreeNodesModel") {
      readTreeNodesModel(*child, file, registry);
    } else {
      throw TreeLoadError(file, line, "unknown element <" + tag + "> in <root> (expected BehaviorTree, include or TreeNodesModel)");
    }
  }
  for (const XMLElement* tree : new_trees) verifyElement(*tree->FirstChildElement(), file, factory, registry);

  if (const char* main = root->Attribute("main_tree_to_execute")) {
    if (!registry.trees.count(main))
      throw TreeLoadError(file, root->GetLineNum(), "main_tree_to_execute names '" + std::string(main) +
                                                        "', which is not defined" + detail::didYouMean(main, summary.tree_ids));
    summary.main_tree = main;
  } else if (summary.tree_ids.size() == 1) {
    summary.main_tree = summary.tree_ids.front();
  }
  return summary;
}

}  // namespace

std::string nodeIdOf(const XMLElement& element, const std::string& file) {
  const char* tag = element.Name();
  if (!isExplicitKind(tag)) return tag;
  const char* id = element.Attribute("ID");
  if (!id || !*id)
    throw TreeLoadError(file, element.GetLineNum(), "<" + std::string(tag) + "> needs an ID attribute naming the node type");
  return id;
}

std::string readFile(const std::filesystem::path& path, const std::string& included_from, int line) {
  // An included file's problem is reported at the <include> that names it.
  const std::string name = quoteForMessage(path.string());
  auto refuse = [&](const std::string& problem) -> TreeLoadError {
    if (!included_from.empty()) return TreeLoadError(included_from, line, "included file '" + name + "' " + problem);
    return TreeLoadError(path.string(), 0, "the file " + problem);
  };
  std::error_code error;
  const auto status = std::filesystem::status(path, error);
  if (error || !std::filesystem::exists(status)) {
    if (!included_from.empty()) throw TreeLoadError(included_from, line, "cannot open included file '" + name + "': no such file");
    throw TreeLoadError(path.string(), 0, "cannot open file: no such file");
  }
  // A device (/dev/zero), a pipe or a directory never ends or is not a document.
  if (!std::filesystem::is_regular_file(status))
    throw refuse("is not a regular file (a tree file cannot be a directory, device or pipe)");
  constexpr std::size_t limit = limits::kMaxDocumentBytes;
  const auto too_large = [&](std::uintmax_t size) {
    return refuse("is " + std::to_string(size) + " bytes; a tree file may have at most " + std::to_string(limit) +
                  " bytes (16 MiB)");
  };
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (!error && size > limit) throw too_large(size);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw refuse("cannot be opened");
  // Read what was measured and look for more: the file may have grown since.
  std::string text(error ? 0 : static_cast<std::size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  char more[4096];
  while (in.read(more, sizeof(more)) || in.gcount() > 0) {
    text.append(more, static_cast<std::size_t>(in.gcount()));
    if (text.size() > limit) throw too_large(text.size());
  }
  return text;
}

DocumentSummary loadDocument(TreeRegistry& registry, const BehaviorTreeFactory& factory, const std::string& text,
                             const std::string& file, const std::filesystem::path& base_dir) {
  std::error_code ignored;
  IncludeState includes;
  includes.stack.push_back(std::filesystem::weakly_canonical(file, ignored).string());
  includes.loaded.insert(includes.stack.front());
  // Register atomically: a document that fails leaves the registry as it was.
  TreeRegistry staged = registry;
  DocumentSummary summary = loadWithStack(staged, factory, text, file, base_dir, includes);
  registry = std::move(staged);
  return summary;
}

}  // namespace servotree::bt::xml
