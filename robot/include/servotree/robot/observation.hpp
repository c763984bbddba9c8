// What a robot sees and knows about itself at one instant: wrist RGB-D image, camera model, poses.
// Produced by Robot::observe(); consumed by the servo library and the task nodes.
#pragma once

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

namespace servotree::robot {

/// Pinhole intrinsics in pixels (no distortion): u = fx * x / z + cx, v = fy * y / z + cy.
struct CameraIntrinsics {
  int width_px = 0;
  int height_px = 0;
  double fx_px = 0.0;
  double fy_px = 0.0;
  double cx_px = 0.0;
  double cy_px = 0.0;
};

/// One observation. Images are owned by the observation (cv::Mat reference counting).
struct Observation {
  cv::Mat rgb;          ///< CV_8UC3, RGB channel order (not OpenCV's BGR), height x width
  cv::Mat depth_m;      ///< CV_32FC1, metric depth along the optical axis in metres; 0 = no reading
  CameraIntrinsics intrinsics;
  Eigen::Isometry3d T_base_tcp = Eigen::Isometry3d::Identity();  ///< TCP pose in the robot base frame
  Eigen::Isometry3d T_tcp_cam = Eigen::Isometry3d::Identity();   ///< camera (optical, z forward) in the TCP frame
  double gripper_width_m = 0.0;  ///< measured distance between the finger pads
  double stamp_s = 0.0;          ///< time of the observation (simulated time in the simulation)
};

}  // namespace servotree::robot
