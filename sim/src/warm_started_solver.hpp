// The world's constraint solver: Bullet's multibody projected Gauss-Seidel solver, started each
// step from the previous step's impulses of the arm's rows (joint motors, the finger drive and
// gear, active joint limits, and the normal and friction impulses of the arm's contacts).
// Internal to sim/ (used by world.cpp); docs/sim.md ("How carrying reached 50x real time") has
// the measurements.
#pragma once

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>

#include <vector>

namespace servotree::sim {

/// Bullet starts every row of an articulated body from zero impulse each step (its optional
/// articulated warm start scales contact impulses by a test on the right-hand side and never
/// starts friction). A block squeezed by the force-limited finger drive then needs about 45 of
/// the 50 iterations only to build the 40 N squeeze up again (the drive's impulse grows by its
/// effective mass times its target speed per iteration), so the solver never converges early.
/// Bullet keeps the contact normal and friction impulses in the contact points; the joint rows'
/// impulses are kept here. Starting from the previous step's
/// solution changes only the initial guess: the rows, their bounds and the iterations are
/// Bullet's, so with `m_leastSquaresResidualThreshold` set the solver stops once no row changes
/// its velocity by more than the threshold's square root in a sweep.
///
/// When a command changes the solution abruptly (the gripper reversing), the old impulses are a
/// poor start that the iterations undo slowly and unevenly; `coldStartNext()` makes the next
/// step start from zero as Bullet does.
///
/// Deterministic: the initial guess depends only on the previous step's solution. Not
/// thread-safe (one solver per world).
class WarmStartedMultiBodySolver : public btMultiBodyConstraintSolver {
 public:
  /// The next solve starts every row from zero.
  void coldStartNext() { cold_next_ = true; }

  btScalar solveGroupCacheFriendlyFinish(btCollisionObject** bodies, int numBodies, const btContactSolverInfo& info) override;

  /// Islands without the arm (blocks resting on the table or on each other) stop at this
  /// residual threshold (squared velocity change per sweep, as m_leastSquaresResidualThreshold;
  /// 0: never early) or after `iterations`; the arm's island keeps the world's settings. Takes
  /// effect with the world's m_minimumSolverBatchSize = 0 (every island solved on its own).
  void setRigidIslandSolve(double residual_threshold, int iterations) {
    rigid_threshold_ = residual_threshold;
    rigid_iterations_ = iterations;
  }

 protected:
  btScalar solveGroupCacheFriendlySetup(btCollisionObject** bodies, int numBodies, btPersistentManifold** manifolds,
                                        int numManifolds, btTypedConstraint** constraints, int numConstraints,
                                        const btContactSolverInfo& info, btIDebugDraw* debugDrawer) override;
  btScalar solveGroupCacheFriendlyIterations(btCollisionObject** bodies, int numBodies, btPersistentManifold** manifolds,
                                             int numManifolds, btTypedConstraint** constraints, int numConstraints,
                                             const btContactSolverInfo& info, btIDebugDraw* debugDrawer) override;

 private:
  /// Impulse of one row of a multibody constraint at the end of the last solve that held it.
  struct RowImpulse {
    const btMultiBodyConstraint* constraint;
    int dof;
    int ordinal;  // row number among the constraint's rows in that solve
    double impulse;
  };
  /// Friction impulse on body A (world frame) of a contact point at the end of the last step.
  struct ContactFriction {
    const btManifoldPoint* point;
    btVector3 impulse_A;
  };

  /// Sets a row's impulse from zero and applies it to the bodies' solver velocities.
  void startRow(btMultiBodySolverConstraint& row, double impulse);
  /// One side of a row: a multibody (its Jacobian and velocity slots) or a rigid solver body.
  void applyToSide(btMultiBody* multibody, int jac_index, int delta_vel_index, int solver_body_id,
                   const btVector3& normal, const btVector3& angular, double impulse);
  void warmStart(const btContactSolverInfo& info);
  /// Contacts between two free bodies (a block on a block) start from zero, as with Bullet's
  /// warm start off: started from last step's impulses, stacks of three blocks rocked at up to
  /// 20 mm/s (37 of 50 tower seeds); from zero, at most 2 mm/s (13 of 50). Contacts with the
  /// table, the box and the arm keep theirs (from zero, circles on the table jitter).
  static void coldStartBlockOnBlock(btPersistentManifold** manifolds, int numManifolds);

  std::vector<RowImpulse> rows_;
  std::vector<ContactFriction> friction_;  // the current solve's snapshot
  bool cold_next_ = false;
  double rigid_threshold_ = -1;  // < 0: the world's settings for every island
  int rigid_iterations_ = 0;
};

}  // namespace servotree::sim
