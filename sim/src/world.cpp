#include "servotree/sim/world.hpp"

#include <btBulletDynamicsCommon.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyGearConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <array>
#include <cmath>
#include <functional>
#include <stdexcept>

#include "home_pose.hpp"
#include "servotree/sim/placement.hpp"
#include "servotree/sim/rng.hpp"
#include "servotree/sim/variations.hpp"
#include "contact_islands.hpp"
#include "sleep_at_rest.hpp"
#include "warm_started_solver.hpp"

namespace servotree::sim {
namespace {

constexpr double kMargin_m = 0.0005;  // small collision margins keep millimetre clearances real

// The solver stops when no row's velocity changed by more than this (m/s, or rad/s for joint
// and torsional rows) in its last sweep, else after the scene's solver_iterations.
constexpr double kSolverTolerance_mps = 1e-4;

// Collision groups: every arm link collides with the table, the box and the blocks (a link far
// from them costs only its broadphase box); the arm's links do not collide with each other.
constexpr int kGroupStatic = 1, kGroupBlock = 2, kGroupArm = 4;

// The Franka Hand's rated grasp force: 70 N continuous (140 N only as a short peak, which a
// carry is not).
constexpr double kHandContinuousForce_N = 70.0;

btVector3 bt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
Eigen::Vector3d eig(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }
btTransform bt(const Eigen::Isometry3d& T) {
  const Eigen::Quaterniond q(T.linear());
  return btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()), bt(Eigen::Vector3d(T.translation())));
}
Eigen::Isometry3d eig(const btTransform& t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const btQuaternion q = t.getRotation();
  T.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).toRotationMatrix();
  T.translation() = eig(t.getOrigin());
  return T;
}
btQuaternion btq(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return btQuaternion(q.x(), q.y(), q.z(), q.w());
}

Eigen::Isometry3d translation(double x, double y, double z) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

// Capsule between two points of a link frame, as (shape transform, radius, length).
struct Segment {
  Eigen::Vector3d a, b;
  double radius;
};

Eigen::Isometry3d segmentFrame(const Segment& s) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d d = s.b - s.a;
  T.translation() = 0.5 * (s.a + s.b);
  if (d.norm() > 1e-9) T.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d).toRotationMatrix();
  return T;
}

// Primitive shapes of each arm link (in its DH frame), approximating the Panda's outer hull.
std::vector<Segment> linkSegments(int link) {
  switch (link) {
    case 0: return {{{0, 0, -0.20}, {0, 0, -0.03}, 0.060}};
    case 1: return {{{0, 0, 0}, {0, -0.20, 0}, 0.060}};
    case 2: return {{{0, 0, -0.12}, {0, 0, 0.0}, 0.060}, {{0, 0, 0}, {0.0825, 0, 0}, 0.055}};
    case 3: return {{{0, 0, 0}, {-0.0825, 0, 0}, 0.055}, {{-0.0825, 0, 0}, {-0.0825, 0.26, 0}, 0.050}};
    case 4: return {{{0, 0, -0.10}, {0, 0, 0.0}, 0.045}};
    case 5: return {{{0, 0, 0}, {0.088, 0, 0}, 0.045}};
    case 6: return {{{0, 0, -0.02}, {0, 0, 0.09}, 0.040}};
    default: return {};
  }
}

constexpr double kLinkMass_kg[7] = {2.7, 2.7, 2.4, 2.4, 2.6, 1.5, 1.2};
constexpr double kFingerBase_m = 0.0584;   // finger root along the hand z from the flange
constexpr double kPadLength_m = 0.050;     // along the hand z
constexpr double kPadDepth_m = 0.020;      // along the hand x
constexpr double kPadThickness_m = 0.010;  // along the closing direction
const Eigen::Vector3d kHandHalf_m{0.030, 0.100, 0.029};

}  // namespace

