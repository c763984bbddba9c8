// Text -> value conversions for port literals and --set values (see convert.hpp).
#include "servotree/bt/convert.hpp"

#include <cctype>
#include <charconv>
#include <limits>
#include <string>

namespace servotree::bt {
namespace {

std::string_view trim(std::string_view text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front()))) text.remove_prefix(1);
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.remove_suffix(1);
  return text;
}

[[noreturn]] void fail(std::string_view text, const char* type, const char* why) {
  throw RuntimeError("cannot convert '" + quoteForMessage(text) + "' to " + type + ": " + why);
}

template <typename T>
T parseInteger(std::string_view original, const char* type_name) {
  std::string_view text = trim(original);
  bool negative = false;
  std::string_view digits = text;
  if (!digits.empty() && (digits.front() == '-' || digits.front() == '+')) {
    negative = digits.front() == '-';
    digits.remove_prefix(1);
  }
  int base = 10;
  if (digits.size() > 2 && digits[0] == '0' && (digits[1] == 'x' || digits[1] == 'X')) {
    base = 16;
    digits.remove_prefix(2);
  }
  if (digits.empty()) fail(original, type_name, "not an integer");
  unsigned long long magnitude = 0;
  auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), magnitude, base);
  if (error == std::errc::result_out_of_range) fail(original, type_name, "out of range");
  if (error != std::errc() || end != digits.data() + digits.size()) fail(original, type_name, "not an integer");
  if constexpr (std::is_signed_v<T>) {
    const unsigned long long limit = negative
        ? static_cast<unsigned long long>(std::numeric_limits<T>::max()) + 1ULL
        : static_cast<unsigned long long>(std::numeric_limits<T>::max());
    if (magnitude > limit) fail(original, type_name, "out of range");
    if (negative) return static_cast<T>(-static_cast<long long>(magnitude - 1) - 1);
    return static_cast<T>(magnitude);
  } else {
    if (negative && magnitude != 0) fail(original, type_name, "negative value for an unsigned type");
    if (magnitude > std::numeric_limits<T>::max()) fail(original, type_name, "out of range");
    return static_cast<T>(magnitude);
  }
}

template <typename T>
T parseReal(std::string_view original, const char* type_name) {
  std::string_view text = trim(original);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  double value = 0.0;
  auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error == std::errc::invalid_argument || end != text.data() + text.size())
    fail(original, type_name, "not a number");
  if (error == std::errc::result_out_of_range) fail(original, type_name, "out of range");
  return static_cast<T>(value);
}

template <typename T>
std::vector<T> parseVector(std::string_view text) {
  std::vector<T> values;
  for (std::string_view piece : splitString(text, ';')) values.push_back(convertFromString<T>(piece));
  return values;
}

}  // namespace

std::vector<std::string_view> splitString(std::string_view text, char separator) {
  std::vector<std::string_view> pieces;
  if (trim(text).empty()) return pieces;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = text.find(separator, start);
    pieces.push_back(trim(text.substr(start, end == std::string_view::npos ? text.npos : end - start)));
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  return pieces;
}

std::string formatReal(double value) {
  char buffer[64];
  auto [end, error] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  if (error != std::errc()) return std::to_string(value);
  return std::string(buffer, end);
}

bool isIntegerLiteral(std::string_view text) {
  try {
    parseInteger<long long>(text, "integer");
    return !trim(text).empty();
  } catch (const RuntimeError&) {
    return false;
  }
}

bool isRealLiteral(std::string_view text) {
  text = trim(text);
  if (text.find_first_of(".eE") == std::string_view::npos) return false;
  if (text.size() > 1 && (text[1] == 'x' || text[1] == 'X')) return false;
  try {
    parseReal<double>(text, "real");
    return true;
  } catch (const RuntimeError&) {
    return false;
  }
}

template <> std::string convertFromString<std::string>(std::string_view text) { return std::string(text); }

template <> bool convertFromString<bool>(std::string_view original) {
  const std::string_view text = trim(original);
  if (text == "true" || text == "True" || text == "TRUE" || text == "1") return true;
  if (text == "false" || text == "False" || text == "FALSE" || text == "0") return false;
  fail(original, "bool", "expected true or false");
}

template <> char convertFromString<char>(std::string_view text) { return parseInteger<char>(text, "char"); }
template <> signed char convertFromString<signed char>(std::string_view text) {
  return parseInteger<signed char>(text, "signed char");
}
template <> unsigned char convertFromString<unsigned char>(std::string_view text) {
  return parseInteger<unsigned char>(text, "unsigned char");
}
template <> short convertFromString<short>(std::string_view text) { return parseInteger<short>(text, "short"); }
template <> unsigned short convertFromString<unsigned short>(std::string_view text) {
  return parseInteger<unsigned short>(text, "unsigned short");
}
template <> int convertFromString<int>(std::string_view text) { return parseInteger<int>(text, "int"); }
template <> unsigned convertFromString<unsigned>(std::string_view text) {
  return parseInteger<unsigned>(text, "unsigned int");
}
template <> long convertFromString<long>(std::string_view text) { return parseInteger<long>(text, "long"); }
template <> unsigned long convertFromString<unsigned long>(std::string_view text) {
  return parseInteger<unsigned long>(text, "unsigned long");
}
template <> long long convertFromString<long long>(std::string_view text) {
  return parseInteger<long long>(text, "long long");
}
template <> unsigned long long convertFromString<unsigned long long>(std::string_view text) {
  return parseInteger<unsigned long long>(text, "unsigned long long");
}
template <> float convertFromString<float>(std::string_view text) { return parseReal<float>(text, "float"); }
template <> double convertFromString<double>(std::string_view text) { return parseReal<double>(text, "double"); }

template <> NodeStatus convertFromString<NodeStatus>(std::string_view original) {
  const std::string_view text = trim(original);
  for (NodeStatus status : {NodeStatus::IDLE, NodeStatus::RUNNING, NodeStatus::SUCCESS,
                            NodeStatus::FAILURE, NodeStatus::SKIPPED}) {
    if (text == toString(status)) return status;
  }
  fail(original, "NodeStatus", "expected IDLE, RUNNING, SUCCESS, FAILURE or SKIPPED");
}

template <> std::vector<int> convertFromString<std::vector<int>>(std::string_view text) {
  return parseVector<int>(text);
}
template <> std::vector<double> convertFromString<std::vector<double>>(std::string_view text) {
  return parseVector<double>(text);
}
template <> std::vector<bool> convertFromString<std::vector<bool>>(std::string_view text) {
  return parseVector<bool>(text);
}
template <> std::vector<std::string> convertFromString<std::vector<std::string>>(std::string_view text) {
  return parseVector<std::string>(text);
}

}  // namespace servotree::bt
