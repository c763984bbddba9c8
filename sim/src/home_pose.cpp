#include "home_pose.hpp"

#include <sstream>

#include "servotree/robot/pose.hpp"
#include "servotree/sim/ik.hpp"

namespace servotree::sim {

JointVector homeJoints(const SceneSpec& scene) {
  if (!scene.home.given) return PandaModel::readyPose();
  const Eigen::Isometry3d T_home = robot::gripperDownPose(scene.home.p_tcp_m, scene.home.yaw_rad);
  const IkResult ik = solveIk(T_home, PandaModel::readyPose());
  if (!ik.q) {
    std::ostringstream what;
    what << scene.source << ": home.p_tcp_m: the arm cannot reach [" << scene.home.p_tcp_m.transpose()
         << "] with yaw " << scene.home.yaw_rad << " rad (" << ik.message << ")";
    throw SceneError(what.str());
  }
  return *ik.q;
}

}  // namespace servotree::sim
