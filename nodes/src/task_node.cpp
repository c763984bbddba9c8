#include "servotree/nodes/task_node.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "servotree/bt/convert.hpp"
#include "servotree/util/json_text.hpp"

namespace servotree::nodes {

std::string jsonNumber(double value) { return std::isfinite(value) ? bt::formatReal(value) : "null"; }

std::string formatShort(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[32];
  // Distances such as point_quality (metres) are small; keep three significant digits for them.
  if (value != 0 && std::abs(value) < 0.1) std::snprintf(buffer, sizeof(buffer), "%.3g", value);
  else std::snprintf(buffer, sizeof(buffer), "%.1f", value);
  return buffer;
}

void JsonObject::key(std::string_view key) {
  if (!body_.empty()) body_ += ",";
  body_ += util::jsonString(key) + ":";
}
JsonObject& JsonObject::add(std::string_view k, std::string_view value) {
  key(k);
  body_ += util::jsonString(value);
  return *this;
}
JsonObject& JsonObject::add(std::string_view k, double value) {
  key(k);
  body_ += jsonNumber(value);
  return *this;
}
JsonObject& JsonObject::add(std::string_view k, long long value) {
  key(k);
  body_ += std::to_string(value);
  return *this;
}
JsonObject& JsonObject::add(std::string_view k, bool value) {
  key(k);
  body_ += value ? "true" : "false";
  return *this;
}
JsonObject& JsonObject::addRaw(std::string_view k, std::string_view json) {
  key(k);
  body_ += json;
  return *this;
}
JsonObject& JsonObject::append(const JsonObject& other) {
  if (other.body_.empty()) return *this;
  if (!body_.empty()) body_ += ",";
  body_ += other.body_;
  return *this;
}

std::vector<std::string> splitList(std::string_view text) {
  std::vector<std::string> items;
  for (std::string_view piece : bt::splitString(text, ';')) {
    while (!piece.empty() && std::isspace(static_cast<unsigned char>(piece.front()))) piece.remove_prefix(1);
    while (!piece.empty() && std::isspace(static_cast<unsigned char>(piece.back()))) piece.remove_suffix(1);
    if (!piece.empty()) items.emplace_back(piece);
  }
  return items;
}

std::string joinList(const std::vector<std::string>& items) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + items[i];
  return out.empty() ? "none" : out;
}

std::vector<std::string> demoParts(const TaskContext& context, std::size_t index) {
  std::vector<std::string> parts;
  for (const servo::DemoFrame& f : context.pool[index].demo.frames)
    if (!f.part.empty() && std::find(parts.begin(), parts.end(), f.part) == parts.end())
      parts.push_back(f.part);
  return parts;
}

}  // namespace servotree::nodes
