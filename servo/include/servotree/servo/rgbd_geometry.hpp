// Pinhole back-projection and projection between pixels and 3-D points in the camera frame,
// and the RGB-D view type (colour + metric depth + intrinsics) the servo code works on.
#pragma once

#include <optional>
#include <string>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "servotree/servo/camera.hpp"

namespace servotree::servo {

// One registered RGB-D image: rgb CV_8UC3 (R, G, B), depth_m CV_32FC1 metres (0 = no reading),
// both intrinsics.width x intrinsics.height.
struct RgbdView {
  cv::Mat rgb;
  cv::Mat depth_m;
  CameraIntrinsics intrinsics;
};

// Throws std::invalid_argument naming `what` ("live view", "demo 'tri_7' frame 0") if the view's
// images are missing, of the wrong type, or not of the intrinsics' size.
void checkRgbdView(const RgbdView& view, const std::string& what);

// Point in the camera frame (metres) seen at pixel (u, v) with depth depth_m along the optical axis.
inline Eigen::Vector3d backProject(const CameraIntrinsics& K, double u, double v, double depth_m) {
  return {(u - K.cx) / K.fx * depth_m, (v - K.cy) / K.fy * depth_m, depth_m};
}

// Pixel of a camera-frame point; nullopt behind or on the camera plane.
inline std::optional<Eigen::Vector2d> project(const CameraIntrinsics& K, const Eigen::Vector3d& p_cam) {
  if (!(p_cam.z() > 1e-9)) return std::nullopt;
  return Eigen::Vector2d(K.fx * p_cam.x() / p_cam.z() + K.cx, K.fy * p_cam.y() / p_cam.z() + K.cy);
}

}  // namespace servotree::servo
