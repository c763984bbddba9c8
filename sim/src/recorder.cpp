#include "servotree/sim/recorder.hpp"

#include <cmath>

namespace servotree::sim {

namespace {

// The box's lid (and the rim of its holes) within `radius_m` of the hole centre, seen from the
// wrist camera: box pixels whose back-projected point lies near the hole and no lower than the
// lid's underside, so walls and the box floor seen through a hole stay out.
cv::Mat placeMask(const RenderedImages& images, const robot::CameraIntrinsics& K, const Eigen::Isometry3d& T_base_cam,
                  const Eigen::Isometry3d& T_base_hole, double lid_top_z_m, double lid_thickness_m,
                  double radius_m) {
  cv::Mat mask(images.mask.size(), CV_8UC1, cv::Scalar(0));
  const Eigen::Vector2d hole_xy = T_base_hole.translation().head<2>();
  for (int v = 0; v < mask.rows; ++v) {
    const auto* ids = images.mask.ptr<std::uint16_t>(v);
    const auto* depth = images.depth_m.ptr<float>(v);
    auto* out = mask.ptr<std::uint8_t>(v);
    for (int u = 0; u < mask.cols; ++u) {
      if (ids[u] != kBoxId || !(depth[u] > 0.0f)) continue;
      const double z = depth[u];
      const Eigen::Vector3d p_cam((u - K.cx) * z / K.fx, (v - K.cy) * z / K.fy, z);
      const Eigen::Vector3d p_base = T_base_cam * p_cam;
      if (p_base.z() < lid_top_z_m - lid_thickness_m - 1e-3) continue;
      if ((p_base.head<2>() - hole_xy).norm() <= radius_m) out[u] = 255;
    }
  }
  return mask;
}

// Servo targets by the expert's phases: see RecordedFrame::servo_target.
void markServoTargets(std::vector<RecordedFrame>& frames) {
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const bool last = i + 1 == frames.size();
    const auto ends = [&](ExpertPhase phase) { return frames[i].phase == phase && (last || frames[i + 1].phase != phase); };
    const bool before_gripper_change = !last && frames[i + 1].gripper_close_command != frames[i].gripper_close_command;
    frames[i].servo_target = i == 0 || ends(ExpertPhase::kPreGrasp) || ends(ExpertPhase::kOverHole) || before_gripper_change;
  }
}

}  // namespace

const char* partOf(ExpertPhase p) {
  switch (p) {
    case ExpertPhase::kApproach:
    case ExpertPhase::kPreGrasp:
    case ExpertPhase::kGrasp:
    case ExpertPhase::kClose: return "grasp";
    case ExpertPhase::kLift:
    case ExpertPhase::kOverHole:
    case ExpertPhase::kInsert:
    case ExpertPhase::kRelease: return "insert";
    default: return "retreat";
  }
}

Recording recordExpertEpisode(const SceneSpec& scene, std::uint64_t seed, const std::string& object,
                              const RecordOptions& options) {
  World world(scene, seed);
  SimRobotOptions robot_options;
  robot_options.image_width_px = options.width_px;
  robot_options.image_height_px = options.height_px;
  robot_options.render_options = options.render_options;
  robot_options.depth_noise = options.depth_noise;
  SimRobot robot(world, robot_options);
  if (options.before_recording) options.before_recording(robot);
  Expert expert(robot, object, options.expert);

  Recording rec;
  rec.scene = scene.name;
  rec.seed = seed;
  rec.object = object;
  rec.intrinsics = robot.wristIntrinsics();
  rec.T_tcp_cam = robot.T_tcp_cam();
  const int target_id = kFirstBlockId + expert.block();
  const Eigen::Isometry3d T_base_hole = world.holePose(scene.holeIndex(scene.blocks[expert.block()].hole));

  auto capture = [&](ExpertPhase phase) {
    RecordedFrame f;
    const RenderedImages images = robot.renderWrist();
    f.observation.rgb = images.rgb;
    f.observation.depth_m = images.depth_m;
    f.observation.intrinsics = rec.intrinsics;
    f.observation.T_base_tcp = world.T_base_tcp();
    f.observation.T_tcp_cam = rec.T_tcp_cam;
    f.observation.gripper_width_m = world.gripperWidth();
    f.observation.stamp_s = world.time();
    f.gripper_close_command = expert.gripperClosedCommand();
    f.T_base_block = world.blockPose(expert.block());
    f.phase = phase;
    f.part = partOf(phase);
    f.mask_shows_place = f.part != std::string("grasp");
    f.foreground_mask = f.mask_shows_place
                            ? placeMask(images, rec.intrinsics, world.T_base_tcp() * rec.T_tcp_cam, T_base_hole,
                                        world.lidTopZ(), scene.box.lid_thickness_m, options.place_mask_radius_m)
                            : cv::Mat(images.mask == target_id);
    rec.frames.push_back(f);
    if (options.on_frame) options.on_frame(robot, rec.frames.back());
  };

  capture(ExpertPhase::kApproach);
  while (!expert.finished()) {
    // The frame shows the state after the step, labelled with the command that produced it.
    const ExpertPhase phase = expert.phase();
    expert.step();
    if (expert.phase() == ExpertPhase::kFailed) break;
    capture(expert.phase() == ExpertPhase::kDone ? ExpertPhase::kRetreat : phase);
  }
  markServoTargets(rec.frames);
  rec.result = expert.run();  // settles the world and judges the block (no more frames)
  return rec;
}

}  // namespace servotree::sim
