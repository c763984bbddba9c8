// What a robot sees and knows about itself at one instant: the wrist camera's RGB-D frame and
// intrinsics, the TCP pose, the camera mounting, the finger opening. Robot::observe() fills it;
// the servo library and the task nodes read it as it is.
#pragma once

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "servotree/types/camera_intrinsics.hpp"

namespace servotree::types {

/// Images are owned by the observation (cv::Mat reference counting).
struct Observation {
  cv::Mat rgb;      ///< CV_8UC3, RGB channel order (not OpenCV's BGR), height x width
  cv::Mat depth_m;  ///< CV_32FC1, depth along the optical axis in metres, registered to rgb; 0 = no reading
  CameraIntrinsics intrinsics;
  Eigen::Isometry3d T_base_tcp = Eigen::Isometry3d::Identity();  ///< TCP pose in the robot base frame
  Eigen::Isometry3d T_tcp_cam = Eigen::Isometry3d::Identity();   ///< camera (optical, z forward) in the TCP frame
  double gripper_width_m = 0.0;  ///< measured distance between the finger pads
  double stamp_s = 0.0;          ///< time of the observation (simulated time in the simulation)
  /// False while the last commanded motion is still being executed: a servo step on such a view
  /// would chase a pose the arm is only passing through.
  bool arm_at_rest = true;
};

}  // namespace servotree::types
