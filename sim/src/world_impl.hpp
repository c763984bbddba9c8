// World's private state (World::Impl) and the helpers its parts share. Internal to sim/: the
// scene bodies, the arm, the gripper, fault injection and block status each have a world_*.cpp.
#pragma once

#include <btBulletDynamicsCommon.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyGearConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "servotree/sim/rng.hpp"
#include "servotree/sim/world.hpp"
#include "contact_islands.hpp"
#include "sleep_at_rest.hpp"
#include "warm_started_solver.hpp"

namespace servotree::sim {

inline constexpr double kMargin_m = 0.0005;  // small collision margins keep millimetre clearances real

// Collision groups: every arm link collides with the table, the box and the blocks (a link far
// from them costs only its broadphase box); the arm's links do not collide with each other.
inline constexpr int kGroupStatic = 1, kGroupBlock = 2, kGroupArm = 4;

inline btVector3 bt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
inline Eigen::Vector3d eig(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }
inline btTransform bt(const Eigen::Isometry3d& T) {
  const Eigen::Quaterniond q(T.linear());
  return btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()), bt(Eigen::Vector3d(T.translation())));
}
inline Eigen::Isometry3d eig(const btTransform& t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const btQuaternion q = t.getRotation();
  T.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).toRotationMatrix();
  T.translation() = eig(t.getOrigin());
  return T;
}
inline btQuaternion btq(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return btQuaternion(q.x(), q.y(), q.z(), q.w());
}

inline Eigen::Isometry3d translation(double x, double y, double z) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

inline MeshSpec boxMesh(const Eigen::Vector3d& half) {
  MeshSpec m;
  m.kind = MeshSpec::Kind::kBox;
  m.half_extents_m = half;
  return m;
}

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
  double held_tcp_z = NAN;  // TCP height when the fingers were found holding (kCarry), NaN if not
  double fault_delay = 0;   // drawn delay, counted from lift-off (kCarry)

  std::function<void()> step_observer;

  // world.cpp: the physics world, the order the bodies are built in, stepping.
  Impl(const SceneSpec& s, std::uint64_t sd, const GripperSpec& g);
  ~Impl();
  void step();

  // world_scene.cpp: the table, the box, the blocks and the props.
  btCollisionShape* keep(btCollisionShape* s);
  btRigidBody* newMovableBody(btCollisionShape* shape, const Eigen::Isometry3d& T, double mass_kg, double friction);
  btRigidBody* addStatic(btCollisionShape* shape, const Eigen::Isometry3d& T, double friction);
  void addVisual(int body, const Eigen::Isometry3d& T, const MeshSpec& mesh, const Material& m, int id);
  void buildTable();
  void buildBox();
  void buildBoxWalls(btCompoundShape* compound);
  void buildLid(btCompoundShape* compound);
  void addLidPiece(btCompoundShape* compound, const Polygon2& piece);
  btCollisionShape* prismShape(const Polygon2& inset_outline, double height_m);
  btCollisionShape* blockShape(const BlockSpec& b, MeshSpec& mesh);
  void buildBlocks(const std::vector<Eigen::Isometry3d>& poses);
  void buildProps();
  int armBody(int link) const { return 1 + static_cast<int>(blocks.size()) + link; }
  int propBody(int prop) const { return armBody(9) + prop; }

  // world_arm.cpp: the Panda's links, hand and fingers, their joints and joint motors.
  void buildArm();
  void newArmMultiBody();
  void addPedestalVisual();
  btCollisionShape* buildArmLink(int i);
  void addHand(btCompoundShape* link7);
  btCollisionShape* buildFinger(int f);
  void addArmColliders(const std::vector<btCollisionShape*>& link_shapes);
  void addJointMotorsAndLimits();
  void refreshArmTransforms();
  void resetArm(const JointVector& q);
  void setJointTargets(const JointVector& q, const JointVector& qd);
  JointVector jointPositionsNow() const;

  // world_gripper.cpp: the finger drive and gear, the pads' contacts.
  void addFingerDrive();
  void setUpPadContact(btMultiBodyLinkCollider* pad) const;
  int padOf(const btPersistentManifold* manifold, const btCollisionObject** other = nullptr) const;
  void forgetPadContacts();
  void applyGripperMotors();
  double width() const;
  std::array<double, 2> padForces() const;

  // world_fault.cpp: the forced openings of the recovery experiment.
  void updateFault(double t);

  // world_block_status.cpp: where each block is, as the success check sees it.
  void startBlockStatus();
  void updateStatus();
};

}  // namespace servotree::sim
