#include "servotree/sim/recorder.hpp"

namespace servotree::sim {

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
  Expert expert(robot, object, options.expert);

  Recording rec;
  rec.scene = scene.name;
  rec.seed = seed;
  rec.object = object;
  rec.intrinsics = robot.wristIntrinsics();
  rec.T_tcp_cam = robot.T_tcp_cam();
  const int target_id = kFirstBlockId + expert.block();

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
    f.foreground_mask = images.mask == target_id;
    f.gripper_close_command = expert.gripperClosedCommand();
    f.phase = phase;
    f.part = partOf(phase);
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
  rec.result = expert.run();  // settles the world and judges the block (no more frames)
  return rec;
}

}  // namespace servotree::sim
