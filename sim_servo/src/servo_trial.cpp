#include "servotree/sim_servo/servo_trial.hpp"

namespace servotree::sim_servo {

std::vector<std::size_t> servoedKeyframes(const servo::Demonstration& demo, servo::OpticalFlow& flow,
                                          const std::string& part) {
  const servo::SequenceTracker tracker(demo, part, flow);
  std::vector<std::size_t> frames;
  for (const servo::PlanItem& item : tracker.plan())
    if (item.kind == servo::PlanItem::Kind::Servo) frames.push_back(item.frame);
  return frames;
}

std::size_t firstServoedKeyframe(const servo::Demonstration& demo, servo::OpticalFlow& flow,
                                 const std::string& part) {
  const std::vector<std::size_t> frames = servoedKeyframes(demo, flow, part);
  if (frames.empty()) throw std::invalid_argument("demo '" + demo.name + "' part '" + part + "' has no servoed keyframe");
  return frames.front();
}

sim::SimRobotOptions demoSizedRobot(const servo::Demonstration& demo) {
  sim::SimRobotOptions options;
  options.image_width_px = demo.intrinsics.width;
  options.image_height_px = demo.intrinsics.height;
  return options;
}

TrialResult runServoTrial(const sim::SceneSpec& scene, const servo::Demonstration& demo, std::size_t frame,
                          const std::string& object, const TrialOffset& offset, servo::OpticalFlow& flow,
                          const TrialParams& params, const LiveSceneSpec& live_spec,
                          std::uint64_t seed, int trial) {
  TrialResult r;
  const int block = scene.blockIndex(object);
  LiveScene live = makeLiveScene(scene, demo.scene_seed, block, live_spec, seed, trial);
  r.live_seed = live.seed;
  r.block_move = live.move;
  sim::World& world = *live.world;
  sim::SimRobot robot(world, demoSizedRobot(demo));

  const Eigen::Isometry3d T_demo = live.motion * demo.frames.at(frame).T_base_tcp;
  Eigen::Isometry3d T_start = T_demo;
  T_start.translation() += Eigen::Vector3d(offset.dx_m, offset.dy_m, 0);
  T_start.linear() = Eigen::AngleAxisd(offset.dyaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix() * T_demo.linear();
  int periods = 0;
  const robot::CommandResult start = robot.commandTcp(robot::TcpTarget::fullPose(T_start));
  if (!start) {
    r.status = "start refused";
    r.reason = start.error;
    return r;
  }
  const robot::MotionReport reached = sim::advanceUntilSettled(robot, params.max_advances_per_move, periods);
  r.start_reached = reached.state == robot::MotionState::kReached;
  r.start_error_mm = 1000.0 * (world.T_base_tcp().translation() - T_demo.translation()).norm();
  r.start_yaw_error_deg = yawDifferenceDeg(world.T_base_tcp(), T_demo);
  if (!r.start_reached) {
    r.status = "start not reached";
    r.reason = reached.message;
    return r;
  }

  // Measured from here: the blocks settle onto the table (a fraction of a millimetre) meanwhile.
  const Eigen::Vector3d block_start = world.blockPose(block).translation();
  servo::KeyframeServo servo(servo::DemoKeyframe::fromDemo(demo, frame), params.threshold, flow, params.servo);
  for (;;) {
    const servo::ServoStep step = servo.step(robot.observe());
    r.steps = step.step;
    if (step.loss) r.last_loss = *step.loss;
    if (step.status == servo::ServoStatus::FitFailed) {
      ++r.fit_failures;
      robot.advance();  // hold still for one period and observe again
      ++r.control_periods;
      continue;
    }
    if (step.status == servo::ServoStatus::Failed) {
      r.status = servo::toString(step.status);
      r.reason = step.reason;
      break;
    }
    // Moving or Converged: both carry a goal (for Converged, the last small correction).
    const robot::CommandResult c = robot.commandTcp(robot::TcpTarget::fullPose(*step.T_base_tcp_goal));
    if (!c) {
      r.status = "goal refused";
      r.reason = c.error;
      break;
    }
    const robot::MotionReport m = sim::advanceUntilSettled(robot, params.max_advances_per_move, r.control_periods);
    if (m.state == robot::MotionState::kFault) {
      r.status = "robot fault";
      r.reason = m.message;
      break;
    }
    if (step.status == servo::ServoStatus::Converged) {
      r.converged = true;
      r.status = servo::toString(step.status);
      break;
    }
  }
  const Eigen::Isometry3d T_end = world.T_base_tcp();
  r.error_mm = 1000.0 * (T_end.translation() - T_demo.translation()).norm();
  r.yaw_error_deg = yawDifferenceDeg(T_end, T_demo);
  r.rotation_error_deg = robot::rotationDistance(T_end, T_demo) * 180.0 / M_PI;
  r.block_drift_mm = 1000.0 * (world.blockPose(block).translation() - block_start).norm();
  return r;
}

}  // namespace servotree::sim_servo
