// Franka Emika Panda kinematics from Franka's published modified-DH parameters and joint limits,
// plus the hand and TCP offsets. Pure math (no physics); the Bullet arm and the IK both use it.
#pragma once

#include <Eigen/Geometry>
#include <array>

namespace servotree::sim {

using JointVector = Eigen::Matrix<double, 7, 1>;

struct PandaModel {
  /// Craig (modified) DH per joint i: frame i = frame i-1 * Rx(alpha) * Tx(a) * Rz(q_i) * Tz(d).
  static constexpr std::array<double, 7> kA_m{0.0, 0.0, 0.0, 0.0825, -0.0825, 0.0, 0.088};
  static constexpr std::array<double, 7> kD_m{0.333, 0.0, 0.316, 0.0, 0.384, 0.0, 0.0};
  static constexpr std::array<double, 7> kAlpha_rad{0.0, -M_PI / 2, M_PI / 2, M_PI / 2, -M_PI / 2, M_PI / 2, M_PI / 2};
  static constexpr double kFlange_m = 0.107;    ///< flange along z of frame 7
  static constexpr double kHandToTcp_m = 0.1034;  ///< TCP (between the fingertips) from the flange
  static constexpr double kHandYaw_rad = -M_PI / 4;  ///< hand mounted rotated about the flange z

  static constexpr std::array<double, 7> kQMin_rad{-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973};
  static constexpr std::array<double, 7> kQMax_rad{2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973};
  static constexpr std::array<double, 7> kQdMax_radps{2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61};
  static constexpr std::array<double, 7> kQddMax_radps2{15, 7.5, 10, 12.5, 15, 20, 20};
  static constexpr std::array<double, 7> kTauMax_Nm{87, 87, 87, 87, 12, 12, 12};

  /// A comfortable start: gripper down above the table in front of the robot.
  static JointVector readyPose();

  /// Fixed part of joint i's transform (Rx(alpha) * Tx(a) * Tz(d)); joint i rotates about its z.
  static Eigen::Isometry3d jointOrigin(int i);
  /// Frame 7 -> TCP (flange offset, hand yaw, fingertip offset).
  static Eigen::Isometry3d T_link7_tcp();
  /// Frame 7 -> hand frame (fingers move along the hand's +-y).
  static Eigen::Isometry3d T_link7_hand();

  /// Frames 1..7 in the base frame (index 0 = frame 1).
  static std::array<Eigen::Isometry3d, 7> linkFrames(const JointVector& q);
  static Eigen::Isometry3d forwardTcp(const JointVector& q);
  static bool withinLimits(const JointVector& q, double margin_rad = 0.0);
};

}  // namespace servotree::sim
