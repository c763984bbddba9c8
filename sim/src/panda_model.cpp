#include "servotree/sim/panda_model.hpp"

namespace servotree::sim {

JointVector PandaModel::readyPose() {
  JointVector q;
  q << 0.0, -0.3, 0.0, -2.2, 0.0, 1.9, M_PI / 4;
  return q;
}

Eigen::Isometry3d PandaModel::jointOrigin(int i) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.rotate(Eigen::AngleAxisd(kAlpha_rad[i], Eigen::Vector3d::UnitX()));
  T.translate(Eigen::Vector3d(kA_m[i], 0, 0));
  T.translate(Eigen::Vector3d(0, 0, kD_m[i]));
  return T;
}

Eigen::Isometry3d PandaModel::T_link7_hand() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translate(Eigen::Vector3d(0, 0, kFlange_m));
  T.rotate(Eigen::AngleAxisd(kHandYaw_rad, Eigen::Vector3d::UnitZ()));
  return T;
}

Eigen::Isometry3d PandaModel::T_link7_tcp() {
  Eigen::Isometry3d T = T_link7_hand();
  T.translate(Eigen::Vector3d(0, 0, kHandToTcp_m));
  return T;
}

std::array<Eigen::Isometry3d, 7> PandaModel::linkFrames(const JointVector& q) {
  std::array<Eigen::Isometry3d, 7> frames;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 7; ++i) {
    T = T * jointOrigin(i) * Eigen::AngleAxisd(q[i], Eigen::Vector3d::UnitZ());
    frames[i] = T;
  }
  return frames;
}

Eigen::Isometry3d PandaModel::forwardTcp(const JointVector& q) { return linkFrames(q)[6] * T_link7_tcp(); }

bool PandaModel::withinLimits(const JointVector& q, double margin) {
  for (int i = 0; i < 7; ++i)
    if (q[i] < kQMin_rad[i] + margin || q[i] > kQMax_rad[i] - margin) return false;
  return true;
}

}  // namespace servotree::sim
