// The Robot interface (docs/architecture.md, "The Robot interface"): the one way task nodes
// observe and move an arm with a parallel gripper and a wrist RGB-D camera, whether simulated
// (servotree_sim) or real. Execution model (docs/architecture.md, "Execution model"): a node
// commands a target, then calls advance() once per control step.
#pragma once

#include <Eigen/Geometry>
#include <string>

#include "servotree/robot/observation.hpp"
#include "servotree/robot/workspace.hpp"
#include "servotree/types/gripper.hpp"

namespace servotree::robot {

/// A Cartesian TCP goal in the robot base frame.
struct TcpTarget {
  Eigen::Isometry3d T_base_tcp = Eigen::Isometry3d::Identity();
  double max_speed_mps = 0.20;      ///< cap on the straight-line TCP speed towards the goal
  double max_yaw_rate_radps = 1.0;  ///< cap on the rotation rate towards the goal

  /// Gripper pointing down, position + yaw (the paper's 5-DoF action space).
  static TcpTarget gripperDown(const Eigen::Vector3d& p_base_tcp_m, double yaw_rad);
  /// Any orientation.
  static TcpTarget fullPose(const Eigen::Isometry3d& T_base_tcp);
};

using types::GripperCommand;

/// Where the last commanded motion stands.
enum class MotionState {
  kIdle,     ///< nothing commanded yet, or halted
  kMoving,   ///< on its way
  kReached,  ///< within tolerance of the target and at rest
  kBlocked,  ///< stopped by contact (tracking error too large); the arm holds where it is
  kFault,    ///< the robot cannot continue (e.g. no joint solution on the way); see message
};

const char* toString(MotionState state);

struct MotionReport {
  MotionState state = MotionState::kIdle;
  bool gripper_moving = false;  ///< fingers still opening or closing
  std::string message;          ///< why, for kBlocked and kFault
};

/// Result of handing a target to the robot: accepted, or refused with the reason.
struct CommandResult {
  bool accepted = false;
  std::string error;  ///< e.g. "target z = -0.050 m is below the workspace minimum 0.000 m"
  explicit operator bool() const { return accepted; }
};

/// Arm + gripper + wrist camera. Not thread-safe: one owner drives it.
class Robot {
 public:
  virtual ~Robot() = default;

  /// Current camera images and robot state; `arm_at_rest` is false while the last commanded
  /// motion is being executed (the last advance() reported kMoving).
  virtual Observation observe() = 0;

  /// Starts moving the TCP to `target`, replacing any motion in progress. Refused (and nothing
  /// moves) when the target is outside workspace() or has no joint solution.
  virtual CommandResult commandTcp(const TcpTarget& target) = 0;

  /// Opens or closes the fingers; closing squeezes with the gripper's force limit.
  virtual void commandGripper(GripperCommand command) = 0;

  /// Lets one control period pass (the simulation steps its world; a real robot waits for the
  /// next camera frame) and reports the motion state.
  virtual MotionReport advance() = 0;

  /// Stops the arm where it is.
  virtual void halt() = 0;

  virtual const Workspace& workspace() const = 0;

  /// Length of one advance() in seconds.
  virtual double controlPeriod() const = 0;
};

}  // namespace servotree::robot
