#include "servotree/sim_servo/part_replay_trial.hpp"

#include "servotree/sim/block_verdict.hpp"

namespace servotree::sim_servo {

PartReplayResult runPartReplayTrial(const sim::SceneSpec& scene, const servo::Demonstration& demo,
                                    const std::vector<std::string>& parts, const std::string& object,
                                    servo::OpticalFlow& flow, const PartReplayParams& params,
                                    const LiveSceneSpec& live_spec, std::uint64_t seed, int trial) {
  PartReplayResult r;
  const int block = scene.blockIndex(object);
  LiveScene live = makeLiveScene(scene, demo.scene_seed, block, live_spec, seed, trial);
  r.live_seed = live.seed;
  r.block_move = live.move;
  sim::World& world = *live.world;
  if (params.fault) world.setFault(*params.fault);
  sim::SimRobot robot(world, demoSizedRobot(demo));

  bool carrying = false;
  for (const std::string& part : parts) {
    servo::SequenceTracker tracker(demo, part, flow, params.sequence);
    nodes::TrackerDriver driver(robot, tracker);
    nodes::DriverTick tick;
    std::vector<Eigen::Isometry3d> block_at_convergence;
    for (int i = 0; i < params.max_ticks_per_part; ++i) {
      const std::size_t converged_before = tracker.converged().size();
      const Eigen::Isometry3d T_block_before = world.blockPose(block);
      tick = driver.tick();
      ++r.ticks;
      // The convergence was decided on the observation taken before this tick's period.
      if (tracker.converged().size() > converged_before) block_at_convergence.push_back(T_block_before);
      if (tick.done() || tick.failed()) break;
      // A carried block that leaves the fingers shows in the width, as on a real gripper. The
      // width is what the robot's observation reports; read here without rendering a frame.
      if (carrying && tick.action.kind != servo::TrackerActionKind::SetGripper && world.gripperClosedCommand() &&
          !params.held.holds(world.gripperWidth())) {
        driver.halt();
        r.dropped = true;
        tick.error = "the block was lost while carrying (gripper width " +
                     std::to_string(world.gripperWidth() * 1000.0) + " mm)";
        break;
      }
    }
    for (std::size_t k = 0; k < tracker.converged().size(); ++k) {
      const servo::ConvergedServo& c = tracker.converged()[k];
      KeyframeError e;
      e.part = part;
      e.frame = c.frame;
      e.place = demo.frames[c.frame].mask_anchor == servo::MaskAnchor::Place;
      e.threshold = c.base_threshold;
      e.threshold_used = c.step.threshold;
      e.loss = c.step.loss.value_or(NAN);
      const Eigen::Isometry3d& T_demo_tcp = demo.frames[c.frame].T_base_tcp;
      Eigen::Isometry3d truth = e.place ? T_demo_tcp : live.motion * T_demo_tcp;
      if (!e.place && c.frame < params.demo_block_poses.size() && k < block_at_convergence.size())
        truth = block_at_convergence[k] * params.demo_block_poses[c.frame].inverse() * T_demo_tcp;
      e.error_mm = 1000.0 * (c.T_base_tcp.translation() - truth.translation()).norm();
      e.yaw_error_deg = yawDifferenceDeg(c.T_base_tcp, truth);
      r.keyframes.push_back(e);
    }
    if (!tick.done()) {
      r.failed_part = part;
      r.reason = tick.error.empty() ? "tick limit of " + std::to_string(params.max_ticks_per_part) + " reached" : tick.error;
      break;
    }
    if (part == "grasp") {
      r.grasped = params.held.holds(world.gripperWidth());
      carrying = r.grasped;
      if (!r.grasped) {
        r.failed_part = part;
        r.reason = "nothing held after the grasp (gripper width " + std::to_string(world.gripperWidth() * 1000.0) + " mm)";
        break;
      }
    }
    if (part == "insert") carrying = false;
  }
  world.stepFor(1.5);  // let the block settle before judging
  r.sim_time_s = world.time();
  const sim::BlockStatus s = world.blockStatus(block);
  sim::BlockHistory history;
  history.dropped = r.dropped;
  history.not_grasped = !r.grasped;
  r.verdict = sim::toString(sim::judgeBlock(s, history));
  return r;
}

}  // namespace servotree::sim_servo
