// One demonstration frame prepared as a servo / selection target: its RGB-D view, foreground
// mask, cached flow-ready grey image, TCP pose and camera mounting.
#pragma once

#include <string>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "servotree/servo/demo.hpp"
#include "servotree/servo/rgbd_geometry.hpp"

namespace servotree::servo {

struct DemoKeyframe {
  RgbdView view;
  cv::Mat mask;   // CV_8UC1, 255 = foreground
  cv::Mat gray;   // flowInputGray(view.rgb)
  Eigen::Isometry3d T_base_tcp = Eigen::Isometry3d::Identity();  // TCP pose when recorded
  Eigen::Isometry3d T_tcp_cam = Eigen::Isometry3d::Identity();
  std::string label;  // "demo 'tri_7' frame 12", for messages

  // Frame `frame` of `demo`, whose images must be loaded. Throws std::invalid_argument naming
  // the demo and frame if they are not, or if the index is out of range. `gray`, when given, is
  // the frame's cached flowInputGray (e.g. DemoSetEntry::first_gray).
  static DemoKeyframe fromDemo(const Demonstration& demo, std::size_t frame, const cv::Mat& gray = cv::Mat());
};

}  // namespace servotree::servo
