// The joint pose an episode starts from: the scene's home TCP pose solved by IK, or Franka's
// "ready" pose when the scene gives none.
#pragma once

#include "servotree/sim/panda_model.hpp"
#include "servotree/sim/scene.hpp"

namespace servotree::sim {

/// Throws SceneError naming the file and "home.p_tcp_m" when the home pose cannot be reached.
JointVector homeJoints(const SceneSpec& scene);

}  // namespace servotree::sim
