// Converting port literals (strings written in the XML) into typed values.
// Built-in: integers, reals, bool, std::string, NodeStatus, and std::vector of those with ';'.
// User types: specialise convertFromString<T> before the node that reads the port is compiled:
//   template <> Pose2D servotree::bt::convertFromString<Pose2D>(std::string_view text) { ... }
#pragma once

#include <string>
#include <string_view>
#include <type_traits>
#include <typeinfo>
#include <vector>

#include "servotree/bt/demangle.hpp"
#include "servotree/bt/errors.hpp"
#include "servotree/bt/status.hpp"

namespace servotree::bt {

/// Parses `text` into a T. Throws RuntimeError saying what text and which type failed.
/// The primary template is the hook for user types (see the header comment).
template <typename T>
T convertFromString(std::string_view text) {
  if constexpr (std::is_constructible_v<T, std::string_view>) {
    return T(text);
  } else {
    throw RuntimeError("no conversion from string to " + demangle(typeid(T)) +
                       " is registered (specialise servotree::bt::convertFromString<T>); text was '" +
                       quoteForMessage(text) + "'");
  }
}

/// The pieces of `text` between `separator`s, each trimmed of spaces; empty text gives none.
std::vector<std::string_view> splitString(std::string_view text, char separator);

template <> std::string convertFromString<std::string>(std::string_view text);
template <> bool convertFromString<bool>(std::string_view text);
template <> char convertFromString<char>(std::string_view text);
template <> signed char convertFromString<signed char>(std::string_view text);
template <> unsigned char convertFromString<unsigned char>(std::string_view text);
template <> short convertFromString<short>(std::string_view text);
template <> unsigned short convertFromString<unsigned short>(std::string_view text);
template <> int convertFromString<int>(std::string_view text);
template <> unsigned convertFromString<unsigned>(std::string_view text);
template <> long convertFromString<long>(std::string_view text);
template <> unsigned long convertFromString<unsigned long>(std::string_view text);
template <> long long convertFromString<long long>(std::string_view text);
template <> unsigned long long convertFromString<unsigned long long>(std::string_view text);
template <> float convertFromString<float>(std::string_view text);
template <> double convertFromString<double>(std::string_view text);
template <> NodeStatus convertFromString<NodeStatus>(std::string_view text);
template <> std::vector<int> convertFromString<std::vector<int>>(std::string_view text);
template <> std::vector<double> convertFromString<std::vector<double>>(std::string_view text);
template <> std::vector<bool> convertFromString<std::vector<bool>>(std::string_view text);
template <> std::vector<std::string> convertFromString<std::vector<std::string>>(std::string_view text);

/// The shortest text that reads back as the same double ("0.1", "2", "1e-07").
std::string formatReal(double value);

/// True if `text` is a whole integer literal (decimal, or hex with 0x), e.g. "-12", "0x1F".
bool isIntegerLiteral(std::string_view text);
/// True if `text` is a whole real literal with a '.' or an exponent, e.g. "1.5", "2e-3".
bool isRealLiteral(std::string_view text);

}  // namespace servotree::bt
