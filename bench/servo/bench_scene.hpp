// Shared set-up of the servo benchmarks: a demo view and a displaced live view of the block
// scene at a given resolution.
#pragma once

#include "servotree/servo/demo.hpp"
#include "servotree/servo/observation.hpp"
#include "support/servo_world.hpp"

namespace servotree::servo::bench {

struct BenchPair {
  Demonstration demo;
  Observation live;
};

inline BenchPair makePair(int width, int height) {
  testing::ServoWorld world;
  world.scene = testing::blockScene(true, true);
  world.intrinsics = testing::defaultIntrinsics(width, height);
  const Eigen::Isometry3d demo_pose = testing::gripperDown(0.0, 0.0, 0.28, 0.2);
  BenchPair pair;
  pair.demo = testing::demoFromView(world.renderAt(demo_pose), 1, "yellow", world.T_tcp_cam, demo_pose);
  world.T_base_tcp = testing::gripperDown(0.012, -0.008, 0.29, 0.2 + 0.1);
  pair.live = world.observe();
  return pair;
}

}  // namespace servotree::servo::bench
