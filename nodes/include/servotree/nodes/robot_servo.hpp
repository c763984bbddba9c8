// The robot's camera model and observations in the servo library's terms: robot/ and servo/ do
// not know each other, the task layer joins them.
#pragma once

#include "servotree/robot/observation.hpp"
#include "servotree/servo/observation.hpp"

namespace servotree::nodes {

inline servo::CameraIntrinsics toServoIntrinsics(const robot::CameraIntrinsics& k) {
  servo::CameraIntrinsics s;
  s.fx = k.fx_px;
  s.fy = k.fy_px;
  s.cx = k.cx_px;
  s.cy = k.cy_px;
  s.width = k.width_px;
  s.height = k.height_px;
  return s;
}

/// `arm_at_rest`: the robot's last motion report was not kMoving (see servo::Observation).
inline servo::Observation toServoObservation(const robot::Observation& o, bool arm_at_rest = true) {
  servo::Observation s;
  s.rgb = o.rgb;
  s.depth_m = o.depth_m;
  s.intrinsics = toServoIntrinsics(o.intrinsics);
  s.T_base_tcp = o.T_base_tcp;
  s.T_tcp_cam = o.T_tcp_cam;
  s.gripper_width_m = o.gripper_width_m;
  s.arm_at_rest = arm_at_rest;
  return s;
}

}  // namespace servotree::nodes
