// A recorded-looking grasp demonstration in the synthetic block scene: approach, slow descent,
// close, lift, move. Nine frames, parts "grasp" (0-5) and "lift" (6-8), no keyframe flags.
#pragma once

#include "support/servo_world.hpp"

namespace servotree::servo::testing {

inline Demonstration makeGraspDemo(const ServoWorld& world) {
  const Eigen::Isometry3d P0 = gripperDown(0.0, 0.0, 0.28, 0.2);
  const auto along = [&](double x, double z) { return P0 * Eigen::Translation3d(x, 0.0, z); };
  const std::vector<Eigen::Isometry3d> poses = {along(0, 0),     along(0, 0.02), along(0, 0.04),
                                                along(0, 0.049), along(0, 0.05), along(0, 0.05),
                                                along(0, 0.03),  along(0, 0.0),  along(0.03, -0.02)};
  Demonstration demo;
  demo.name = "grasp_yellow";
  demo.task = "test";
  demo.target_object = "yellow";
  demo.intrinsics = world.intrinsics;
  demo.T_tcp_cam = world.T_tcp_cam;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const RenderedView v = world.renderAt(poses[i]);
    DemoFrame f;
    f.T_base_tcp = poses[i];
    f.gripper_command = i < 5 ? GripperCommand::kOpen : GripperCommand::kClose;
    f.gripper_width_m = i < 5 ? 0.08 : 0.04;
    f.part = i <= 5 ? "grasp" : "lift";
    f.rgb = v.view.rgb;
    f.depth_m = v.view.depth_m;
    f.mask = v.mask(1);
    demo.frames.push_back(f);
  }
  return demo;
}

}  // namespace servotree::servo::testing
