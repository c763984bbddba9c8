#include "contact_islands.hpp"

#include <BulletCollision/BroadphaseCollision/btDispatcher.h>
#include <BulletCollision/CollisionDispatch/btCollisionWorld.h>
#include <BulletCollision/CollisionDispatch/btSimulationIslandManager.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <LinearMath/btAlignedAllocator.h>

#include <new>

namespace servotree::sim {
namespace {

class ContactIslandManager : public btSimulationIslandManager {
 public:
  // As Bullet's, but the union is over the manifolds that hold contact points instead of the
  // overlapping broadphase pairs. btMultiBodyDynamicsWorld::calculateSimulationIslands then joins
  // each multibody's links and constraints.
  void updateActivationState(btCollisionWorld* world, btDispatcher* dispatcher) override {
    int index = 0;
    btCollisionObjectArray& objects = world->getCollisionObjectArray();
    for (int i = 0; i < objects.size(); ++i) {
      btCollisionObject* object = objects[i];
      if (!object->isStaticOrKinematicObject()) object->setIslandTag(index++);
      object->setCompanionId(-1);
      object->setHitFraction(btScalar(1.));
    }
    initUnionFind(index);
    for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
      const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
      const btCollisionObject* a = manifold->getBody0();
      const btCollisionObject* b = manifold->getBody1();
      if (manifold->getNumContacts() > 0 && a->mergesSimulationIslands() && b->mergesSimulationIslands())
        getUnionFind().unite(a->getIslandTag(), b->getIslandTag());
    }
  }
};

}  // namespace

ContactIslandWorld::ContactIslandWorld(btDispatcher* dispatcher, btBroadphaseInterface* broadphase,
                                       btMultiBodyConstraintSolver* solver, btCollisionConfiguration* config)
    : btMultiBodyDynamicsWorld(dispatcher, broadphase, solver, config) {
  // The base world made its own manager with btAlignedAlloc and frees the one it owns the same
  // way on destruction.
  if (m_ownsIslandManager) {
    m_islandManager->~btSimulationIslandManager();
    btAlignedFree(m_islandManager);
  }
  void* memory = btAlignedAlloc(sizeof(ContactIslandManager), 16);
  m_islandManager = new (memory) ContactIslandManager();
  m_ownsIslandManager = true;
}

}  // namespace servotree::sim
