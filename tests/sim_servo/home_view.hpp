// The wrist camera's view at the home pose of a scene as it starts for a seed, with the object
// ids of its pixels: for tests that compare what demonstrations and live scenes show.
#pragma once

#include <cstdint>

#include "servotree/servo/observation.hpp"
#include "servotree/sim/sim_robot.hpp"
#include "servotree/sim/world.hpp"

namespace servotree::sim::test {

struct HomeView {
  servo::Observation live;
  cv::Mat ids;  // CV_16UC1 object ids (visual.hpp)
};

inline HomeView homeView(const SceneSpec& scene, std::uint64_t seed) {
  World world(scene, seed);
  world.stepFor(0.25);
  SimRobot robot(world);
  HomeView out;
  out.live = robot.observe();
  out.ids = robot.renderWrist().mask;
  return out;
}

}  // namespace servotree::sim::test