struct World::Impl {
  SceneSpec scene;
  std::uint64_t seed;
  GripperSpec gripper;
  double dt = 1.0 / 240;
  std::int64_t steps = 0;

  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  WarmStartedMultiBodySolver solver;
  std::unique_ptr<ContactIslandWorld> world;
  SleepAtRest sleep_at_rest;

  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btRigidBody>> statics;
  std::vector<std::unique_ptr<btRigidBody>> blocks;
  std::vector<btRigidBody*> props;  // distractors and occluders (owned by statics or movable_props)
  std::vector<std::unique_ptr<btRigidBody>> movable_props;
  std::vector<std::unique_ptr<btDefaultMotionState>> motion_states;

  std::unique_ptr<btMultiBody> arm;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<btMultiBodyJointMotor>> motors;  // 7 arm joints, then the finger drive
  std::vector<std::unique_ptr<btMultiBodyJointLimitConstraint>> limits;
  std::unique_ptr<btMultiBodyGearConstraint> finger_gear;

  std::vector<VisualPart> visuals;
  Eigen::Isometry3d T_base_box = Eigen::Isometry3d::Identity();
  std::vector<Polygon2> hole_outlines;  // box frame
  std::vector<BlockStatus> status;
  std::vector<double> previous_z;

  bool close_cmd = false;
  double drive_target_mps = 0;  // finger drive set-point (negative closes)
  FaultSpec fault;
  std::unique_ptr<Rng> fault_rng;
  double fault_time = -1;  // pending forced opening time, < 0 for none
  bool fault_open = false;  // fingers forced open despite the close command
  int faults = 0;
  double close_start_time = -1;
  double held_tcp_z = NAN;
  double fault_delay = 0;   // drawn delay, counted from lift-off (kCarry)  // TCP height when the fingers were found holding (kCarry), NaN if not

  std::function<void()> step_observer;

  // The scene as its variations make it for this seed; the blocks lie where the scene as given
  // puts them (an unseen block's new footprint does not move the layout).
  Impl(const SceneSpec& s, std::uint64_t sd, const GripperSpec& g) : scene(applyVariations(s, sd)), seed(sd), gripper(g) {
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
    status.resize(blocks.size());
    previous_z.resize(blocks.size());
    for (std::size_t i = 0; i < blocks.size(); ++i) previous_z[i] = blocks[i]->getWorldTransform().getOrigin().z();
  }

  ~Impl() {
    for (auto& m : motors) world->removeMultiBodyConstraint(m.get());
    for (auto& l : limits) world->removeMultiBodyConstraint(l.get());
    if (finger_gear) world->removeMultiBodyConstraint(finger_gear.get());
    for (auto& c : colliders) world->removeCollisionObject(c.get());
    if (arm) world->removeMultiBody(arm.get());
    for (auto& b : blocks) world->removeRigidBody(b.get());
    for (auto& b : movable_props) world->removeRigidBody(b.get());
    for (auto& b : statics) world->removeRigidBody(b.get());
  }

  btCollisionShape* keep(btCollisionShape* s) {
    s->setMargin(kMargin_m);
    shapes.emplace_back(s);
    return s;
  }

  // A body that moves freely (a block, a distractor): no bounce, a little damping, asleep while
  // it stays where it is (SleepAtRest). The caller owns and adds it.
  btRigidBody* newMovableBody(btCollisionShape* shape, const Eigen::Isometry3d& T, double mass_kg, double friction) {
    btVector3 inertia(0, 0, 0);
    shape->calculateLocalInertia(mass_kg, inertia);
    auto* ms = new btDefaultMotionState(bt(T));
    motion_states.emplace_back(ms);
    btRigidBody::btRigidBodyConstructionInfo info(mass_kg, ms, shape, inertia);
    info.m_friction = friction;
    info.m_rollingFriction = 0.0;
    info.m_restitution = 0.0;
    info.m_linearDamping = 0.05;
    info.m_angularDamping = 0.05;
    auto* body = new btRigidBody(info);
    sleep_at_rest.watch(body);
    return body;
  }

