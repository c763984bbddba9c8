// Records a scripted-expert episode frame by frame: per control period the wrist observation,
// the servo anchor's mask (the block to pick while grasping, the box lid around its hole while
// inserting and retreating), the gripper command and width, the expert phase, the part
// ("grasp", "insert", "retreat") and whether the frame is a servo target. `servotree record` turns this into a demonstration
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
  /// CV_8UC1, 255 on the servo anchor: the target block in the grasp part; in the insert and
  /// retreat parts the box's lid within place_mask_radius_m of the target hole (the held block,
  /// which moves with the camera, is never in it).
  cv::Mat foreground_mask;
  bool mask_shows_place = false;   ///< the mask is the box lid, not the block
  /// A frame a replay servoes to: the first frame, the hover above the block (end of pre-grasp),
  /// the frame before the gripper closes, the hover above the hole (end of over-hole) and the
  /// frame before the gripper opens.
  bool servo_target = false;
  /// Ground truth, for checks only (never part of a demonstration): the target block's pose.
  Eigen::Isometry3d T_base_block = Eigen::Isometry3d::Identity();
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
  double place_mask_radius_m = 0.07;  ///< lid around the hole centre in the insert part's mask
  /// Called after every frame with the robot (e.g. to render the scene camera for a video).
  std::function<void(SimRobot&, const RecordedFrame&)> on_frame;
  /// Called once on the fresh world before the expert plans and the first frame is taken, to set
  /// the scene up unrecorded (e.g. take the blocks above the target off a tower); recording
  /// starts from the state it leaves. An exception it throws leaves recordExpertEpisode.
  std::function<void(SimRobot&)> before_recording;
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
