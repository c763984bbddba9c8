// The robot's camera model and observations in the servo library's terms (the two libraries
// do not know each other; the command meets both).
#pragma once

#include "servotree/robot/observation.hpp"
#include "servotree/servo/observation.hpp"

namespace servotree::cli::sim_util {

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

inline servo::Observation toServoObservation(const robot::Observation& o) {
  servo::Observation s;
  s.rgb = o.rgb;
  s.depth_m = o.depth_m;
  s.intrinsics = toServoIntrinsics(o.intrinsics);
  s.T_base_tcp = o.T_base_tcp;
  s.T_tcp_cam = o.T_tcp_cam;
  return s;
}

}  // namespace servotree::cli::sim_util
