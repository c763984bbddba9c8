// Shared helpers for the simulation tests: the shipped scenes, loaded once per call.
#pragma once

#include <string>

#include "servotree/sim/scene.hpp"
#include "servotree/sim/sim_robot.hpp"

namespace servotree::sim::test {

inline std::string scenePath(const std::string& name) {
  return std::string(SERVOTREE_SOURCE_DIR) + "/sim/scenes/" + name + ".json";
}
inline SceneSpec shippedScene(const std::string& name) { return loadScene(scenePath(name)); }

// A SimRobot that does not render: physics-only tests run faster without the camera.
inline SimRobotOptions noRender() {
  SimRobotOptions o;
  o.render = false;
  return o;
}

}  // namespace servotree::sim::test
