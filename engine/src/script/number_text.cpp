// Reading numbers out of script strings (see number_text.hpp).
#include "script/number_text.hpp"

#include <cctype>
#include <charconv>
#include <cmath>

namespace servotree::bt::script {
namespace {

std::string_view trimSpaces(std::string_view text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front()))) text.remove_prefix(1);
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.remove_suffix(1);
  return text;
}

/// Whether `text` is written as a decimal number: an optional '-', digits with at most one
/// '.', and an optional exponent with its own sign. Checked before parsing, so that what
/// from_chars would also accept ("inf", "nan", hex floats) is not a number here.
bool isDecimalText(std::string_view text, bool& whole) {
  std::size_t i = 0;
  if (i < text.size() && text[i] == '-') ++i;
  bool digits = false, dot = false;
  for (; i < text.size(); ++i) {
    const char c = text[i];
    if (std::isdigit(static_cast<unsigned char>(c))) digits = true;
    else if (c == '.' && !dot) dot = true;
    else break;
  }
  if (!digits) return false;
  whole = !dot;
  if (i == text.size()) return true;
  if (text[i] != 'e' && text[i] != 'E') return false;
  whole = false;
  ++i;
  if (i < text.size() && (text[i] == '-' || text[i] == '+')) ++i;
  const std::size_t exponent_start = i;
  while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) ++i;
  return i > exponent_start && i == text.size();
}

constexpr double kTwoTo53 = 9007199254740992.0;

}  // namespace

std::optional<Any> numberInText(std::string_view original) {
  const std::string_view text = trimSpaces(original);
  bool whole = false;
  if (!isDecimalText(text, whole)) return std::nullopt;
  const char* end = text.data() + text.size();
  if (whole) {
    std::int64_t integer = 0;
    auto [ptr, error] = std::from_chars(text.data(), end, integer);
    if (error == std::errc() && ptr == end) return Any(integer);
    // Out of the int64 range: read it as a real below.
  }
  double real = 0.0;
  auto [ptr, error] = std::from_chars(text.data(), end, real);
  if (error != std::errc() || ptr != end || !std::isfinite(real)) return std::nullopt;
  return Any(real);
}

std::string numberAsEntryText(const Any& number) {
  if (number.isIntegral()) return std::to_string(number.integerValue());
  const double real = number.realValue();
  if (std::trunc(real) == real && std::abs(real) <= kTwoTo53) return std::to_string(static_cast<std::int64_t>(real));
  return formatReal(real);
}

}  // namespace servotree::bt::script
