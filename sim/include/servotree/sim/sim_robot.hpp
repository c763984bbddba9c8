// The simulated Panda behind the robot::Robot interface: TCP targets become straight-line
// Cartesian paths, solved by IK once per control period and tracked by the joint motors; one
// advance() steps the Bullet world by one control period (synchronous, deterministic).
#pragma once

#include <memory>

#include "servotree/robot/robot.hpp"
#include "servotree/sim/camera.hpp"
#include "servotree/sim/renderer.hpp"
#include "servotree/sim/world.hpp"

namespace servotree::sim {

struct SimRobotOptions {
  robot::Workspace workspace;
  int image_width_px = 256;   ///< wrist camera resolution
  int image_height_px = 256;
  bool render = true;         ///< false: observe() returns state without images (no GL needed)
  RenderOptions render_options;
  DepthNoiseSpec depth_noise;
  double position_tolerance_m = 1e-3;   ///< "reached"
  double angle_tolerance_rad = 0.5 * M_PI / 180;
  double blocked_error_rad = 0.06;      ///< joint tracking error that means contact stopped the arm
  double settle_timeout_s = 1.5;        ///< after the path ends, time allowed to reach tolerance
};

class SimRobot : public robot::Robot {
 public:
  /// The world must outlive the robot. Throws RenderError when render is on and GL fails.
  SimRobot(World& world, const SimRobotOptions& options = {});
  ~SimRobot() override;

  robot::Observation observe() override;
  robot::CommandResult commandTcp(const robot::TcpTarget& target) override;
  void commandGripper(robot::GripperCommand command) override;
  robot::MotionReport advance() override;
  void halt() override;
  const robot::Workspace& workspace() const override;
  double controlPeriod() const override;

  World& world();
  /// Renders the wrist camera now (also used by observe()). Throws when render is off.
  RenderedImages renderWrist();
  /// The renderer, created on first use.
  Renderer& renderer();
  Eigen::Isometry3d T_tcp_cam() const;
  robot::CameraIntrinsics wristIntrinsics() const;

  /// Wall time this robot has spent since it was made, for an episode's time split: advance()
  /// (the arm's IK and the Bullet steps of each control period) and wrist rendering (GL draw,
  /// read-back and depth noise).
  struct TimeSpent {
    double physics_s = 0;
    double rendering_s = 0;
  };
  TimeSpent timeSpent() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace servotree::sim
