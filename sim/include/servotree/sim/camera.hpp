// Where the simulated cameras sit: the wrist camera on the hand (pose in the TCP frame from the
// scene file) and a fixed scene camera for pictures and videos; plus a D435-like depth-noise model.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>

#include "servotree/robot/observation.hpp"
#include "servotree/sim/renderer.hpp"
#include "servotree/sim/scene.hpp"

namespace servotree::sim {

/// Wrist camera optical frame (z forward, x right, y down) in the TCP frame: at p_tcp_cam_m,
/// looking along the tool z axis tilted by pitch_rad about the tool y axis.
Eigen::Isometry3d wristCameraPose(const CameraSpec& spec);

/// Optical frame at `eye_m` looking at `target_m` with image "up" towards `up` (base frame).
Eigen::Isometry3d lookAt(const Eigen::Vector3d& eye_m, const Eigen::Vector3d& target_m,
                         const Eigen::Vector3d& up = Eigen::Vector3d::UnitZ());

/// The wrist camera view for the current TCP pose, at a resolution (D435-like intrinsics), with
/// the camera variations of `spec`: rendered from wristCameraPose(spec) * T_camreported_cam (a
/// mounting error) and with its image noise.
CameraView wristView(const CameraSpec& spec, const Eigen::Isometry3d& T_base_tcp, int width_px, int height_px);

/// The fixed scene camera: in front of and above the table, looking at the box and blocks.
CameraView sceneView(const SceneSpec& scene, int width_px, int height_px);

/// D435-like depth errors: Gaussian noise growing with the square of the distance
/// (sigma = z^2 * subpixel_px / (fx * baseline_m)), no reading (0) closer than min_range_m or
/// farther than max_range_m, random dropouts and dropouts at depth edges.
struct DepthNoiseSpec {
  bool enabled = false;
  double baseline_m = 0.050;
  double subpixel_px = 0.08;
  double min_range_m = 0.07;
  double max_range_m = 3.0;
  double dropout_probability = 0.003;
  double edge_step_m = 0.02;           ///< depth jump that counts as an edge
  double edge_dropout_probability = 0.4;
};

/// The command line's --depth-noise: "off" (exact depth, the default of every command and of
/// the measured figures) or "d435" (the model above with its defaults). Throws
/// std::invalid_argument naming the text otherwise.
DepthNoiseSpec parseDepthNoise(const std::string& text);

/// Applies the noise model in place, drawing from `seed` (same seed, same noise).
void applyDepthNoise(cv::Mat& depth_m, const robot::CameraIntrinsics& intrinsics, const DepthNoiseSpec& spec,
                     std::uint64_t seed);

}  // namespace servotree::sim
