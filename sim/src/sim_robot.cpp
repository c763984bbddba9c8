#include "servotree/sim/sim_robot.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "servotree/robot/pose.hpp"
#include "servotree/sim/ik.hpp"

namespace servotree::sim {
namespace {

// Minimum-jerk time scaling: smooth start and stop, peak speed 1.875x the mean.
double minJerk(double s) { return s * s * s * (10 - 15 * s + 6 * s * s); }
constexpr double kMinJerkPeakSpeed = 1.875;

// The set-points stay this far inside Franka's limits, so the motors' tracking does not
// carry the measured joint motion over them.
constexpr double kLimitShare = 0.9;
// A set-point speeds up by at most this share of a joint's acceleration limit per period.
constexpr double kAccelerationShare = 0.5;

// "joint 7 needs 3.12 rad/s (limit 2.61)"
std::string limitText(int joint, double needed, double limit, const char* unit) {
  char text[160];
  std::snprintf(text, sizeof text, "joint %d needs %.2f %s (limit %.2f)", joint + 1, needed, unit, limit);
  return text;
}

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
  SimRobot::TimeSpent time_spent;
  Eigen::Isometry3d path_start, path_goal;
  double path_duration = 0, path_time = 0, settle_time = 0;
  robot::MotionReport report;
  std::string slowed;  // why the motion runs slower than asked (a joint limit), empty if it does not
  JointVector qd_cmd = JointVector::Zero();  // set-point velocity over the last control period

  // The largest share of its limits a joint would use moving from q_cmd to q in one period: of
  // its velocity limit, or of its acceleration limit in speeding up from the last period (a
  // sudden jump in a set-point's speed would make the motors overshoot it); which joint, and
  // whether acceleration is what binds.
  double limitShare(const JointVector& q, int& joint, bool& by_acceleration) const {
    double share = 0;
    joint = 0;
    by_acceleration = false;
    for (int i = 0; i < 7; ++i) {
      const double v = std::abs(q[i] - q_cmd[i]) / period;
      const double rv = v / (kLimitShare * PandaModel::kQdMax_radps[i]);
      const double ra = (v - std::abs(qd_cmd[i])) / (kAccelerationShare * PandaModel::kQddMax_radps2[i] * period);
      if (rv > share || ra > share) {
        share = std::max(rv, ra);
        joint = i;
        by_acceleration = ra > rv;
      }
    }
    return share;
  }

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
    qd_cmd.setZero();
    world.setJointTargets(q, JointVector::Zero());
  }

