// Shared helpers for the simulation tests: the shipped scenes, loaded once per call.
#pragma once

#include <string>

#include "servotree/sim/scene.hpp"

namespace servotree::sim::test {

inline std::string scenePath(const std::string& name) {
  return std::string(SERVOTREE_SOURCE_DIR) + "/sim/scenes/" + name + ".json";
}
inline SceneSpec shippedScene(const std::string& name) { return loadScene(scenePath(name)); }

}  // namespace servotree::sim::test
