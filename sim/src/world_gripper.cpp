// The Franka Hand's gripper in the world: the force-limited finger drive and the gear that
// couples the fingers, the pads' contacts, and World's gripper commands and readings.
#include "world_impl.hpp"

namespace servotree::sim {

void World::Impl::addFingerDrive() {
  // One drive for the pair (finger 1 follows through the gear below). Its force is shared
  // by the two fingers through the gear, so for each pad to press with grasp_force_N the
  // drive is limited to twice that.
  auto* m = new btMultiBodyJointMotor(arm.get(), 7, 0, 0.0, 2 * gripper.grasp_force_N * dt);
  motors.emplace_back(m);
  world->addMultiBodyConstraint(m);
  for (int f = 0; f < 2; ++f) {
    auto* l = new btMultiBodyJointLimitConstraint(arm.get(), 7 + f, 0.0, gripper.max_width_m / 2);
    limits.emplace_back(l);
    world->addMultiBodyConstraint(l);
  }
  // The Panda hand's fingers are coupled mechanically: a gear constraint (ratio -1: equal
  // opening speeds) makes the pair centre what it grasps instead of drifting sideways.
  finger_gear = std::make_unique<btMultiBodyGearConstraint>(arm.get(), 7, arm.get(), 8, btVector3(0, 0, 0),
                                                            btVector3(0, 0, 0), btMatrix3x3::getIdentity(),
                                                            btMatrix3x3::getIdentity());
  finger_gear->setGearRatio(-1.0);
  finger_gear->setMaxAppliedImpulse(20 * gripper.grasp_force_N * dt);
  finger_gear->setErp(0.2);
  world->addMultiBodyConstraint(finger_gear.get());
}

void World::Impl::setUpPadContact(btMultiBodyLinkCollider* pad) const {
  // Finger pads touch over a patch, which resists twisting; point contacts need Bullet's
  // torsional (spinning) friction to model that: about (2/3) mu * patch radius.
  pad->setSpinningFriction(gripper.pad_torsion_m);
  pad->setCollisionFlags(pad->getCollisionFlags() | btCollisionObject::CF_HAS_FRICTION_ANCHOR);
}

// Which finger's pad (0, 1) a contact manifold touches, or -1; the other body is `other`.
int World::Impl::padOf(const btPersistentManifold* manifold, const btCollisionObject** other) const {
  for (int f = 0; f < 2; ++f) {
    const btCollisionObject* pad = colliders[7 + f].get();
    if (manifold->getBody0() != pad && manifold->getBody1() != pad) continue;
    if (other) *other = manifold->getBody0() == pad ? manifold->getBody1() : manifold->getBody0();
    return f;
  }
  return -1;
}

void World::Impl::forgetPadContacts() {
  for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
    btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
    if (padOf(manifold) >= 0) manifold->clearManifold();
  }
}

void World::Impl::applyGripperMotors() {
  const bool closing = close_cmd && !fault_open;
  // Velocity control at the force limit: the fingers stop on contact and squeeze, each pad
  // with grasp_force_N.
  const double target_mps = closing ? -gripper.speed_mps : gripper.speed_mps;
  // The squeeze of the old command is a poor start for the new one (e.g. opening): the next
  // step starts from zero impulses, and the pads' contacts start afresh (their friction
  // anchors, kept from the grasp, would drag the block sideways as the fingers open).
  if (target_mps != drive_target_mps) {
    solver.coldStartNext();
    forgetPadContacts();
  }
  drive_target_mps = target_mps;
  motors[7]->setVelocityTarget(target_mps, 1.0);
  motors[7]->setPositionTarget(0.0, 0.0);
}

double World::Impl::width() const { return arm->getJointPos(7) + arm->getJointPos(8); }

// Normal force (N) of each pad on blocks over the last step, from the impulses the solver
// applied at their contact points.
std::array<double, 2> World::Impl::padForces() const {
  std::array<double, 2> force{0, 0};
  const int n = dispatcher.getNumManifolds();
  for (int m = 0; m < n; ++m) {
    const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
    const btCollisionObject* other = nullptr;
    const int f = padOf(manifold, &other);
    if (f < 0 || !(other->getBroadphaseHandle()->m_collisionFilterGroup & kGroupBlock)) continue;
    for (int c = 0; c < manifold->getNumContacts(); ++c)
      force[f] += manifold->getContactPoint(c).getAppliedImpulse() / dt;
  }
  return force;
}

void World::commandGripper(bool close) {
  if (close && !impl_->close_cmd) impl_->close_start_time = time();
  if (!close) {
    impl_->fault_time = -1;
    impl_->held_tcp_z = NAN;
    impl_->fault_open = false;
  }
  impl_->close_cmd = close;
  impl_->applyGripperMotors();
}
bool World::gripperClosedCommand() const { return impl_->close_cmd; }
double World::gripperWidth() const { return impl_->width(); }
bool World::gripperMoving() const {
  return std::abs(impl_->arm->getJointVel(7)) + std::abs(impl_->arm->getJointVel(8)) > 2e-3;
}
std::array<double, 2> World::padForces() const { return impl_->padForces(); }

}  // namespace servotree::sim
