// A small random demonstration (tiny images, a few frames) for tests of the demo store.
#pragma once

#include <cstdint>
#include <random>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "servotree/servo/demo.hpp"

namespace servotree::servo::testing {

inline Demonstration makeSmallDemo(std::uint32_t seed, int frames = 3, int width = 32, int height = 24) {
  std::mt19937 rng(seed);
  Demonstration demo;
  demo.name = "small";
  demo.task = "shape_sorting";
  demo.scene_seed = seed;
  demo.target_object = "triangle_yellow";
  demo.intrinsics = {40.0, 41.5, width / 2.0 - 0.5, height / 2.0 + 0.25, width, height};
  demo.T_tcp_cam = Eigen::Translation3d(0.05, -0.01, 0.02) *
                   Eigen::AngleAxisd(0.3, Eigen::Vector3d(0.2, 0.3, 1.0).normalized());
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<int> counts(0, 20000);  // depth in 0.1 mm counts, 0 = no reading
  for (int i = 0; i < frames; ++i) {
    DemoFrame f;
    f.T_base_tcp = Eigen::Translation3d(0.4 + 0.01 * i, 0.1, 0.3 - 0.02 * i) *
                   Eigen::AngleAxisd(3.14159 - 0.1 * i, Eigen::Vector3d::UnitZ());
    f.gripper_command = i + 1 == frames ? GripperCommand::kClose : GripperCommand::kOpen;
    f.gripper_width_m = i + 1 == frames ? 0.021 : 0.08;
    f.keyframe = i == 0 || i + 1 == frames;
    f.part = i < 2 ? "grasp" : "insert";
    f.rgb.create(height, width, CV_8UC3);
    f.depth_m.create(height, width, CV_32FC1);
    f.mask.create(height, width, CV_8UC1);
    for (int v = 0; v < height; ++v)
      for (int u = 0; u < width; ++u) {
        f.rgb.at<cv::Vec3b>(v, u) = cv::Vec3b(byte(rng), byte(rng), byte(rng));
        f.depth_m.at<float>(v, u) = static_cast<float>(counts(rng) * kDefaultDepthUnit_m);
        f.mask.at<std::uint8_t>(v, u) = byte(rng) < 100 ? 255 : 0;
      }
    demo.frames.push_back(f);
  }
  return demo;
}

}  // namespace servotree::servo::testing
