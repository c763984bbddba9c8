#include "servotree/sim/sim_robot.hpp"

#include <cmath>

#include "servotree/robot/pose.hpp"
#include "servotree/sim/ik.hpp"

namespace servotree::sim {
namespace {

// Minimum-jerk time scaling: smooth start and stop, peak speed 1.875x the mean.
double minJerk(double s) { return s * s * s * (10 - 15 * s + 6 * s * s); }

Eigen::Isometry3d interpolate(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double s) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = (1 - s) * a.translation() + s * b.translation();
  T.linear() = Eigen::Quaterniond(a.linear()).slerp(s, Eigen::Quaterniond(b.linear())).toRotationMatrix();
  return T;
}

}  // namespace

struct SimRobot::Impl {
  World& world;
  SimRobotOptions options;
  std::unique_ptr<Renderer> renderer;
  int substeps = 12;
  double period = 0.05;

  JointVector q_cmd;  // joint set-point at the end of the last control period
  bool moving = false;
  bool halted = true;
  Eigen::Isometry3d path_start, path_goal;
  double path_duration = 0, path_time = 0, settle_time = 0;
  robot::MotionReport report;

  Impl(World& w, const SimRobotOptions& o) : world(w), options(o) {
    options.workspace.validate();
    const double rate = world.scene().physics.rate_hz, control = world.scene().physics.control_rate_hz;
    substeps = std::max(1, static_cast<int>(std::lround(rate / control)));
    period = substeps * world.timeStep();
    q_cmd = world.jointPositions();
  }

  IkOptions ikOptions() const {
    IkOptions o;
    o.seed = static_cast<std::uint64_t>(world.stepCount()) + 1;
    return o;
  }

  void hold(const JointVector& q) {
    q_cmd = q;
    world.setJointTargets(q, JointVector::Zero());
  }

  robot::MotionReport advance() {
    const JointVector q_from = q_cmd;
    JointVector q_to = q_cmd;
    if (moving && !halted) {
      path_time = std::min(path_time + period, path_duration);
      const double s = path_duration > 0 ? minJerk(path_time / path_duration) : 1.0;
      const IkResult ik = solveIk(interpolate(path_start, path_goal, s), q_cmd, ikOptions());
      const double max_step = 1.5 * 2.175 * period;
      if (!ik.q || (*ik.q - q_cmd).cwiseAbs().maxCoeff() > max_step) {
        hold(world.jointPositions());
        moving = false;
        report.state = robot::MotionState::kFault;
        report.message = ik.q ? "joint solution jumps on the way (the path passes a singularity)" : ik.message;
      } else {
        q_to = *ik.q;
      }
    }
    const JointVector qd = (q_to - q_from) / period;
    for (int k = 0; k < substeps; ++k) {
      const double a = double(k + 1) / substeps;
      world.setJointTargets(q_from + a * (q_to - q_from), qd);
      world.step();
    }
    q_cmd = q_to;
    world.setJointTargets(q_cmd, JointVector::Zero());
    report.gripper_moving = world.gripperMoving();
    if (!moving) return report;

    const JointVector q = world.jointPositions();
    const double tracking = (q - q_cmd).cwiseAbs().maxCoeff();
    if (tracking > options.blocked_error_rad) {
      hold(q);
      moving = false;
      report.state = robot::MotionState::kBlocked;
      report.message = "motion blocked by contact (joint tracking error " + std::to_string(tracking) + " rad)";
      return report;
    }
    if (path_time >= path_duration) {
      const Eigen::Isometry3d T = world.T_base_tcp();
      const double pe = (T.translation() - path_goal.translation()).norm();
      const double ae = robot::rotationDistance(T, path_goal);
      if (pe <= options.position_tolerance_m && ae <= options.angle_tolerance_rad &&
          world.jointVelocities().cwiseAbs().maxCoeff() < 0.05) {
        moving = false;
        report.state = robot::MotionState::kReached;
        report.message.clear();
      } else if ((settle_time += period) > options.settle_timeout_s) {
        hold(q);
        moving = false;
        report.state = robot::MotionState::kBlocked;
        report.message = "target not reached within tolerance (" + std::to_string(pe * 1000) + " mm off)";
      }
    }
    return report;
  }