  robot::MotionReport advance() {
    const JointVector q_from = q_cmd;
    JointVector q_to = q_cmd;
    if (moving && !halted) {
      // Franka's controller never commands a joint faster than its limit: where the Cartesian
      // path would need that (near a singularity, or a fast turn of the wrist), the path's
      // progress in this period is cut until every joint is within its limit (90 % of it), and
      // the motion reports that it was slowed. A path that needs a joint to jump is a fault.
      auto solveAt = [this](double t) {
        const double s = path_duration > 0 ? minJerk(std::min(t, path_duration) / path_duration) : 1.0;
        return solveIk(interpolate(path_start, path_goal, s), q_cmd, ikOptions());
      };
      double t = std::min(path_time + period, path_duration);
      IkResult ik = solveAt(t);
      int joint = 0;
      bool by_acceleration = false;
      const double share = ik.q ? limitShare(*ik.q, joint, by_acceleration) : 0;
      if (ik.q && share > 1) {
        const double v_needed = std::abs((*ik.q)[joint] - q_cmd[joint]) / period;
        const std::string need =
            by_acceleration ? limitText(joint, (v_needed - std::abs(qd_cmd[joint])) / period,
                                        PandaModel::kQddMax_radps2[joint], "rad/s^2")
                            : limitText(joint, v_needed, PandaModel::kQdMax_radps[joint], "rad/s");
        double lo = path_time, hi = t;
        // The largest progress within the limits, by bisection (6 halvings: 1/64 of a period).
        for (int k = 0; k < 6; ++k) {
          const double mid = 0.5 * (lo + hi);
          const IkResult m = solveAt(mid);
          int j = 0;
          bool a = false;
          if (m.q && limitShare(*m.q, j, a) <= 1) lo = mid;
          else hi = mid;
        }
        ik = solveAt(lo);
        int j = 0;
        bool a = false;
        if (lo <= path_time || !ik.q || limitShare(*ik.q, j, a) > 1) {
          ik.q.reset();
          ik.message = "joint solution jumps on the way (the path passes a singularity): " + need;
        } else {
          // The path's clock runs slower for this period: the motion takes longer, on the same path.
          t = lo;
          slowed = std::string("slowed to the joint ") + (by_acceleration ? "acceleration" : "velocity") +
                   " limits: " + need + " at the asked speed";
        }
      }
      if (!ik.q) {
        hold(world.jointPositions());
        moving = false;
        report.state = robot::MotionState::kFault;
        report.message = ik.message;
      } else {
        path_time = t;
        q_to = *ik.q;
      }
    }
    const JointVector qd = (q_to - q_from) / period;
    qd_cmd = qd;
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
    report.message = slowed;
    if (path_time >= path_duration) {
      const Eigen::Isometry3d T = world.T_base_tcp();
      const double pe = (T.translation() - path_goal.translation()).norm();
      const double ae = robot::rotationDistance(T, path_goal);
      if (pe <= options.position_tolerance_m && ae <= options.angle_tolerance_rad &&
          world.jointVelocities().cwiseAbs().maxCoeff() < 0.05) {
        moving = false;
        report.state = robot::MotionState::kReached;
        report.message = slowed;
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
    path_duration = kMinJerkPeakSpeed * std::max(distance / target.max_speed_mps, angle / target.max_yaw_rate_radps);
    path_duration = std::max(path_duration, period);
    // Timed so that, as far as the joints' start and end tell, no joint exceeds its velocity
    // limit (a minimum-jerk profile peaks at 1.875x the mean); a longer duration than asked is
    // reported. advance() checks every period on the real path, speeding-up included.
    slowed.clear();
    const JointVector dq = (*ik.q - q_cmd).cwiseAbs();
    const double asked = path_duration;
    for (int i = 0; i < 7; ++i) {
      const double needed = kMinJerkPeakSpeed * dq[i] / (kLimitShare * PandaModel::kQdMax_radps[i]);
      if (needed <= path_duration) continue;
      path_duration = needed;
      slowed = "slowed to the joint velocity limits: " +
               limitText(i, kMinJerkPeakSpeed * dq[i] / asked, PandaModel::kQdMax_radps[i], "rad/s") +
               " at the asked speed";
    }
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
    const auto start = std::chrono::steady_clock::now();
    const CameraView view =
        wristView(world.scene().wrist_camera, world.T_base_tcp(), options.image_width_px, options.image_height_px);
    RenderedImages images = ensureRenderer().render(world, view);
    applyDepthNoise(images.depth_m, view.intrinsics, options.depth_noise,
                    world.seed() * 1000003 + static_cast<std::uint64_t>(world.stepCount()));
    time_spent.rendering_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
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
  o.arm_at_rest = impl_->report.state != robot::MotionState::kMoving;
  if (impl_->options.render) {
    RenderedImages images = impl_->renderWrist();
    o.rgb = images.rgb;
    o.depth_m = images.depth_m;
  }
  return o;
}

robot::CommandResult SimRobot::commandTcp(const robot::TcpTarget& target) { return impl_->command(target); }
void SimRobot::commandGripper(robot::GripperCommand c) { impl_->world.commandGripper(c == robot::GripperCommand::kClose); }
robot::MotionReport SimRobot::advance() {
  const auto start = std::chrono::steady_clock::now();
  robot::MotionReport report = impl_->advance();
  impl_->time_spent.physics_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}
SimRobot::TimeSpent SimRobot::timeSpent() const { return impl_->time_spent; }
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