  btRigidBody* addStatic(btCollisionShape* shape, const Eigen::Isometry3d& T, double friction) {
    btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, shape);
    info.m_startWorldTransform = bt(T);
    info.m_friction = friction;
    auto* body = new btRigidBody(info);
    statics.emplace_back(body);
    world->addRigidBody(body, kGroupStatic, kGroupBlock | kGroupArm);
    return body;
  }

  void addVisual(int body, const Eigen::Isometry3d& T, const MeshSpec& mesh, const Material& m, int id) {
    VisualPart v;
    v.body = body;
    v.T_body_part = T;
    v.mesh = mesh;
    v.material = m;
    v.object_id = id;
    visuals.push_back(v);
  }

  static MeshSpec boxMesh(const Eigen::Vector3d& half) {
    MeshSpec m;
    m.kind = MeshSpec::Kind::kBox;
    m.half_extents_m = half;
    return m;
  }

  void buildTable() {
    const TableSpec& t = scene.table;
    const Eigen::Vector3d half(t.size_m.x() / 2, t.size_m.y() / 2, t.thickness_m / 2);
    const Eigen::Isometry3d T = translation(t.center_m.x(), t.center_m.y(), -t.thickness_m / 2);
    addStatic(keep(new btBoxShape(bt(half))), T, t.friction);
    addVisual(0, T, boxMesh(half), t.material, kTableId);
  }

  void buildBox() {
    const BoxSpec& b = scene.box;
    T_base_box = translation(b.center_m.x(), b.center_m.y(), 0) * Eigen::AngleAxisd(b.yaw_rad, Eigen::Vector3d::UnitZ());
    auto* compound = new btCompoundShape();
    shapes.emplace_back(compound);
    const double sx = b.outer_size_m.x() / 2, sy = b.outer_size_m.y() / 2, h = b.outer_size_m.z();
    const double w = b.wall_thickness_m, lid = b.lid_thickness_m;
    auto addBox = [&](const Eigen::Vector3d& half, const Eigen::Vector3d& centre) {
      btCollisionShape* s = keep(new btBoxShape(bt(half)));
      const Eigen::Isometry3d T = translation(centre.x(), centre.y(), centre.z());
      compound->addChildShape(bt(T), s);
      addVisual(0, T_base_box * T, boxMesh(half), b.material, kBoxId);
    };
    addBox({sx, sy, w / 2}, {0, 0, w / 2});                           // floor
    addBox({sx, w / 2, (h - lid) / 2}, {0, -sy + w / 2, (h - lid) / 2});  // walls
    addBox({sx, w / 2, (h - lid) / 2}, {0, sy - w / 2, (h - lid) / 2});
    addBox({w / 2, sy - w, (h - lid) / 2}, {-sx + w / 2, 0, (h - lid) / 2});
    addBox({w / 2, sy - w, (h - lid) / 2}, {sx - w / 2, 0, (h - lid) / 2});
    // Lid: one cell per hole along x, split half-way between neighbouring holes; each cell is
    // tiled by convex pieces around its hole.
    std::vector<int> order(b.holes.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
    std::sort(order.begin(), order.end(), [&](int l, int r) { return b.holes[l].center_m.x() < b.holes[r].center_m.x(); });
    hole_outlines.resize(b.holes.size());
    double x_lo = -sx;
    for (std::size_t k = 0; k < order.size(); ++k) {
      const HoleSpec& hole = b.holes[order[k]];
      const double x_hi = k + 1 < order.size() ? 0.5 * (hole.center_m.x() + b.holes[order[k + 1]].center_m.x()) : sx;
      Polygon2 outline = shapeOutline(hole.shape, hole.size_m, hole.clearance_m);
      for (auto& v : outline) v = Eigen::Rotation2Dd(hole.yaw_rad) * v + hole.center_m;
      hole_outlines[order[k]] = outline;
      std::vector<Polygon2> pieces;
      try {
        pieces = convexPiecesAroundHole({x_lo, -sy}, {x_hi, sy}, outline);
      } catch (const std::invalid_argument&) {
        throw SceneError(scene.source + ": box.holes: hole '" + hole.name + "' does not fit in its part of the lid");
      }
      for (const auto& piece : pieces) {
        // Bullet collides a hull's points grown by its margin: the points are pulled in by the
        // margin so that the faces, and with them the hole's clearance, are where the scene says.
        auto* hull = new btConvexHullShape();
        for (const auto& v : insetPolygon(piece, kMargin_m)) {
          hull->addPoint(btVector3(v.x(), v.y(), h - lid + kMargin_m), false);
          hull->addPoint(btVector3(v.x(), v.y(), h - kMargin_m), false);
        }
        hull->recalcLocalAabb();
        keep(hull);
        compound->addChildShape(btTransform::getIdentity(), hull);
        MeshSpec m;
        m.kind = MeshSpec::Kind::kPrism;
        m.polygon = piece;
        m.z_min_m = h - lid;
        m.z_max_m = h;
        addVisual(0, T_base_box, m, b.material, kBoxId);
      }
      x_lo = x_hi;
    }
    addStatic(compound, T_base_box, b.friction);
  }

  // A convex prism (centred, z from -height/2 to height/2) from its outline already pulled in
  // by the margin: Bullet grows a hull by its margin, so the collision surface is the true prism.
  btCollisionShape* prismShape(const Polygon2& inset_outline, double height_m) {
    auto* hull = new btConvexHullShape();
    for (const auto& v : inset_outline) {
      hull->addPoint(btVector3(v.x(), v.y(), -height_m / 2 + kMargin_m), false);
      hull->addPoint(btVector3(v.x(), v.y(), height_m / 2 - kMargin_m), false);
    }
    hull->recalcLocalAabb();
    return keep(hull);
  }

  btCollisionShape* blockShape(const BlockSpec& b, MeshSpec& mesh) {
    const double hh = b.height_m / 2;
    switch (b.shape) {
      case ShapeKind::kSquare:
        mesh = boxMesh({b.size_m / 2, b.size_m / 2, hh});
        return keep(new btBoxShape(btVector3(b.size_m / 2, b.size_m / 2, hh)));
      case ShapeKind::kCircle:
        mesh.kind = MeshSpec::Kind::kCylinder;
        mesh.radius_m = b.size_m / 2;
        mesh.length_m = b.height_m;
        return keep(new btCylinderShapeZ(btVector3(b.size_m / 2, b.size_m / 2, hh)));
      case ShapeKind::kTriangle:
      case ShapeKind::kHexagon: {
        mesh.kind = MeshSpec::Kind::kPrism;
        mesh.polygon = shapeOutline(b.shape, b.size_m, 0.0);
        mesh.z_min_m = -hh;
        mesh.z_max_m = hh;
        return prismShape(shapeOutline(b.shape, b.size_m, -kMargin_m), b.height_m);
      }
    }
    return nullptr;
  }

  void buildBlocks(const std::vector<Eigen::Isometry3d>& poses) {
    for (std::size_t i = 0; i < scene.blocks.size(); ++i) {
      const BlockSpec& b = scene.blocks[i];
      MeshSpec mesh;
      btRigidBody* body = newMovableBody(blockShape(b, mesh), poses[i], b.mass_kg, b.friction);
      blocks.emplace_back(body);
      world->addRigidBody(body, kGroupBlock, kGroupStatic | kGroupBlock | kGroupArm);
      addVisual(1 + static_cast<int>(i), Eigen::Isometry3d::Identity(), mesh, b.material, kFirstBlockId + static_cast<int>(i));
    }
  }

  int armBody(int link) const { return 1 + static_cast<int>(blocks.size()) + link; }
  int propBody(int prop) const { return armBody(9) + prop; }

  // Distractors (movable, like blocks) and occluders (fixed to the table): real bodies that the
  // arm, the blocks and the table collide with, drawn with their own mask ids.
  void buildProps() {
    for (std::size_t i = 0; i < scene.props.size(); ++i) {
      const PropSpec& p = scene.props[i];
      MeshSpec mesh;
      btCollisionShape* shape = nullptr;
      if (p.round) {
        mesh.kind = MeshSpec::Kind::kCylinder;
        mesh.radius_m = p.diameter_m / 2;
        mesh.length_m = p.height_m;
        shape = keep(new btCylinderShapeZ(btVector3(p.diameter_m / 2, p.diameter_m / 2, p.height_m / 2)));
      } else {
        mesh.kind = MeshSpec::Kind::kPrism;
        mesh.polygon = p.footprint;
        mesh.z_min_m = -p.height_m / 2;
        mesh.z_max_m = p.height_m / 2;
        shape = prismShape(insetPolygon(p.footprint, kMargin_m), p.height_m);
      }
      btRigidBody* body = nullptr;
      if (p.mass_kg <= 0) {
        body = addStatic(shape, p.T_base_prop, p.friction);
      } else {
        body = newMovableBody(shape, p.T_base_prop, p.mass_kg, p.friction);
        movable_props.emplace_back(body);
        world->addRigidBody(body, kGroupBlock, kGroupStatic | kGroupBlock | kGroupArm);
      }
      props.push_back(body);
      addVisual(propBody(static_cast<int>(i)), Eigen::Isometry3d::Identity(), mesh, p.material,
                p.role == PropSpec::Role::kOccluder ? kOccluderId : kDistractorId);
    }
  }

  void buildArm() {
    Material arm_white;
    arm_white.color = Eigen::Vector3d(0.92, 0.92, 0.92);
    Material arm_dark;
    arm_dark.color = Eigen::Vector3d(0.18, 0.18, 0.20);
    const int n_links = 9;  // 7 joints + 2 fingers
    arm = std::make_unique<btMultiBody>(n_links, 0.0, btVector3(0, 0, 0), true, false);
    arm->setBaseWorldTransform(btTransform::getIdentity());
    arm->setHasSelfCollision(false);
    arm->setCanSleep(false);  // it is driven by its motors' targets, which would not wake it
    arm->setLinearDamping(0.0);
    arm->setAngularDamping(0.0);

    // Base: a static pedestal (visual only; it sits on the table).
    {
      Segment s{{0, 0, 0.0}, {0, 0, 0.14}, 0.07};
      MeshSpec m;
      m.kind = MeshSpec::Kind::kCylinder;
      m.radius_m = s.radius;
      m.length_m = 0.14;
      addVisual(0, segmentFrame(s), m, arm_white, kRobotId);
    }
    std::vector<btCollisionShape*> link_shapes(n_links);
    for (int i = 0; i < 7; ++i) {
      auto* compound = new btCompoundShape();
      shapes.emplace_back(compound);
      for (const Segment& s : linkSegments(i)) {
        const double len = (s.b - s.a).norm();
        btCollisionShape* c = new btCapsuleShapeZ(s.radius, len);
        shapes.emplace_back(c);
        compound->addChildShape(bt(segmentFrame(s)), c);
        MeshSpec m;
        m.kind = MeshSpec::Kind::kCapsule;
        m.radius_m = s.radius;
        m.length_m = len;
        addVisual(armBody(i), segmentFrame(s), m, i % 2 ? arm_dark : arm_white, kRobotId);
      }
      if (i == 6) {
        const Eigen::Isometry3d T_hand = PandaModel::T_link7_hand() * translation(0, 0, kHandHalf_m.z());
        btCollisionShape* hand = keep(new btBoxShape(bt(kHandHalf_m)));
        compound->addChildShape(bt(T_hand), hand);
        addVisual(armBody(6), T_hand, boxMesh(kHandHalf_m), arm_white, kRobotId);
        // The wrist camera housing (visual only, so it never occludes its own view it is set
        // back behind the lens).
        const Eigen::Vector3d p_cam = scene.wrist_camera.p_tcp_cam_m;
        const Eigen::Isometry3d T_cam = PandaModel::T_link7_tcp() * translation(p_cam.x() + 0.012, p_cam.y(), p_cam.z() - 0.015);
        addVisual(armBody(6), T_cam, boxMesh({0.012, 0.045, 0.012}), arm_dark, kRobotId);
      }
      btVector3 inertia;
      compound->calculateLocalInertia(kLinkMass_kg[i], inertia);
      const Eigen::Isometry3d J = PandaModel::jointOrigin(i);
      // Link COM at its DH frame origin: pivots and COMs coincide, which keeps the set-up exact.
      arm->setupRevolute(i, kLinkMass_kg[i], inertia, i - 1, btq(J.linear().transpose()), btVector3(0, 0, 1),
                         bt(Eigen::Vector3d(J.translation())), btVector3(0, 0, 0), true);
      link_shapes[i] = compound;
    }
    const Eigen::Isometry3d T_hand = PandaModel::T_link7_hand();
    // Each finger is its pad: the link's frame sits at the pad's centre, turned as the hand, and
    // the pad box is the link's own collision shape. (Inside a compound, Bullet drops the
    // child's contact manifold, and with it the squeeze, whenever the child's and the block's
    // bounding boxes merely touch, which they do while the faces are axis-aligned: for one step
    // in several carries the pads then closed unopposed by 0.8 mm and shifted the block.)
    for (int f = 0; f < 2; ++f) {
      const double side = f == 0 ? 1.0 : -1.0;
      const Eigen::Vector3d pivot = T_hand * Eigen::Vector3d(0, 0, kFingerBase_m);
      const Eigen::Vector3d half(kPadDepth_m / 2, kPadThickness_m / 2, kPadLength_m / 2);
      btCollisionShape* pad = keep(new btBoxShape(bt(half)));
      addVisual(armBody(7 + f), Eigen::Isometry3d::Identity(), boxMesh(half), arm_dark, kRobotId);
      const double mass = 0.05;
      btVector3 inertia;
      pad->calculateLocalInertia(mass, inertia);
      arm->setupPrismatic(7 + f, mass, inertia, 6, btq(T_hand.linear().transpose()), btVector3(0, side, 0), bt(pivot),
                          btVector3(0, side * kPadThickness_m / 2, kPadLength_m / 2), true);
      link_shapes[7 + f] = pad;
    }
    arm->finalizeMultiDof();
    world->addMultiBody(arm.get());
    for (int i = 0; i < n_links; ++i) {
      auto* col = new btMultiBodyLinkCollider(arm.get(), i);
      col->setCollisionShape(link_shapes[i]);
      col->setFriction(i >= 7 ? gripper.pad_friction : 0.5);
      if (i >= 7) {
        // Finger pads touch over a patch, which resists twisting; point contacts need Bullet's
        // torsional (spinning) friction to model that: about (2/3) mu * patch radius.
        col->setSpinningFriction(gripper.pad_torsion_m);
        col->setCollisionFlags(col->getCollisionFlags() | btCollisionObject::CF_HAS_FRICTION_ANCHOR);
      }
      colliders.emplace_back(col);
      world->addCollisionObject(col, kGroupArm, kGroupStatic | kGroupBlock);
      arm->getLink(i).m_collider = col;
    }
    for (int i = 0; i < 7; ++i) {
      auto* m = new btMultiBodyJointMotor(arm.get(), i, 0, 0.0, PandaModel::kTauMax_Nm[i] * dt);
      motors.emplace_back(m);
      world->addMultiBodyConstraint(m);
      auto* l = new btMultiBodyJointLimitConstraint(arm.get(), i, PandaModel::kQMin_rad[i], PandaModel::kQMax_rad[i]);
      limits.emplace_back(l);
      world->addMultiBodyConstraint(l);
    }
    {
      // One drive for the pair (finger 1 follows through the gear below). Its force is shared
      // by the two fingers through the gear, so for each pad to press with grasp_force_N the
      // drive is limited to twice that.
      auto* m = new btMultiBodyJointMotor(arm.get(), 7, 0, 0.0, 2 * gripper.grasp_force_N * dt);
      motors.emplace_back(m);
      world->addMultiBodyConstraint(m);
    }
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
    resetArm(homeJoints(scene));
    applyGripperMotors();
  }

  void refreshArmTransforms() {
    btAlignedObjectArray<btQuaternion> q;
    btAlignedObjectArray<btVector3> m;
    arm->forwardKinematics(q, m);
    arm->updateCollisionObjectWorldTransforms(q, m);
  }

  void resetArm(const JointVector& q) {
    for (int i = 0; i < 7; ++i) {
      arm->setJointPos(i, q[i]);
      arm->setJointVel(i, 0.0);
    }
    const double open = close_cmd ? 0.0 : gripper.max_width_m / 2;
    for (int f = 0; f < 2; ++f) {
      arm->setJointPos(7 + f, open);
      arm->setJointVel(7 + f, 0.0);
    }
    setJointTargets(q, JointVector::Zero());
    refreshArmTransforms();
  }

  void setJointTargets(const JointVector& q, const JointVector& qd) {
    for (int i = 0; i < 7; ++i) {
      // Stiff position servo with velocity feed-forward, torque-limited like the real joints.
      motors[i]->setPositionTarget(q[i], 0.4);
      motors[i]->setVelocityTarget(qd[i], 1.0);
    }
  }

  // Which finger's pad (0, 1) a contact manifold touches, or -1; the other body is `other`.
  int padOf(const btPersistentManifold* manifold, const btCollisionObject** other = nullptr) const {
    for (int f = 0; f < 2; ++f) {
      const btCollisionObject* pad = colliders[7 + f].get();
      if (manifold->getBody0() != pad && manifold->getBody1() != pad) continue;
      if (other) *other = manifold->getBody0() == pad ? manifold->getBody1() : manifold->getBody0();
      return f;
    }
    return -1;
  }

  void forgetPadContacts() {
    for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
      btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
      if (padOf(manifold) >= 0) manifold->clearManifold();
    }
  }

  void applyGripperMotors() {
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


  double width() const { return arm->getJointPos(7) + arm->getJointPos(8); }

  JointVector jointPositionsNow() const {
    JointVector q;
    for (int i = 0; i < 7; ++i) q[i] = arm->getJointPos(i);
    return q;
  }

  void updateFault(double t) {
    if (!close_cmd || fault_open || !fault_rng) return;
    if (fault.max_faults > 0 && faults >= fault.max_faults) return;
    if (close_start_time >= 0 && t - close_start_time > 0.25 && width() > 0.004) {
      // Something is held: decide once per grasp whether the gripper lets go.
      close_start_time = -1;
      if (fault_rng->bernoulli(fault.probability)) {
        const double delay = fault_rng->uniform(fault.min_delay_s, fault.max_delay_s);
        if (fault.window == FaultWindow::kAfterGrasp) fault_time = t + delay;
        else {
          held_tcp_z = PandaModel::forwardTcp(jointPositionsNow()).translation().z();
          fault_delay = delay;
        }
      }
    }
    if (!std::isnan(held_tcp_z) &&
        PandaModel::forwardTcp(jointPositionsNow()).translation().z() > held_tcp_z + fault.lift_off_m) {
      fault_time = t + fault_delay;  // lift-off: the carry starts now
      held_tcp_z = NAN;
    }
    if (fault_time >= 0 && t >= fault_time) {
      fault_open = true;
      fault_time = -1;
      ++faults;
      applyGripperMotors();
    }
  }

  void updateStatus() {
    const BoxSpec& b = scene.box;
    const Eigen::Isometry3d T_box_base = T_base_box.inverse();
    const double lid_mid = b.outer_size_m.z() - b.lid_thickness_m / 2;
    for (std::size_t i = 0; i < blocks.size(); ++i) {
      const Eigen::Vector3d p = T_box_base * eig(blocks[i]->getWorldTransform().getOrigin());
      BlockStatus& s = status[i];
      if (previous_z[i] >= lid_mid && p.z() < lid_mid) {
        for (std::size_t h = 0; h < hole_outlines.size(); ++h)
          if (polygonContains(hole_outlines[h], p.head<2>())) s.hole_passed = b.holes[h].name;
      }
      previous_z[i] = p.z();
      const double ix = b.outer_size_m.x() / 2 - b.wall_thickness_m, iy = b.outer_size_m.y() / 2 - b.wall_thickness_m;
      s.inside_box = std::abs(p.x()) < ix && std::abs(p.y()) < iy && p.z() < b.outer_size_m.z() - b.lid_thickness_m;
      s.inserted = s.inside_box && s.hole_passed == scene.blocks[i].hole;
      const Eigen::Vector3d pb = eig(blocks[i]->getWorldTransform().getOrigin());
      const Eigen::Vector2d rel = pb.head<2>() - scene.table.center_m;
      const bool over_table = std::abs(rel.x()) < scene.table.size_m.x() / 2 && std::abs(rel.y()) < scene.table.size_m.y() / 2;
      s.fell_off_table = s.fell_off_table || pb.z() < -0.02 || (!over_table && pb.z() < 0.05);
      s.resting_on_table = !s.inside_box && over_table && std::abs(pb.z() - 0) < 0.06 &&
                           blocks[i]->getLinearVelocity().length() < 0.01;
    }
  }

  void step() {
    world->stepSimulation(dt, 0, dt);
    sleep_at_rest.afterStep();
    ++steps;
    const double t = steps * dt;
    updateFault(t);
    updateStatus();
    if (step_observer) step_observer();
  }

  // Normal force (N) of each pad on blocks over the last step, from the impulses the solver
  // applied at their contact points.
  std::array<double, 2> padForces() const {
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
};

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
std::array<double, 2> World::padForces() const { return impl_->padForces(); }
void World::stepFor(double seconds) {
  const auto n = static_cast<std::int64_t>(std::llround(seconds / impl_->dt));
  for (std::int64_t i = 0; i < n; ++i) impl_->step();
}

int World::blockCount() const { return static_cast<int>(impl_->blocks.size()); }
Eigen::Isometry3d World::blockPose(int i) const { return eig(impl_->blocks.at(i)->getWorldTransform()); }
Eigen::Vector3d World::blockLinearVelocity(int i) const { return eig(impl_->blocks.at(i)->getLinearVelocity()); }
void World::placeBlock(int i, const Eigen::Isometry3d& T) {
  btRigidBody* b = impl_->blocks.at(i).get();
  b->setWorldTransform(bt(T));
  b->getMotionState()->setWorldTransform(bt(T));
  b->setLinearVelocity(btVector3(0, 0, 0));
  b->setAngularVelocity(btVector3(0, 0, 0));
  b->clearForces();
  impl_->sleep_at_rest.restart(b);  // a sleeping block would stay where it was put, even in mid-air
  impl_->previous_z[i] = (impl_->T_base_box.inverse() * T.translation()).z();
  impl_->status[i] = BlockStatus{};
}
int World::propCount() const { return static_cast<int>(impl_->props.size()); }
Eigen::Isometry3d World::propPose(int i) const { return eig(impl_->props.at(i)->getWorldTransform()); }
BlockStatus World::blockStatus(int i) const { return impl_->status.at(i); }
Eigen::Isometry3d World::holePose(int h) const {
  const HoleSpec& hole = impl_->scene.box.holes.at(h);
  return impl_->T_base_box * translation(hole.center_m.x(), hole.center_m.y(), impl_->scene.box.outer_size_m.z()) *
         Eigen::AngleAxisd(hole.yaw_rad, Eigen::Vector3d::UnitZ());
}
double World::lidTopZ() const { return impl_->scene.box.outer_size_m.z(); }

JointVector World::jointPositions() const { return impl_->jointPositionsNow(); }
JointVector World::jointVelocities() const {
  JointVector qd;
  for (int i = 0; i < 7; ++i) qd[i] = impl_->arm->getJointVel(i);
  return qd;
}
void World::resetArm(const JointVector& q) { impl_->resetArm(q); }
void World::setJointTargets(const JointVector& q, const JointVector& qd) { impl_->setJointTargets(q, qd); }
Eigen::Isometry3d World::T_base_tcp() const { return PandaModel::forwardTcp(jointPositions()); }
Eigen::Isometry3d World::linkPoseFromPhysics(int link) const {
  return eig(impl_->arm->getLink(link).m_collider->getWorldTransform());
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
void World::setFault(const FaultSpec& f) {
  if (!(f.probability >= 0 && f.probability <= 1)) throw std::invalid_argument("fault probability must be in [0, 1]");
  if (!(f.min_delay_s >= 0 && f.max_delay_s >= f.min_delay_s)) throw std::invalid_argument("fault delays must satisfy 0 <= min <= max");
  if (!(f.lift_off_m > 0)) throw std::invalid_argument("fault lift_off_m must be positive");
  impl_->fault = f;
  impl_->fault_rng = std::make_unique<Rng>(f.seed);
}
int World::faultsFired() const { return impl_->faults; }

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
