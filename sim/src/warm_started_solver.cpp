#include "warm_started_solver.hpp"

#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <algorithm>
#include <cmath>

namespace servotree::sim {
namespace {

// Rows of one constraint are consecutive; a row is named by its constraint, dof and its place
// among them.
int ordinalOf(const btMultiBodyConstraintArray& rows, int i) {
  int first = i;
  while (first > 0 && rows[first - 1].m_orgConstraint == rows[i].m_orgConstraint) --first;
  return i - first;
}

// Whether one side of a contact manifold is a link of the arm (its rows are multibody rows).
bool touchesArm(const btPersistentManifold* manifold) {
  return btMultiBodyLinkCollider::upcast(manifold->getBody0()) || btMultiBodyLinkCollider::upcast(manifold->getBody1());
}

}  // namespace

void WarmStartedMultiBodySolver::startRow(btMultiBodySolverConstraint& row, double impulse) {
  // The velocity update of one Gauss-Seidel row update by `impulse` from zero.
  row.m_appliedImpulse = impulse;
  if (impulse == 0.0) return;
  applyToSide(row.m_multiBodyA, row.m_jacAindex, row.m_deltaVelAindex, row.m_solverBodyIdA, row.m_contactNormal1,
              row.m_angularComponentA, impulse);
  applyToSide(row.m_multiBodyB, row.m_jacBindex, row.m_deltaVelBindex, row.m_solverBodyIdB, row.m_contactNormal2,
              row.m_angularComponentB, impulse);
}

void WarmStartedMultiBodySolver::applyToSide(btMultiBody* multibody, int jac_index, int delta_vel_index,
                                             int solver_body_id, const btVector3& normal, const btVector3& angular,
                                             double impulse) {
  if (multibody) {
    btScalar* dv = &m_data.m_deltaVelocitiesUnitImpulse[jac_index];
    multibody->applyDeltaVeeMultiDof2(dv, impulse);
    applyDeltaVee(dv, impulse, delta_vel_index, multibody->getNumDofs() + 6);
  } else if (solver_body_id >= 0) {
    btSolverBody& body = m_tmpSolverBodyPool[solver_body_id];
    body.internalApplyImpulse(normal * body.internalGetInvMass(), angular, impulse);
  }
}

btScalar WarmStartedMultiBodySolver::solveGroupCacheFriendlySetup(btCollisionObject** bodies, int numBodies,
                                                                  btPersistentManifold** manifolds, int numManifolds,
                                                                  btTypedConstraint** constraints, int numConstraints,
                                                                  const btContactSolverInfo& info, btIDebugDraw* debugDrawer) {
  // Friction directions are chosen afresh each step: keep last step's friction of the arm's
  // contacts as a vector before the set-up overwrites the directions.
  friction_.clear();
  for (int m = 0; m < numManifolds; ++m) {
    const btPersistentManifold* manifold = manifolds[m];
    if (!touchesArm(manifold)) continue;
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      const btManifoldPoint& cp = manifold->getContactPoint(p);
      friction_.push_back({&cp, cp.m_lateralFrictionDir1 * cp.m_appliedImpulseLateral1 +
                                    cp.m_lateralFrictionDir2 * cp.m_appliedImpulseLateral2});
    }
  }
  coldStartBlockOnBlock(manifolds, numManifolds);
  const btScalar result = btMultiBodyConstraintSolver::solveGroupCacheFriendlySetup(
      bodies, numBodies, manifolds, numManifolds, constraints, numConstraints, info, debugDrawer);
  if (cold_next_)
    cold_next_ = false;
  else
    warmStart(info);
  return result;
}

void WarmStartedMultiBodySolver::coldStartBlockOnBlock(btPersistentManifold** manifolds, int numManifolds) {
  for (int m = 0; m < numManifolds; ++m) {
    btPersistentManifold* manifold = manifolds[m];
    if (touchesArm(manifold) || manifold->getBody0()->isStaticOrKinematicObject() ||
        manifold->getBody1()->isStaticOrKinematicObject())
      continue;
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      btManifoldPoint& cp = manifold->getContactPoint(p);
      cp.m_appliedImpulse = 0;
      cp.m_appliedImpulseLateral1 = 0;
      cp.m_appliedImpulseLateral2 = 0;
    }
  }
}

