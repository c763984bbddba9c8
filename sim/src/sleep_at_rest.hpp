// Sleeping for bodies that stay where they are. Internal to sim/ (used by world.cpp);
// docs/sim.md ("Stacked blocks") has the measurements.
#pragma once

#include <BulletDynamics/Dynamics/btRigidBody.h>

#include <vector>

namespace servotree::sim {

/// Bullet puts an island to sleep once all its bodies have been slower than a speed threshold
/// for a while. Stacked blocks rock in a limit cycle of the contact solver, at most 0.15 mm and
/// 0.2 degrees wide but at up to 7 mm/s, so a speed that lets them sleep also freezes blocks
/// still moving into a hole (with 1 cm/s, a square of ExpertTight ended outside its hole). Here
/// a body may sleep only once it has stayed within kStillDistance_m and kStillAngle_rad of one
/// pose for kStillFor_s; Bullet then sends its island to sleep when every body in it may, and
/// wakes it when something awake touches it.
/// Deterministic: it depends only on the bodies' poses.
class SleepAtRest {
 public:
  static constexpr double kStillDistance_m = 5e-4, kStillAngle_rad = 1e-2, kStillFor_s = 0.5;

  /// Call once, before any body is watched (sets Bullet's global sleep time).
  SleepAtRest();
  /// Watches a movable body from its current pose on.
  void watch(btRigidBody* body);
  /// After each step: a body that left its pose is awake again and starts over from where it is.
  void afterStep();
  /// A body moved by hand starts over too, awake.
  void restart(btRigidBody* body);

 private:
  struct Watched {
    btRigidBody* body;
    btTransform anchor;
  };
  std::vector<Watched> watched_;
};

}  // namespace servotree::sim
