// The simulated shape-sorting world: a Bullet 3 (double precision) multibody world at a fixed
// rate holding the table, the sorter box (static, built from convex pieces), the blocks and the
// Panda with its force-limited parallel gripper. Deterministic for a scene and seed.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "servotree/sim/panda_model.hpp"
#include "servotree/sim/scene.hpp"
#include "servotree/sim/visual.hpp"

namespace servotree::sim {

/// Where a block is, as the success check sees it.
struct BlockStatus {
  /// Passed through its own hole, all of it below the lid's underside and within the walls,
  /// and at rest: what a sceptic looking into the box would accept. A block jammed at a tilt
  /// in its hole, or still falling, is not inserted.
  bool inserted = false;
  bool inside_box = false;  ///< its centre below the lid and within the walls, through whichever hole
  bool wholly_inside = false;  ///< every point of it below the lid's underside and within the walls
  bool at_rest = false;     ///< moving slower than 1 cm/s and turning slower than 0.1 rad/s
  std::string hole_passed;  ///< name of the hole it went through; empty if none
  bool own_hole_passed = false;  ///< hole_passed is the block's own hole
  bool fell_off_table = false;
  bool resting_on_table = false;
};

/// When a forced drop may happen (the recovery experiment).
enum class FaultWindow {
  kAfterGrasp,  ///< the delay counts from the moment the fingers hold something
  kCarry,       ///< the delay counts from lift-off: the held block raised lift_off_m above its grasp
};

/// Random gripper opening while a block is held (the recovery experiment): each time the
/// gripper holds something, with `probability` it opens again, despite the close command, after
/// a delay drawn uniformly from [min_delay_s, max_delay_s] counted from the start of `window`.
/// With kCarry that is a seeded moment of the carry, between lift and release; a release that
/// comes first cancels it. A drop shows in the measured gripper width, as on a real gripper.
struct FaultSpec {
  double probability = 0.0;
  std::uint64_t seed = 0;
  double min_delay_s = 0.3;
  double max_delay_s = 1.5;
  FaultWindow window = FaultWindow::kAfterGrasp;
  double lift_off_m = 0.01;
  int max_faults = 0;  ///< at most this many drops per world; 0: no limit
};

/// Parses "drop:p=0.25[,seed=N][,at=carry|grasp][,min_s=S][,max_s=S][,max=N]" (the command line's
/// --fault): a kCarry window from 0.1 to 1.5 s unless given. Throws std::invalid_argument naming
/// the part that is wrong.
FaultSpec parseFaultSpec(const std::string& text);

/// The parallel gripper (the Franka Hand's figures where they matter).
struct GripperSpec {
  double max_width_m = 0.08;
  /// Grasp force: what each pad presses on a grasped object with (franka::Gripper::grasp's
  /// force). The hand is rated 70 N continuous (140 N peak); more than 70 N is refused.
  double grasp_force_N = 20.0;
  double speed_mps = 0.10;      ///< finger speed
  double pad_friction = 1.2;
  double pad_torsion_m = 0.006;  ///< torsional friction length of a pad's contact patch
};

class World {
 public:
  /// Applies the scene's variations for `seed` (variations.hpp): scene() is the varied scene.
  /// Throws SceneError for a scene the world cannot be built from, std::invalid_argument for a
  /// gripper outside the hand's ratings.
  World(const SceneSpec& scene, std::uint64_t seed, const GripperSpec& gripper = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const SceneSpec& scene() const;
  std::uint64_t seed() const;
  double timeStep() const;  ///< seconds per step()
  double time() const;      ///< simulated seconds since construction
  std::int64_t stepCount() const;

  /// Advances the physics by one step of 1 / rate_hz.
  void step();
  /// Called after every physics step (checks and diagnostics that need each 1/240 s); an empty
  /// function removes it.
  void setStepObserver(std::function<void()> observer);
  void stepFor(double seconds);

  // --- blocks ---------------------------------------------------------------------------
  int blockCount() const;
  Eigen::Isometry3d blockPose(int block) const;  ///< base frame, block centre
  Eigen::Vector3d blockLinearVelocity(int block) const;
  /// Puts a block at rest at a pose (scene set-up and tests only; never used by the robot).
  void placeBlock(int block, const Eigen::Isometry3d& T_base_block);
  BlockStatus blockStatus(int block) const;

  // --- props ----------------------------------------------------------------------------
  /// Distractors and occluders of the variations (scene().props says what each is).
  int propCount() const;
  Eigen::Isometry3d propPose(int prop) const;  ///< base frame, prop centre
  /// Pose of a hole's centre on the lid top surface, base frame (z up).
  Eigen::Isometry3d holePose(int hole) const;
  /// Top surface height of the lid (base frame z).
  double lidTopZ() const;

  // --- arm ------------------------------------------------------------------------------
  JointVector jointPositions() const;
  JointVector jointVelocities() const;
  /// Puts the arm at q at rest (initial set-up only; motion goes through setJointTargets).
  void resetArm(const JointVector& q);
  /// Joint motor set-points for the next steps (position + feed-forward velocity).
  void setJointTargets(const JointVector& q, const JointVector& qd);
  Eigen::Isometry3d T_base_tcp() const;
  /// Pose of a multibody link's collision frame as Bullet holds it (0..6 = arm links 1..7).
  Eigen::Isometry3d linkPoseFromPhysics(int link) const;

  // --- gripper --------------------------------------------------------------------------
  void commandGripper(bool close);
  bool gripperClosedCommand() const;
  double gripperWidth() const;  ///< distance between the pads, metres
  /// Normal force of each finger's pad on blocks during the last step, newtons (the squeeze).
  std::array<double, 2> padForces() const;
  bool gripperMoving() const;
  void setFault(const FaultSpec& fault);
  int faultsFired() const;

  // --- rendering ------------------------------------------------------------------------
  const std::vector<VisualPart>& visualParts() const;
  /// Pose of each visual body (index 0 = fixed world frame), base frame.
  std::vector<Eigen::Isometry3d> bodyPoses() const;
  /// Hash-free fingerprint of all poses, for determinism checks.
  std::vector<double> stateVector() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace servotree::sim
