#include "servotree/sim/expert.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "servotree/robot/pose.hpp"
#include "servotree/sim/block_verdict.hpp"

namespace servotree::sim {
namespace {

using robot::wrapAngle;

// Rotational symmetry of a block's footprint about its vertical axis.
double symmetry(ShapeKind kind) {
  switch (kind) {
    case ShapeKind::kSquare: return M_PI / 2;
    case ShapeKind::kTriangle: return 2 * M_PI / 3;
    case ShapeKind::kCircle: return 0;
    case ShapeKind::kHexagon: return M_PI / 3;
  }
  return 0;
}

// The representative of `yaw` modulo `period` closest to `reference`.
double closestEquivalent(double yaw, double period, double reference) {
  if (period <= 0) return reference;
  const double k = std::round((reference - yaw) / period);
  return yaw + k * period;
}

}  // namespace

const char* toString(ExpertPhase p) {
  switch (p) {
    case ExpertPhase::kApproach: return "approach";
    case ExpertPhase::kPreGrasp: return "pre-grasp";
    case ExpertPhase::kGrasp: return "grasp";
    case ExpertPhase::kClose: return "close";
    case ExpertPhase::kLift: return "lift";
    case ExpertPhase::kOverHole: return "over-hole";
    case ExpertPhase::kInsert: return "insert";
    case ExpertPhase::kRelease: return "release";
    case ExpertPhase::kRetreat: return "retreat";
    case ExpertPhase::kDone: return "done";
    case ExpertPhase::kFailed: return "failed";
  }
  return "?";
}

Expert::Expert(SimRobot& robot, const std::string& block, const ExpertOptions& options)
    : robot_(robot), options_(options) {
  const SceneSpec& scene = robot.world().scene();
  try {
    block_ = scene.blockIndex(block);
  } catch (const SceneError& e) {
    throw std::invalid_argument(e.what());
  }
  hole_ = scene.holeIndex(scene.blocks[block_].hole);
}

bool Expert::tight() const {
  return robot_.world().scene().box.holes[hole_].clearance_m < options_.tight_clearance_m;
}

bool Expert::finished() const { return phase_ == ExpertPhase::kDone || phase_ == ExpertPhase::kFailed; }
ExpertPhase Expert::phase() const { return phase_; }
bool Expert::gripperClosedCommand() const { return gripper_closed_; }
const std::string& Expert::failure() const { return failure_; }
int Expert::block() const { return block_; }

void Expert::fail(const std::string& why) {
  failure_ = std::string(toString(phase_)) + ": " + why;
  phase_ = ExpertPhase::kFailed;
  robot_.halt();
}

double Expert::graspYaw() const {
  // Fingers close along the tool y axis, which for a gripper-down yaw psi points at psi - 90 deg.
  // Close across two faces (square, hexagon), across a face and the opposite edge (triangle), anywhere
  // on a cylinder; of the equivalent yaws take the one nearest the current tool yaw.
  const BlockSpec& b = robot_.world().scene().blocks[block_];
  const Eigen::Isometry3d T = robot_.world().blockPose(block_);
  const double block_yaw = std::atan2(T.linear()(1, 0), T.linear()(0, 0));
  const double current = robot::yawOfGripperDown(robot_.world().T_base_tcp());
  double face = block_yaw + M_PI / 2;
  double period = symmetry(b.shape);
  if (b.shape == ShapeKind::kTriangle) period = M_PI / 3;  // face/edge pairs repeat every 60 deg
  if (b.shape == ShapeKind::kCircle) return current;
  // The gripper is symmetric under a half turn, so any multiple of the period that also matches
  // modulo pi works; search the few candidates.
  double best = face, best_cost = INFINITY;
  for (int k = -6; k <= 6; ++k) {
    const double yaw = face + k * period;
    const double cost = std::abs(wrapAngle(yaw - current));
    if (cost < best_cost) {
      best_cost = cost;
      best = current + wrapAngle(yaw - current);
    }
  }
  return best;
}

Eigen::Vector3d Expert::graspPoint() const {
  const BlockSpec& b = robot_.world().scene().blocks[block_];
  const Eigen::Isometry3d T = robot_.world().blockPose(block_);
  Eigen::Vector3d p = T.translation();
  if (b.shape == ShapeKind::kTriangle) {
    // Grip half-way between a face and the opposite edge so both fingers touch together.
    const double apothem = b.size_m / (2 * std::sqrt(3.0));
    const double circum = 2 * apothem;
    const Eigen::Vector3d closing(std::sin(yaw_), -std::cos(yaw_), 0);  // tool y in the base frame
    // Which way is the face? Try both directions, keep the one that points at a face normal.
    const double block_yaw = std::atan2(T.linear()(1, 0), T.linear()(0, 0));
    double best = -1;
    Eigen::Vector3d face_dir = closing;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d n(std::cos(block_yaw + k * 2 * M_PI / 3), std::sin(block_yaw + k * 2 * M_PI / 3), 0);
      for (double s : {1.0, -1.0}) {
        const double d = n.dot(s * closing);
        if (d > best) {
          best = d;
          face_dir = s * closing;
        }
      }
    }
    p += face_dir * (apothem - (apothem + circum) / 2);
  }
  // At the block's centre height: the pads (5 cm long) then cover its upper part; this also
  // grasps the top block of a tower.
  p.z() = T.translation().z();
  return p;
}

