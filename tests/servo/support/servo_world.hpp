// A perfect robot in the synthetic scene for servo tests: the TCP goes exactly where it is told,
// and the wrist camera renders the scene from T_base_tcp * T_tcp_cam. The base frame is the
// world frame of the scene.
#pragma once

#include "servotree/servo/observation.hpp"
#include "support/synthetic_scene.hpp"

namespace servotree::servo::testing {

// Gripper pointing down (TCP z = -world z) at (x, y, z), rotated yaw_rad about the vertical.
inline Eigen::Isometry3d gripperDown(double x, double y, double z, double yaw_rad = 0.0) {
  return Eigen::Translation3d(x, y, z) * Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX());
}

struct ServoWorld {
  Scene scene;
  CameraIntrinsics intrinsics = defaultIntrinsics(128, 128);
  Eigen::Isometry3d T_tcp_cam = testTcpCam();
  Eigen::Isometry3d T_base_tcp = Eigen::Isometry3d::Identity();

  RenderedView renderAt(const Eigen::Isometry3d& T_base_tcp_at) const {
    return render(scene, intrinsics, T_base_tcp_at * T_tcp_cam);
  }
  Observation observe() const {
    const RenderedView v = renderAt(T_base_tcp);
    Observation o;
    o.rgb = v.view.rgb;
    o.depth_m = v.view.depth_m;
    o.intrinsics = intrinsics;
    o.T_base_tcp = T_base_tcp;
    o.T_tcp_cam = T_tcp_cam;
    return o;
  }
};

}  // namespace servotree::servo::testing
