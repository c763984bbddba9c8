// The simulated Panda: its seven links, the hand and the two finger links as one Bullet
// multibody, with the arm joints' motors and limits, and setting or reading its joints.
#include <vector>

#include "home_pose.hpp"
#include "world_impl.hpp"

namespace servotree::sim {
namespace {

constexpr int kArmLinks = 9;  // 7 joints + 2 fingers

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

Material colored(const Eigen::Vector3d& color) {
  Material m;
  m.color = color;
  return m;
}
Material armWhite() { return colored(Eigen::Vector3d(0.92, 0.92, 0.92)); }
Material armDark() { return colored(Eigen::Vector3d(0.18, 0.18, 0.20)); }

MeshSpec capsuleMesh(double radius_m, double length_m) {
  MeshSpec m;
  m.kind = MeshSpec::Kind::kCapsule;
  m.radius_m = radius_m;
  m.length_m = length_m;
  return m;
}

}  // namespace

void World::Impl::buildArm() {
  newArmMultiBody();
  addPedestalVisual();
  std::vector<btCollisionShape*> link_shapes(kArmLinks);
  for (int i = 0; i < 7; ++i) link_shapes[i] = buildArmLink(i);
  for (int f = 0; f < 2; ++f) link_shapes[7 + f] = buildFinger(f);
  arm->finalizeMultiDof();
  world->addMultiBody(arm.get());
  addArmColliders(link_shapes);
  addJointMotorsAndLimits();
  addFingerDrive();
  resetArm(homeJoints(scene));
  applyGripperMotors();
}

void World::Impl::newArmMultiBody() {
  arm = std::make_unique<btMultiBody>(kArmLinks, 0.0, btVector3(0, 0, 0), true, false);
  arm->setBaseWorldTransform(btTransform::getIdentity());
  arm->setHasSelfCollision(false);
  arm->setCanSleep(false);  // it is driven by its motors' targets, which would not wake it
  arm->setLinearDamping(0.0);
  arm->setAngularDamping(0.0);
}

// Base: a static pedestal (visual only; it sits on the table).
void World::Impl::addPedestalVisual() {
  Segment s{{0, 0, 0.0}, {0, 0, 0.14}, 0.07};
  MeshSpec m;
  m.kind = MeshSpec::Kind::kCylinder;
  m.radius_m = s.radius;
  m.length_m = 0.14;
  addVisual(0, segmentFrame(s), m, armWhite(), kRobotId);
}

// Arm link i (0..6) as a revolute joint of the multibody; returns its collision shape.
btCollisionShape* World::Impl::buildArmLink(int i) {
  auto* compound = new btCompoundShape();
  shapes.emplace_back(compound);
  for (const Segment& s : linkSegments(i)) {
    const double len = (s.b - s.a).norm();
    btCollisionShape* c = new btCapsuleShapeZ(s.radius, len);
    shapes.emplace_back(c);
    compound->addChildShape(bt(segmentFrame(s)), c);
    addVisual(armBody(i), segmentFrame(s), capsuleMesh(s.radius, len), i % 2 ? armDark() : armWhite(), kRobotId);
  }
  if (i == 6) addHand(compound);
  btVector3 inertia;
  compound->calculateLocalInertia(kLinkMass_kg[i], inertia);
  const Eigen::Isometry3d J = PandaModel::jointOrigin(i);
  // Link COM at its DH frame origin: pivots and COMs coincide, which keeps the set-up exact.
  arm->setupRevolute(i, kLinkMass_kg[i], inertia, i - 1, btq(J.linear().transpose()), btVector3(0, 0, 1),
                     bt(Eigen::Vector3d(J.translation())), btVector3(0, 0, 0), true);
  return compound;
}

// The hand's box, part of link 7's shape, and the wrist camera's housing.
void World::Impl::addHand(btCompoundShape* link7) {
  const Eigen::Isometry3d T_hand = PandaModel::T_link7_hand() * translation(0, 0, kHandHalf_m.z());
  btCollisionShape* hand = keep(new btBoxShape(bt(kHandHalf_m)));
  link7->addChildShape(bt(T_hand), hand);
  addVisual(armBody(6), T_hand, boxMesh(kHandHalf_m), armWhite(), kRobotId);
  // The wrist camera housing (visual only, so it never occludes its own view it is set
  // back behind the lens).
  const Eigen::Vector3d p_cam = scene.wrist_camera.p_tcp_cam_m;
  const Eigen::Isometry3d T_cam = PandaModel::T_link7_tcp() * translation(p_cam.x() + 0.012, p_cam.y(), p_cam.z() - 0.015);
  addVisual(armBody(6), T_cam, boxMesh({0.012, 0.045, 0.012}), armDark(), kRobotId);
}

// Finger f (0, 1) as a prismatic joint on link 7; returns its pad's shape.
// Each finger is its pad: the link's frame sits at the pad's centre, turned as the hand, and
// the pad box is the link's own collision shape. (Inside a compound, Bullet drops the
// child's contact manifold, and with it the squeeze, whenever the child's and the block's
// bounding boxes merely touch, which they do while the faces are axis-aligned: for one step
// in several carries the pads then closed unopposed by 0.8 mm and shifted the block.)
btCollisionShape* World::Impl::buildFinger(int f) {
  const Eigen::Isometry3d T_hand = PandaModel::T_link7_hand();
  const double side = f == 0 ? 1.0 : -1.0;
  const Eigen::Vector3d pivot = T_hand * Eigen::Vector3d(0, 0, kFingerBase_m);
  const Eigen::Vector3d half(kPadDepth_m / 2, kPadThickness_m / 2, kPadLength_m / 2);
  btCollisionShape* pad = keep(new btBoxShape(bt(half)));
  addVisual(armBody(7 + f), Eigen::Isometry3d::Identity(), boxMesh(half), armDark(), kRobotId);
  const double mass = 0.05;
  btVector3 inertia;
  pad->calculateLocalInertia(mass, inertia);
  arm->setupPrismatic(7 + f, mass, inertia, 6, btq(T_hand.linear().transpose()), btVector3(0, side, 0), bt(pivot),
                      btVector3(0, side * kPadThickness_m / 2, kPadLength_m / 2), true);
  return pad;
}

void World::Impl::addArmColliders(const std::vector<btCollisionShape*>& link_shapes) {
  for (int i = 0; i < kArmLinks; ++i) {
    auto* col = new btMultiBodyLinkCollider(arm.get(), i);
    col->setCollisionShape(link_shapes[i]);
    col->setFriction(i >= 7 ? gripper.pad_friction : 0.5);
    if (i >= 7) setUpPadContact(col);
    colliders.emplace_back(col);
    world->addCollisionObject(col, kGroupArm, kGroupStatic | kGroupBlock);
    arm->getLink(i).m_collider = col;
  }
}

void World::Impl::addJointMotorsAndLimits() {
  for (int i = 0; i < 7; ++i) {
    auto* m = new btMultiBodyJointMotor(arm.get(), i, 0, 0.0, PandaModel::kTauMax_Nm[i] * dt);
    motors.emplace_back(m);
    world->addMultiBodyConstraint(m);
    auto* l = new btMultiBodyJointLimitConstraint(arm.get(), i, PandaModel::kQMin_rad[i], PandaModel::kQMax_rad[i]);
    limits.emplace_back(l);
    world->addMultiBodyConstraint(l);
  }
}

void World::Impl::refreshArmTransforms() {
  btAlignedObjectArray<btQuaternion> q;
  btAlignedObjectArray<btVector3> m;
  arm->forwardKinematics(q, m);
  arm->updateCollisionObjectWorldTransforms(q, m);
}

void World::Impl::resetArm(const JointVector& q) {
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

void World::Impl::setJointTargets(const JointVector& q, const JointVector& qd) {
  for (int i = 0; i < 7; ++i) {
    // Stiff position servo with velocity feed-forward, torque-limited like the real joints.
    motors[i]->setPositionTarget(q[i], 0.4);
    motors[i]->setVelocityTarget(qd[i], 1.0);
  }
}

JointVector World::Impl::jointPositionsNow() const {
  JointVector q;
  for (int i = 0; i < 7; ++i) q[i] = arm->getJointPos(i);
  return q;
}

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

}  // namespace servotree::sim