void Expert::moveTo(const Eigen::Vector3d& p, double yaw, double speed) {
  robot::TcpTarget t = robot::TcpTarget::gripperDown(p, yaw);
  t.max_speed_mps = speed;
  t.max_yaw_rate_radps = 1.5;
  const robot::CommandResult r = robot_.commandTcp(t);
  if (!r) fail(r.error);
}

void Expert::enter(ExpertPhase next) {
  phase_ = next;
  phase_steps_ = 0;
  const SceneSpec& scene = robot_.world().scene();
  const BlockSpec& b = scene.blocks[block_];
  switch (phase_) {
    case ExpertPhase::kApproach: {
      yaw_ = graspYaw();
      grasp_point_ = graspPoint();
      moveTo({grasp_point_.x(), grasp_point_.y(), options_.approach_height_m}, yaw_, options_.travel_speed_mps);
      robot_.commandGripper(robot::GripperCommand::kOpen);
      gripper_closed_ = false;
      break;
    }
    case ExpertPhase::kPreGrasp:
      moveTo(grasp_point_ + Eigen::Vector3d(0, 0, options_.pregrasp_clearance_m), yaw_, options_.travel_speed_mps);
      break;
    case ExpertPhase::kGrasp: moveTo(grasp_point_, yaw_, options_.fine_speed_mps); break;
    case ExpertPhase::kClose:
      robot_.commandGripper(robot::GripperCommand::kClose);
      gripper_closed_ = true;
      break;
    case ExpertPhase::kLift: {
      const double lift_z = robot_.world().lidTopZ() + b.height_m + options_.lift_clearance_m;
      const Eigen::Isometry3d T = robot_.world().T_base_tcp();
      T_tcp_block_ = T.inverse() * robot_.world().blockPose(block_);
      // The TCP sits at the grasp height inside the block: lift the TCP by the same amount.
      const double tcp_over_bottom = T.translation().z() - (robot_.world().blockPose(block_).translation().z() - b.height_m / 2);
      moveTo({T.translation().x(), T.translation().y(), lift_z - b.height_m + tcp_over_bottom}, yaw_,
             options_.fine_speed_mps * 2);
      break;
    }
    case ExpertPhase::kOverHole: {
      // Where the TCP must be for the held block (as it is held now) to sit over its hole with a
      // matching yaw; the grasp may have turned the block a little, so measure it.
      const Eigen::Isometry3d T_tcp = robot_.world().T_base_tcp();
      const Eigen::Isometry3d T_block = robot_.world().blockPose(block_);
      T_tcp_block_ = T_tcp.inverse() * T_block;
      const Eigen::Isometry3d hole = robot_.world().holePose(hole_);
      const double hole_yaw = std::atan2(hole.linear()(1, 0), hole.linear()(0, 0));
      const double block_yaw = std::atan2(T_block.linear()(1, 0), T_block.linear()(0, 0));
      const double target_block_yaw = closestEquivalent(hole_yaw, symmetry(b.shape), block_yaw);
      const double dyaw = wrapAngle(target_block_yaw - block_yaw);
      insert_yaw_ = robot::yawOfGripperDown(T_tcp) + dyaw;
      // Block centre offset from the TCP in the base frame, rotated by the yaw change.
      const Eigen::Vector3d offset = Eigen::AngleAxisd(dyaw, Eigen::Vector3d::UnitZ()) *
                                     (T_block.translation() - T_tcp.translation());
      const double bottom_to_tcp = T_tcp.translation().z() - (T_block.translation().z() - b.height_m / 2);
      const Eigen::Vector3d above_hole(hole.translation().x() - offset.x(), hole.translation().y() - offset.y(),
                                       robot_.world().lidTopZ() + options_.release_clearance_m + bottom_to_tcp);
      insert_target_ = above_hole;
      if (tight()) insert_target_.z() -= options_.release_clearance_m + options_.insert_depth_m;
      moveTo(above_hole + Eigen::Vector3d(0, 0, options_.lift_clearance_m), insert_yaw_, options_.travel_speed_mps);
      break;
    }
    case ExpertPhase::kInsert:
      moveTo(insert_target_, insert_yaw_, tight() ? options_.insert_speed_mps : options_.fine_speed_mps);
      break;
    case ExpertPhase::kRelease:
      robot_.commandGripper(robot::GripperCommand::kOpen);
      gripper_closed_ = false;
      break;
    case ExpertPhase::kRetreat: {
      const Eigen::Vector3d p = robot_.world().T_base_tcp().translation();
      moveTo({p.x(), p.y(), options_.approach_height_m + 0.04}, insert_yaw_, options_.travel_speed_mps);
      break;
    }
    case ExpertPhase::kDone:
    case ExpertPhase::kFailed: break;
  }
}

