// Records a scripted-expert episode frame by frame: per control period the wrist observation,
// the foreground mask of the target block, the gripper command and width, the expert phase and
// the part ("grasp", "insert", "retreat"). `servotree record` turns this into a demonstration
// (servo's on-disk format); sim itself writes no demo files.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "servotree/robot/observation.hpp"
#include "servotree/sim/expert.hpp"

namespace servotree::sim {

struct RecordedFrame {
  robot::Observation observation;  ///< rgb, depth_m, T_base_tcp, gripper width, stamp
  cv::Mat foreground_mask;         ///< CV_8UC1, 255 where the target block is seen
  bool gripper_close_command = false;
  ExpertPhase phase = ExpertPhase::kApproach;
  std::string part;                ///< "grasp" (up to the grasp), "insert" (lift .. release), "retreat"
};

struct RecordOptions {
  int width_px = 256;
  int height_px = 256;
  RenderOptions render_options;
  DepthNoiseSpec depth_noise;
  ExpertOptions expert;
  /// Called after every frame with the robot (e.g. to render the scene camera for a video).
  std::function<void(SimRobot&, const RecordedFrame&)> on_frame;
};

struct Recording {
  std::string scene;
  std::uint64_t seed = 0;
  std::string object;
  robot::CameraIntrinsics intrinsics;
  Eigen::Isometry3d T_tcp_cam = Eigen::Isometry3d::Identity();
  std::vector<RecordedFrame> frames;
  EpisodeResult result;
};

/// Part of the demonstration a phase belongs to.
const char* partOf(ExpertPhase phase);

/// Runs the expert on `object` in a fresh world of `scene` and `seed`, recording every frame.
/// Throws std::invalid_argument for an unknown object, RenderError when GL is unavailable.
Recording recordExpertEpisode(const SceneSpec& scene, std::uint64_t seed, const std::string& object,
                              const RecordOptions& options = {});

}  // namespace servotree::sim
