// A tiny ray-caster for tests and benchmarks: a textured table plane and textured boxes, seen by
// a pinhole RGB-D camera. Gives RGB, metric depth, per-object masks and ground-truth flow, so the
// servo code can be checked against known transforms without a simulator.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "servotree/servo/camera.hpp"
#include "servotree/servo/demo.hpp"
#include "servotree/servo/rgbd_geometry.hpp"

namespace servotree::servo::testing {

struct Box {
  Eigen::Isometry3d T_world_box = Eigen::Isometry3d::Identity();  // box centre and axes
  Eigen::Vector3d half_extent_m{0.02, 0.02, 0.015};
  Eigen::Vector3d colour{230, 200, 40};  // base R, G, B
  int id = 1;                            // mask id (0 is the table)
};

struct Scene {
  std::vector<Box> boxes;
  double table_z_m = 0.0;
  double texture_phase = 0.0;  // shifts the table texture, to make distinct scenes
};

struct RenderedView {
  RgbdView view;
  cv::Mat object_id;  // CV_32SC1: box id, 0 table, -1 nothing
  Eigen::Isometry3d T_world_cam;
  cv::Mat mask(int id) const;  // CV_8UC1 255 where object_id == id
};

// 256x256, 60 degree field of view.
CameraIntrinsics defaultIntrinsics(int width = 256, int height = 256);

// Camera at height_m above the world point (x, y, 0), optical axis straight down, yaw_rad
// about the vertical.
Eigen::Isometry3d cameraLookingDown(double x, double y, double height_m, double yaw_rad = 0.0);

RenderedView render(const Scene& scene, const CameraIntrinsics& K, const Eigen::Isometry3d& T_world_cam);

// Ground-truth flow from view a to view b (same scene): CV_32FC2; pixels that are occluded in
// b or leave it are NaN.
cv::Mat groundTruthFlow(const RenderedView& a, const RenderedView& b);

// A one-frame demo of the view (mask of object `id`), for selection tests.
Demonstration demoFromView(const RenderedView& v, int id, const std::string& name,
                           const Eigen::Isometry3d& T_tcp_cam, const Eigen::Isometry3d& T_base_tcp);

// The usual wrist camera mounting for tests: camera 5 cm in front of the TCP, looking along
// the TCP z axis (so a gripper pointing down has a camera looking down).
Eigen::Isometry3d testTcpCam();

// The yellow block scene used across tests, with an optional second (blue) block.
Scene blockScene(bool yellow, bool blue, double yellow_yaw_rad = 0.3);

}  // namespace servotree::servo::testing