void Expert::step() {
  if (finished()) return;
  if (!entered_) {
    entered_ = true;
    start_time_s_ = robot_.world().time();
    enter(ExpertPhase::kApproach);
    if (finished()) return;
  }
  if (robot_.world().time() - start_time_s_ > options_.timeout_s) {
    fail("episode timed out");
    return;
  }
  const robot::MotionReport report = robot_.advance();
  ++phase_steps_;
  const double elapsed = phase_steps_ * robot_.controlPeriod();
  auto next = [&](ExpertPhase p) { enter(p); };
  switch (phase_) {
    case ExpertPhase::kApproach:
    case ExpertPhase::kPreGrasp:
    case ExpertPhase::kGrasp:
    case ExpertPhase::kLift:
    case ExpertPhase::kOverHole:
    case ExpertPhase::kInsert:
    case ExpertPhase::kRetreat: {
      if (report.state == robot::MotionState::kFault) return fail(report.message);
      // A blocked insertion means the block touches the lid: let go and let the check decide.
      const bool blocked = report.state == robot::MotionState::kBlocked;
      if (blocked && phase_ != ExpertPhase::kInsert && phase_ != ExpertPhase::kGrasp) return fail(report.message);
      if (report.state != robot::MotionState::kReached && !blocked) return;
      if (phase_ == ExpertPhase::kApproach) next(ExpertPhase::kPreGrasp);
      else if (phase_ == ExpertPhase::kPreGrasp) next(ExpertPhase::kGrasp);
      else if (phase_ == ExpertPhase::kGrasp) next(ExpertPhase::kClose);
      else if (phase_ == ExpertPhase::kLift) {
        if (robot_.world().gripperWidth() < 0.004) return fail("block slipped out of the gripper");
        next(ExpertPhase::kOverHole);
      } else if (phase_ == ExpertPhase::kOverHole) next(ExpertPhase::kInsert);
      else if (phase_ == ExpertPhase::kInsert) next(ExpertPhase::kRelease);
      else phase_ = ExpertPhase::kDone;
      return;
    }
    case ExpertPhase::kClose:
      if (elapsed >= 0.25 && (!report.gripper_moving || elapsed > options_.gripper_timeout_s)) {
        if (robot_.world().gripperWidth() < 0.004) return fail("gripper closed on nothing");
        next(ExpertPhase::kLift);
      }
      return;
    case ExpertPhase::kRelease:
      if (elapsed >= 0.25 && (!report.gripper_moving || elapsed > options_.gripper_timeout_s)) next(ExpertPhase::kRetreat);
      return;
    case ExpertPhase::kDone:
    case ExpertPhase::kFailed: return;
  }
}

