// What the servo code needs to know about the robot's present state: the wrist camera's RGB-D
// frame and intrinsics, the TCP pose and the camera mounting. Filled by the caller from whatever
// robot API it has (servo/ depends on none).
#pragma once

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "servotree/servo/rgbd_geometry.hpp"

namespace servotree::servo {

struct Observation {
  cv::Mat rgb;                 // CV_8UC3, R, G, B
  cv::Mat depth_m;             // CV_32FC1 metres, 0 = no reading, registered to rgb
  CameraIntrinsics intrinsics;
  Eigen::Isometry3d T_base_tcp = Eigen::Isometry3d::Identity();  // TCP pose in the robot base
  Eigen::Isometry3d T_tcp_cam = Eigen::Isometry3d::Identity();   // camera pose in the TCP frame
  double gripper_width_m = 0.0;  // measured distance between the finger pads
  // False while the last commanded motion is still being executed (the robot's motion report
  // says so): a servo step on such a view would chase a pose the arm is only passing through.
  bool arm_at_rest = true;

  RgbdView view() const { return {rgb, depth_m, intrinsics}; }
};

}  // namespace servotree::servo