void WarmStartedMultiBodySolver::warmStart(const btContactSolverInfo& info) {
  // Motors, gear and joint limits: last solve's impulse of the same row, within today's bounds.
  for (int i = 0; i < m_multiBodyNonContactConstraints.size(); ++i) {
    btMultiBodySolverConstraint& row = m_multiBodyNonContactConstraints[i];
    const int ordinal = ordinalOf(m_multiBodyNonContactConstraints, i);
    for (const RowImpulse& r : rows_) {
      if (r.constraint == row.m_orgConstraint && r.dof == row.m_orgDofIndex && r.ordinal == ordinal) {
        startRow(row, std::clamp<double>(r.impulse, row.m_lowerLimit, row.m_upperLimit));
        break;
      }
    }
  }
  // Contacts of the arm: the normal impulse Bullet keeps in the contact point, and the friction
  // projected on this step's directions, inside the friction cone.
  const bool two_directions = (info.m_solverMode & SOLVER_USE_2_FRICTION_DIRECTIONS) != 0;
  for (int i = 0; i < m_multiBodyNormalContactConstraints.size(); ++i) {
    btMultiBodySolverConstraint& normal = m_multiBodyNormalContactConstraints[i];
    const auto* cp = static_cast<const btManifoldPoint*>(normal.m_originalContactPoint);
    const double normal_impulse = std::max<double>(0.0, cp->m_appliedImpulse);
    if (normal_impulse <= 0.0) continue;
    startRow(normal, normal_impulse);
    btVector3 previous(0, 0, 0);
    for (const ContactFriction& c : friction_) {
      if (c.point == cp) {
        previous = c.impulse_A;
        break;
      }
    }
    if (previous.fuzzyZero()) continue;
    btMultiBodySolverConstraint& f1 = m_multiBodyFrictionContactConstraints[normal.m_frictionIndex];
    btMultiBodySolverConstraint* f2 = two_directions ? &m_multiBodyFrictionContactConstraints[normal.m_frictionIndex + 1] : nullptr;
    double l1 = previous.dot(f1.m_contactNormal1);
    double l2 = f2 ? previous.dot(f2->m_contactNormal1) : 0.0;
    const double limit = f1.m_friction * normal_impulse, magnitude = std::hypot(l1, l2);
    if (magnitude > limit) {
      l1 *= limit / magnitude;
      l2 *= limit / magnitude;
    }
    startRow(f1, l1);
    if (f2) startRow(*f2, l2);
  }
}

btScalar WarmStartedMultiBodySolver::solveGroupCacheFriendlyFinish(btCollisionObject** bodies, int numBodies,
                                                                   const btContactSolverInfo& info) {
  // Forget this group's constraints (a joint limit no longer active has no rows), then keep this
  // solve's impulses. The contact impulses stay where Bullet keeps them, in the contact points.
  rows_.erase(std::remove_if(rows_.begin(), rows_.end(),
                             [&](const RowImpulse& r) {
                               for (int c = 0; c < m_tmpNumMultiBodyConstraints; ++c)
                                 if (m_tmpMultiBodyConstraints[c] == r.constraint) return true;
                               return false;
                             }),
              rows_.end());
  for (int i = 0; i < m_multiBodyNonContactConstraints.size(); ++i) {
    const btMultiBodySolverConstraint& row = m_multiBodyNonContactConstraints[i];
    rows_.push_back({row.m_orgConstraint, row.m_orgDofIndex, ordinalOf(m_multiBodyNonContactConstraints, i), row.m_appliedImpulse});
  }
  return btMultiBodyConstraintSolver::solveGroupCacheFriendlyFinish(bodies, numBodies, info);
}

btScalar WarmStartedMultiBodySolver::solveGroupCacheFriendlyIterations(
    btCollisionObject** bodies, int numBodies, btPersistentManifold** manifolds, int numManifolds,
    btTypedConstraint** constraints, int numConstraints, const btContactSolverInfo& info, btIDebugDraw* debugDrawer) {
  // An island with the arm has its joint rows or its contacts among the multibody rows.
  const bool has_arm = m_multiBodyNonContactConstraints.size() > 0 || m_multiBodyNormalContactConstraints.size() > 0;
  if (has_arm || rigid_threshold_ < 0)
    return btMultiBodyConstraintSolver::solveGroupCacheFriendlyIterations(bodies, numBodies, manifolds, numManifolds,
                                                                          constraints, numConstraints, info, debugDrawer);
  btContactSolverInfo rigid = info;
  rigid.m_leastSquaresResidualThreshold = rigid_threshold_;
  rigid.m_numIterations = rigid_iterations_;
  return btMultiBodyConstraintSolver::solveGroupCacheFriendlyIterations(bodies, numBodies, manifolds, numManifolds,
                                                                        constraints, numConstraints, rigid, debugDrawer);
}

}  // namespace servotree::sim