EpisodeResult judgeBlock(const World& world, int block) {
  EpisodeResult r;
  const BlockStatus s = world.blockStatus(block);
  r.success = s.inserted;
  r.hole_passed = s.hole_passed;
  r.fell_off_table = s.fell_off_table;
  r.sim_time_s = world.time();
  switch (judgeBlock(s, BlockHistory{})) {
    case BlockVerdict::kInserted: break;
    case BlockVerdict::kJammed:
      r.failure = std::string("block went in through its own hole but ") +
                  (!s.wholly_inside ? "sticks up above the lid's underside" : "is still moving");
      break;
    case BlockVerdict::kWrongHole: r.failure = "block went in through the wrong hole '" + s.hole_passed + "'"; break;
    default: r.failure = s.fell_off_table ? "block fell off the table" : "block is not in the box";
  }
  return r;
}

EpisodeResult Expert::run() {
  while (!finished()) step();
  // Let the released block come to rest before judging: a block that fell onto another one
  // already in the box may rock for a while. At most 300 control periods.
  for (int i = 0; i < 20 || (i < 300 && !robot_.world().blockStatus(block_).at_rest); ++i) robot_.advance();
  EpisodeResult r = judgeBlock(robot_.world(), block_);
  if (phase_ == ExpertPhase::kFailed) {
    r.success = false;
    r.failure = failure_;
  }
  return r;
}

std::vector<std::string> topDownOrder(const World& world) {
  std::vector<int> index(world.blockCount());
  std::iota(index.begin(), index.end(), 0);
  std::sort(index.begin(), index.end(), [&](int a, int b) {
    return world.blockPose(a).translation().z() > world.blockPose(b).translation().z();
  });
  std::vector<std::string> names;
  for (int i : index) names.push_back(world.scene().blocks[i].name);
  return names;
}

SequenceResult runSequence(SimRobot& robot, const std::vector<std::string>& blocks, const ExpertOptions& options) {
  // Check every name before anything moves, so a typo does not cost a half-run episode.
  const SceneSpec& scene = robot.world().scene();
  for (const auto& name : blocks) {
    try {
      scene.blockIndex(name);
    } catch (const SceneError& e) {
      throw std::invalid_argument(e.what());
    }
  }
  SequenceResult out;
  out.blocks = blocks;
  std::vector<int> index;
  std::vector<std::string> expert_failures;  // empty where the expert finished its script
  for (const auto& name : blocks) {
    Expert expert(robot, name, options);
    expert.run();
    index.push_back(expert.block());
    expert_failures.push_back(expert.failure());
  }
  // Judge at the end, since a later block could still knock an earlier one about; as in
  // Expert::run(), a block the expert failed on counts as failed with the expert's reason.
  out.success = true;
  for (std::size_t k = 0; k < index.size(); ++k) {
    EpisodeResult r = judgeBlock(robot.world(), index[k]);
    if (!expert_failures[k].empty()) {
      r.success = false;
      r.failure = expert_failures[k];
    }
    out.success = out.success && r.success;
    out.results.push_back(r);
  }
  return out;
}

}  // namespace servotree::sim
