// The command line's text for a forced drop (--fault drop:p=0.25,...), parsed into a FaultSpec.
#include <sstream>
#include <stdexcept>
#include <string>

#include "servotree/sim/world.hpp"

namespace servotree::sim {

namespace {

double parseNumber(const std::string& key, const std::string& value, const std::string& text) {
  std::size_t used = 0;
  double number = 0;
  try {
    number = std::stod(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != value.size() || value.empty())
    throw std::invalid_argument("fault '" + text + "': " + key + "='" + value + "' is not a number");
  return number;
}

}  // namespace

FaultSpec parseFaultSpec(const std::string& text) {
  const std::string prefix = "drop:";
  if (text.rfind(prefix, 0) != 0)
    throw std::invalid_argument("fault '" + text + "': expected drop:p=P[,seed=N][,at=carry|grasp][,min_s=S][,max_s=S][,max=N]");
  FaultSpec f;
  f.window = FaultWindow::kCarry;
  f.min_delay_s = 0.1;
  f.max_delay_s = 1.5;
  bool has_p = false;
  std::stringstream items(text.substr(prefix.size()));
  std::string item;
  while (std::getline(items, item, ',')) {
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos) throw std::invalid_argument("fault '" + text + "': '" + item + "' is not key=value");
    const std::string key = item.substr(0, eq), value = item.substr(eq + 1);
    if (key == "p") {
      f.probability = parseNumber(key, value, text);
      has_p = true;
    } else if (key == "seed") {
      if (value.empty() || value.find_first_not_of("0123456789") != std::string::npos)
        throw std::invalid_argument("fault '" + text + "': seed='" + value + "' is not a non-negative integer");
      f.seed = std::stoull(value);
    } else if (key == "at") {
      if (value == "carry") f.window = FaultWindow::kCarry;
      else if (value == "grasp") f.window = FaultWindow::kAfterGrasp;
      else throw std::invalid_argument("fault '" + text + "': at='" + value + "', expected carry or grasp");
    } else if (key == "max") {
      if (value.empty() || value.find_first_not_of("0123456789") != std::string::npos)
        throw std::invalid_argument("fault '" + text + "': max='" + value + "' is not a non-negative integer");
      f.max_faults = std::stoi(value);
    } else if (key == "min_s") f.min_delay_s = parseNumber(key, value, text);
    else if (key == "max_s") f.max_delay_s = parseNumber(key, value, text);
    else throw std::invalid_argument("fault '" + text + "': unknown key '" + key + "' (p, seed, at, min_s, max_s, max)");
  }
  if (!has_p) throw std::invalid_argument("fault '" + text + "': p=PROBABILITY is required");
  if (!(f.probability >= 0 && f.probability <= 1))
    throw std::invalid_argument("fault '" + text + "': p must be in [0, 1]");
  if (!(f.min_delay_s >= 0 && f.max_delay_s >= f.min_delay_s))
    throw std::invalid_argument("fault '" + text + "': delays must satisfy 0 <= min_s <= max_s");
  return f;
}

}  // namespace servotree::sim