  robot::CommandResult command(const robot::TcpTarget& target) {
    robot::CommandResult r;
    if (auto v = options.workspace.violation(target.T_base_tcp.translation())) {
      r.error = *v;
      return r;
    }
    if (!(target.max_speed_mps > 0) || !(target.max_yaw_rate_radps > 0)) {
      r.error = "target speed limits must be > 0";
      return r;
    }
    const IkResult ik = solveIk(target.T_base_tcp, q_cmd, ikOptions());
    if (!ik.q) {
      r.error = "target unreachable: " + ik.message;
      return r;
    }
    // Start from where the set-point is, so a new target mid-motion continues smoothly.
    path_start = PandaModel::forwardTcp(q_cmd);
    path_goal = target.T_base_tcp;
    const double distance = (path_goal.translation() - path_start.translation()).norm();
    const double angle = robot::rotationDistance(path_start, path_goal);
    path_duration = 1.875 * std::max(distance / target.max_speed_mps, angle / target.max_yaw_rate_radps);
    path_duration = std::max(path_duration, period);
    path_time = 0;
    settle_time = 0;
    moving = true;
    halted = false;
    report.state = robot::MotionState::kMoving;
    report.message.clear();
    r.accepted = true;
    return r;
  }

  Renderer& ensureRenderer() {
    if (!renderer) renderer = std::make_unique<Renderer>(world, options.render_options);
    return *renderer;
  }

  RenderedImages renderWrist() {
    if (!options.render) throw std::logic_error("SimRobot: rendering is off (SimRobotOptions::render)");
    const CameraView view =
        wristView(world.scene().wrist_camera, world.T_base_tcp(), options.image_width_px, options.image_height_px);
    RenderedImages images = ensureRenderer().render(world, view);
    applyDepthNoise(images.depth_m, view.intrinsics, options.depth_noise,
                    world.seed() * 1000003 + static_cast<std::uint64_t>(world.stepCount()));
    return images;
  }
};

SimRobot::SimRobot(World& world, const SimRobotOptions& options) : impl_(std::make_unique<Impl>(world, options)) {}
SimRobot::~SimRobot() = default;

robot::Observation SimRobot::observe() {
  robot::Observation o;
  o.T_base_tcp = impl_->world.T_base_tcp();
  o.T_tcp_cam = T_tcp_cam();
  o.intrinsics = wristIntrinsics();
  o.gripper_width_m = impl_->world.gripperWidth();
  o.stamp_s = impl_->world.time();
  if (impl_->options.render) {
    RenderedImages images = impl_->renderWrist();
    o.rgb = images.rgb;
    o.depth_m = images.depth_m;
  }
  return o;
}

robot::CommandResult SimRobot::commandTcp(const robot::TcpTarget& target) { return impl_->command(target); }
void SimRobot::commandGripper(robot::GripperCommand c) { impl_->world.commandGripper(c == robot::GripperCommand::kClose); }
robot::MotionReport SimRobot::advance() { return impl_->advance(); }
void SimRobot::halt() {
  impl_->hold(impl_->world.jointPositions());
  impl_->moving = false;
  impl_->halted = true;
  impl_->report.state = robot::MotionState::kIdle;
}
const robot::Workspace& SimRobot::workspace() const { return impl_->options.workspace; }
double SimRobot::controlPeriod() const { return impl_->period; }
World& SimRobot::world() { return impl_->world; }
RenderedImages SimRobot::renderWrist() { return impl_->renderWrist(); }
Renderer& SimRobot::renderer() { return impl_->ensureRenderer(); }
Eigen::Isometry3d SimRobot::T_tcp_cam() const { return wristCameraPose(impl_->world.scene().wrist_camera); }
robot::CameraIntrinsics SimRobot::wristIntrinsics() const {
  return d435Intrinsics(impl_->options.image_width_px, impl_->options.image_height_px,
                        impl_->world.scene().wrist_camera.fx_per_width);
}

}  // namespace servotree::sim
