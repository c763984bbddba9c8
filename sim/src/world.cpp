// The world as a whole: the Bullet multibody world and its solver settings, the order in which
// the bodies are built, stepping, and World's time, rendering and state accessors.
#include "servotree/sim/world.hpp"

#include <stdexcept>
#include <string>

#include "servotree/sim/placement.hpp"
#include "servotree/sim/variations.hpp"
#include "world_impl.hpp"

namespace servotree::sim {
namespace {

// The solver stops when no row's velocity changed by more than this (m/s, or rad/s for joint
// and torsional rows) in its last sweep, else after the scene's solver_iterations.
constexpr double kSolverTolerance_mps = 1e-4;

// The Franka Hand's rated grasp force: 70 N continuous (140 N only as a short peak, which a
// carry is not).
constexpr double kHandContinuousForce_N = 70.0;

}  // namespace

// The scene as its variations make it for this seed; the blocks lie where the scene as given
// puts them (an unseen block's new footprint does not move the layout).
World::Impl::Impl(const SceneSpec& s, std::uint64_t sd, const GripperSpec& g)
    : scene(applyVariations(s, sd)), seed(sd), gripper(g) {
  if (!(gripper.grasp_force_N > 0 && gripper.grasp_force_N <= kHandContinuousForce_N))
    throw std::invalid_argument("gripper grasp_force_N = " + std::to_string(gripper.grasp_force_N) +
                                " N: the Franka Hand grasps with more than 0 and at most 70 N continuously");
  dt = 1.0 / scene.physics.rate_hz;
  world = std::make_unique<ContactIslandWorld>(&dispatcher, &broadphase, &solver, &config);
  world->setGravity(btVector3(0, 0, -scene.physics.gravity_mps2));
  world->getSolverInfo().m_numIterations = scene.physics.solver_iterations;
  // Deterministic solver order: no randomised constraint order.
  world->getSolverInfo().m_solverMode &= ~SOLVER_RANDMIZE_ORDER;
  // Every row starts from last step's impulse (the arm's rows: see WarmStartedMultiBodySolver;
  // rigid contacts: Bullet's own warm start, at full strength instead of 85 %), and the
  // iterations stop once the solution has converged. The arm's joint-space rows are strongly
  // coupled (their slowest Gauss-Seidel mode lingers at ~1e-4 rad/s), so each iteration sweeps
  // them twice.
  world->getSolverInfo().m_warmstartingFactor = 1.0;
  world->getSolverInfo().m_leastSquaresResidualThreshold = kSolverTolerance_mps * kSolverTolerance_mps;
  world->getSolverInfo().m_numNonContactInnerIterations = 2;
  // Islands without the arm (blocks resting on the table) are solved apart, with all
  // solver_iterations and no early exit, as stock Bullet would: stopped early, the resting
  // contact of a cylinder on the table was left unconverged often enough that blocks sank
  // and bounced back at up to 17 mm/s while lying still. They cost a few rows each.
  world->getSolverInfo().m_minimumSolverBatchSize = 0;
  solver.setRigidIslandSolve(0.0, scene.physics.solver_iterations);
  visuals.reserve(256);
  buildTable();
  buildBox();
  buildBlocks(drawBlockPoses(s, seed));
  buildArm();
  buildProps();
  startBlockStatus();
}

World::Impl::~Impl() {
  for (auto& m : motors) world->removeMultiBodyConstraint(m.get());
  for (auto& l : limits) world->removeMultiBodyConstraint(l.get());
  if (finger_gear) world->removeMultiBodyConstraint(finger_gear.get());
  for (auto& c : colliders) world->removeCollisionObject(c.get());
  if (arm) world->removeMultiBody(arm.get());
  for (auto& b : blocks) world->removeRigidBody(b.get());
  for (auto& b : movable_props) world->removeRigidBody(b.get());
  for (auto& b : statics) world->removeRigidBody(b.get());
}

void World::Impl::step() {
  world->stepSimulation(dt, 0, dt);
  sleep_at_rest.afterStep();
  ++steps;
  const double t = steps * dt;
  updateFault(t);
  updateStatus();
  if (step_observer) step_observer();
}

World::World(const SceneSpec& scene, std::uint64_t seed, const GripperSpec& gripper)
    : impl_(std::make_unique<Impl>(scene, seed, gripper)) {}
World::~World() = default;

const SceneSpec& World::scene() const { return impl_->scene; }
std::uint64_t World::seed() const { return impl_->seed; }
double World::timeStep() const { return impl_->dt; }
double World::time() const { return impl_->steps * impl_->dt; }
std::int64_t World::stepCount() const { return impl_->steps; }
void World::step() { impl_->step(); }
void World::setStepObserver(std::function<void()> observer) { impl_->step_observer = std::move(observer); }
void World::stepFor(double seconds) {
  const auto n = static_cast<std::int64_t>(std::llround(seconds / impl_->dt));
  for (std::int64_t i = 0; i < n; ++i) impl_->step();
}

const std::vector<VisualPart>& World::visualParts() const { return impl_->visuals; }
std::vector<Eigen::Isometry3d> World::bodyPoses() const {
  std::vector<Eigen::Isometry3d> poses;
  poses.push_back(Eigen::Isometry3d::Identity());
  for (const auto& b : impl_->blocks) poses.push_back(eig(b->getWorldTransform()));
  for (int i = 0; i < 9; ++i) poses.push_back(eig(impl_->arm->getLink(i).m_collider->getWorldTransform()));
  for (const btRigidBody* p : impl_->props) poses.push_back(eig(p->getWorldTransform()));
  return poses;
}
std::vector<double> World::stateVector() const {
  std::vector<double> v;
  for (const auto& T : bodyPoses()) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) v.push_back(T.matrix()(r, c));
  }
  for (int i = 0; i < 9; ++i) v.push_back(impl_->arm->getJointPos(i));
  return v;
}

}  // namespace servotree::sim
