// Reading a flow backend's parameters from its FlowSpec, shared by the backend files, and the
// backends built in files of their own.
#pragma once

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "servotree/servo/flow.hpp"

namespace servotree::servo::detail {

// Reads a backend's parameters, rejecting unknown names and out-of-range values.
class ParamReader {
 public:
  ParamReader(const FlowSpec& spec, std::vector<std::string> known) : spec_(spec) {
    for (const auto& [key, value] : spec.params) {
      (void)value;
      if (std::find(known.begin(), known.end(), key) == known.end()) {
        std::string list;
        for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
        throw std::invalid_argument("flow backend '" + spec.backend + "': unknown parameter '" + key +
                                    "' (known: " + (list.empty() ? "none" : list) + ")");
      }
    }
  }

  double real(const std::string& key, double fallback, double min, double max) const {
    auto it = spec_.params.find(key);
    if (it == spec_.params.end()) return fallback;
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(it->second.c_str(), &end);
    if (end == it->second.c_str() || *end != '\0' || errno != 0 || !std::isfinite(value))
      fail(key, "'" + it->second + "' is not a number");
    if (value < min || value > max)
      fail(key, it->second + " is out of range [" + num(min) + ", " + num(max) + "]");
    return value;
  }

  int integer(const std::string& key, int fallback, int min, int max) const {
    auto it = spec_.params.find(key);
    if (it == spec_.params.end()) return fallback;
    char* end = nullptr;
    errno = 0;
    const long value = std::strtol(it->second.c_str(), &end, 10);
    if (end == it->second.c_str() || *end != '\0' || errno != 0)
      fail(key, "'" + it->second + "' is not an integer");
    if (value < min || value > max)
      fail(key, it->second + " is out of range [" + std::to_string(min) + ", " + std::to_string(max) + "]");
    return static_cast<int>(value);
  }

  bool flag(const std::string& key, bool fallback) const {
    auto it = spec_.params.find(key);
    if (it == spec_.params.end()) return fallback;
    if (it->second == "true" || it->second == "1") return true;
    if (it->second == "false" || it->second == "0") return false;
    fail(key, "'" + it->second + "' is not true or false");
  }

  std::string choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& options) const {
    auto it = spec_.params.find(key);
    if (it == spec_.params.end()) return fallback;
    if (std::find(options.begin(), options.end(), it->second) == options.end()) {
      std::string list;
      for (const std::string& o : options) list += (list.empty() ? "" : ", ") + o;
      fail(key, "'" + it->second + "' is not one of " + list);
    }
    return it->second;
  }

  bool has(const std::string& key) const { return spec_.params.count(key) != 0; }

 private:
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw std::invalid_argument("flow backend '" + spec_.backend + "': parameter '" + key + "': " + what);
  }
  static std::string num(double v) {
    std::ostringstream out;
    out << v;
    return out.str();
  }
  const FlowSpec& spec_;
};

// The DIS backend (flow_dis.cpp).
std::unique_ptr<OpticalFlow> makeDisFlow(const FlowSpec& spec);

}  // namespace servotree::servo::detail
