// Port helpers: blackboard references in port text, names of directions and types.
#include "servotree/bt/ports.hpp"

namespace servotree::bt {

std::string_view toString(PortDirection direction) {
  switch (direction) {
    case PortDirection::INPUT: return "Input";
    case PortDirection::OUTPUT: return "Output";
    case PortDirection::INOUT: return "InOut";
  }
  return "Unknown";
}

std::string TypeInfo::typeName() const { return demangle(type_); }

bool isBlackboardPointer(std::string_view text) {
  return text.size() >= 3 && text.front() == '{' && text.back() == '}';
}

std::optional<std::string_view> blackboardKeyOf(std::string_view text, std::string_view port_name) {
  if (text.size() == 3 && text == "{=}") return port_name;
  if (!isBlackboardPointer(text)) return std::nullopt;
  return text.substr(1, text.size() - 2);
}

}  // namespace servotree::bt
