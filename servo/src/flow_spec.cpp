#include <sstream>
#include <stdexcept>

#include "servotree/servo/flow.hpp"

namespace servotree::servo {

namespace {

std::string trim(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t");
  if (begin == std::string::npos) return {};
  const auto end = s.find_last_not_of(" \t");
  return s.substr(begin, end - begin + 1);
}

}  // namespace

std::string FlowSpec::toString() const {
  std::string text = backend;
  char separator = ':';
  for (const auto& [key, value] : params) {
    text += separator + key + "=" + value;
    separator = ',';
  }
  return text;
}

FlowSpec parseFlowSpec(const std::string& text) {
  FlowSpec spec;
  const auto colon = text.find(':');
  spec.backend = trim(text.substr(0, colon));
  if (spec.backend.empty())
    throw std::invalid_argument("flow spec '" + text + "': missing backend name (e.g. \"dis:preset=fast\")");
  if (colon == std::string::npos) return spec;
  std::istringstream items(text.substr(colon + 1));
  std::string item;
  while (std::getline(items, item, ',')) {
    const auto equals = item.find('=');
    const std::string key = trim(item.substr(0, equals));
    if (equals == std::string::npos || key.empty())
      throw std::invalid_argument("flow spec '" + text + "': '" + trim(item) + "' is not key=value");
    const std::string value = trim(item.substr(equals + 1));
    if (value.empty())
      throw std::invalid_argument("flow spec '" + text + "': parameter '" + key + "' has no value");
    if (!spec.params.emplace(key, value).second)
      throw std::invalid_argument("flow spec '" + text + "': parameter '" + key + "' given twice");
  }
  return spec;
}

}  // namespace servotree::servo
