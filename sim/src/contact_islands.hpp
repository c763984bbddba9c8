// The world's simulation islands, joined by contact rather than by bounding-box overlap.
// Internal to sim/ (used by world.cpp); docs/sim.md ("Stacked blocks") has the measurements.
#pragma once

#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>

namespace servotree::sim {

/// Bullet joins two bodies into one island as soon as their broadphase boxes overlap, and those
/// boxes are grown by 5 cm and by the motion. The hand hovering a few centimetres above a tower
/// therefore put the whole tower into the arm's island, whose solve stops early once the arm
/// converges, and the stack was left rocking. Here bodies share an island only if a contact
/// manifold between them holds points, which are exactly the rows the solver couples them by;
/// Bullet's multibody world still joins an articulated body's links and its constraints.
/// Deterministic: islands follow the dispatcher's manifold order.
class ContactIslandWorld : public btMultiBodyDynamicsWorld {
 public:
  ContactIslandWorld(btDispatcher* dispatcher, btBroadphaseInterface* broadphase, btMultiBodyConstraintSolver* solver,
                     btCollisionConfiguration* config);
};

}  // namespace servotree::sim
