// Ports: the named inputs and outputs a node type declares in its static providedPorts().
//   static PortsList providedPorts() {
//     return {InputPort<double>("speed", 0.1, "TCP speed [m/s]"), OutputPort<int>("count")};
//   }
// A port's value in the XML is a literal ("0.25"), a blackboard key ("{speed}", "{@speed}"
// for the root blackboard, "{=}" for the key with the port's own name) or absent (default).
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <typeindex>
#include <utility>

#include "servotree/bt/any.hpp"

namespace servotree::bt {

enum class PortDirection : std::uint8_t { INPUT, OUTPUT, INOUT };
std::string_view toString(PortDirection direction);

/// Marks a port that accepts a value of any type (the engine does not check it).
struct AnyTypeAllowed {};

/// Turns the text of a port or a --set value into an Any of the port's type.
using StringConverter = std::function<Any(std::string_view)>;

/// The type a port or a blackboard entry holds. "Strongly typed" unless it is AnyTypeAllowed
/// or Any, in which case any value may be written to it and its type is fixed by the first write.
class TypeInfo {
 public:
  TypeInfo() : type_(typeid(AnyTypeAllowed)) {}
  TypeInfo(std::type_index type, StringConverter converter)
      : type_(type), converter_(std::move(converter)) {}

  template <typename T>
  static TypeInfo create();

  std::type_index type() const { return type_; }
  std::string typeName() const;
  bool isStronglyTyped() const {
    return type_ != typeid(AnyTypeAllowed) && type_ != typeid(Any);
  }
  /// Converts text into this type; an empty Any when there is no converter.
  Any parseString(std::string_view text) const {
    return converter_ ? converter_(text) : Any();
  }
  const StringConverter& converter() const { return converter_; }

 private:
  std::type_index type_;
  StringConverter converter_;
};

/// One declared port: direction, type, description and the default written as text.
class PortInfo : public TypeInfo {
 public:
  PortInfo(PortDirection direction = PortDirection::INOUT) : direction_(direction) {}
  PortInfo(PortDirection direction, TypeInfo type) : TypeInfo(std::move(type)), direction_(direction) {}

  PortDirection direction() const { return direction_; }
  const std::string& description() const { return description_; }
  void setDescription(std::string text) { description_ = std::move(text); }
  /// The default as the XML would write it: a literal or a "{key}" reference.
  const std::optional<std::string>& defaultValue() const { return default_value_; }
  void setDefaultValue(std::string text) { default_value_ = std::move(text); }

 private:
  PortDirection direction_;
  std::string description_;
  std::optional<std::string> default_value_;
};

using PortsList = std::map<std::string, PortInfo, std::less<>>;

namespace detail {
template <typename T>
StringConverter stringConverterFor() {
  if constexpr (std::is_same_v<T, AnyTypeAllowed> || std::is_same_v<T, Any>) {
    return {};
  } else if constexpr (std::is_same_v<T, std::string>) {
    return [](std::string_view text) { return Any(std::string(text)); };
  } else {
    return [](std::string_view text) { return Any(convertFromString<T>(text)); };
  }
}

/// The text a default value is written as; numbers and strings print, other types must be
/// given as text (the literal the XML would use).
template <typename T>
std::string defaultAsText(const T& value) {
  if constexpr (std::is_convertible_v<T, std::string_view>) {
    return std::string(std::string_view(value));
  } else if constexpr (std::is_same_v<T, bool>) {
    return value ? "true" : "false";
  } else if constexpr (std::is_arithmetic_v<T>) {
    return Any(value).template cast<std::string>();
  } else if constexpr (std::is_same_v<T, NodeStatus>) {
    return std::string(toString(value));
  } else {
    static_assert(std::is_arithmetic_v<T>,
                  "give the default of a port of a user type as the text the XML would use");
    return {};
  }
}

template <typename T>
std::pair<std::string, PortInfo> makePort(PortDirection direction, std::string_view name,
                                          std::string_view description) {
  PortInfo info(direction, TypeInfo::create<T>());
  info.setDescription(std::string(description));
  return {std::string(name), std::move(info)};
}
}  // namespace detail

template <typename T>
TypeInfo TypeInfo::create() {
  return TypeInfo(typeid(T), detail::stringConverterFor<T>());
}

template <typename T = AnyTypeAllowed>
std::pair<std::string, PortInfo> InputPort(std::string_view name, std::string_view description = {}) {
  return detail::makePort<T>(PortDirection::INPUT, name, description);
}
/// An input with a default: a value of T (numbers, bool, strings) or the XML text of one.
template <typename T, typename Default>
std::pair<std::string, PortInfo> InputPort(std::string_view name, const Default& default_value,
                                           std::string_view description) {
  auto port = detail::makePort<T>(PortDirection::INPUT, name, description);
  port.second.setDefaultValue(detail::defaultAsText(default_value));
  return port;
}
template <typename T = AnyTypeAllowed>
std::pair<std::string, PortInfo> OutputPort(std::string_view name, std::string_view description = {}) {
  return detail::makePort<T>(PortDirection::OUTPUT, name, description);
}
/// An output with a default blackboard key, e.g. OutputPort<int>("count", "{count}", "...").
template <typename T>
std::pair<std::string, PortInfo> OutputPort(std::string_view name, std::string_view default_key,
                                            std::string_view description) {
  auto port = detail::makePort<T>(PortDirection::OUTPUT, name, description);
  port.second.setDefaultValue(std::string(default_key));
  return port;
}
template <typename T = AnyTypeAllowed>
std::pair<std::string, PortInfo> BidirectionalPort(std::string_view name,
                                                   std::string_view description = {}) {
  return detail::makePort<T>(PortDirection::INOUT, name, description);
}
template <typename T, typename Default>
std::pair<std::string, PortInfo> BidirectionalPort(std::string_view name, const Default& default_value,
                                                   std::string_view description) {
  auto port = detail::makePort<T>(PortDirection::INOUT, name, description);
  port.second.setDefaultValue(detail::defaultAsText(default_value));
  return port;
}

/// If `text` is a blackboard reference ("{key}", "{@key}"), the key; "{=}" gives `port_name`.
std::optional<std::string_view> blackboardKeyOf(std::string_view text, std::string_view port_name);

/// True if `text` is written as a blackboard reference.
bool isBlackboardPointer(std::string_view text);

}  // namespace servotree::bt
