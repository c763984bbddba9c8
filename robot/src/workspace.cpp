#include "servotree/robot/workspace.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace servotree::robot {
namespace {
const char* kAxis[3] = {"x", "y", "z"};
}

void Workspace::validate() const {
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(min_m[i]) || !std::isfinite(max_m[i]))
      throw std::invalid_argument(std::string("workspace: ") + kAxis[i] + " bound is not finite");
    if (min_m[i] > max_m[i]) {
      char buffer[160];
      std::snprintf(buffer, sizeof buffer, "workspace: %s minimum %.3f m exceeds maximum %.3f m", kAxis[i],
                    min_m[i], max_m[i]);
      throw std::invalid_argument(buffer);
    }
  }
}

std::optional<std::string> Workspace::violation(const Eigen::Vector3d& p) const {
  char buffer[160];
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(p[i])) return std::string("target ") + kAxis[i] + " is not finite";
    if (p[i] < min_m[i]) {
      std::snprintf(buffer, sizeof buffer, "target %s = %.3f m is below the workspace minimum %.3f m", kAxis[i],
                    p[i], min_m[i]);
      return std::string(buffer);
    }
    if (p[i] > max_m[i]) {
      std::snprintf(buffer, sizeof buffer, "target %s = %.3f m is above the workspace maximum %.3f m", kAxis[i],
                    p[i], max_m[i]);
      return std::string(buffer);
    }
  }
  return std::nullopt;
}

}  // namespace servotree::robot
