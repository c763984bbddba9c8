#include "sleep_at_rest.hpp"

namespace servotree::sim {

SleepAtRest::SleepAtRest() {
  // Bullet's one global; every world here sets the same. A body's sleep clock runs whenever it
  // is slower than its thresholds, which are infinite here, so it counts the time since
  // afterStep() last restarted it.
  gDeactivationTime = kStillFor_s;
}

void SleepAtRest::watch(btRigidBody* body) {
  body->setSleepingThresholds(BT_LARGE_FLOAT, BT_LARGE_FLOAT);
  watched_.push_back({body, body->getWorldTransform()});
}

void SleepAtRest::afterStep() {
  for (Watched& w : watched_) {
    const btTransform& now = w.body->getWorldTransform();
    const bool moved = (now.getOrigin() - w.anchor.getOrigin()).length() > kStillDistance_m ||
                       now.getRotation().angleShortestPath(w.anchor.getRotation()) > kStillAngle_rad;
    if (!moved) continue;
    w.anchor = now;
    w.body->activate(true);
  }
}

void SleepAtRest::restart(btRigidBody* body) {
  for (Watched& w : watched_)
    if (w.body == body) w.anchor = body->getWorldTransform();
  body->activate(true);
}

}  // namespace servotree::sim
