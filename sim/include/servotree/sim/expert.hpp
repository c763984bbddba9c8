// The scripted expert: from the true poses, picks one block and inserts it into its hole through
// named waypoints (approach, pre-grasp, grasp, lift, over-hole, insert, release, retreat), one
// control period per step() so a recorder can observe every frame. Used to record demonstrations.
// runSequence() runs one Expert per block in the same world (unstacking the tower scene).
#pragma once

#include <string>
#include <vector>

#include "servotree/sim/sim_robot.hpp"

namespace servotree::sim {

enum class ExpertPhase { kApproach, kPreGrasp, kGrasp, kClose, kLift, kOverHole, kInsert, kRelease, kRetreat, kDone, kFailed };
const char* toString(ExpertPhase phase);

struct ExpertOptions {
  double travel_speed_mps = 0.25;
  double fine_speed_mps = 0.08;      ///< for the last centimetres before grasp and insertion
  double approach_height_m = 0.16;   ///< TCP height above the table for approach and retreat
  double pregrasp_clearance_m = 0.05;
  double lift_clearance_m = 0.03;    ///< block bottom above the lid while carrying
  double release_clearance_m = 0.004;  ///< block bottom above the lid when released
  /// A hole with less clearance than this is a peg-in-hole: the block is lowered into it
  /// (slowly, its bottom insert_depth_m below the lid top, the hole's edges guiding it where it
  /// touches) before it is released, instead of being dropped from release_clearance_m above.
  double tight_clearance_m = 0.002;
  double insert_depth_m = 0.008;
  double insert_speed_mps = 0.02;
  double gripper_timeout_s = 1.5;
  double timeout_s = 40.0;           ///< one block, simulated seconds from the Expert's first step()
};

/// Result of one expert episode, judged by the world's success check after the block settled.
struct EpisodeResult {
  bool success = false;
  std::string hole_passed;
  bool fell_off_table = false;
  std::string failure;  ///< empty on success; otherwise the phase and reason
  double sim_time_s = 0;
};

class Expert {
 public:
  /// Plans for `block` of robot.world(); throws std::invalid_argument for an unknown block.
  Expert(SimRobot& robot, const std::string& block, const ExpertOptions& options = {});

  /// One control period: commands what the phase needs and advances the robot once.
  void step();
  bool finished() const;  ///< kDone or kFailed
  ExpertPhase phase() const;
  bool gripperClosedCommand() const;
  const std::string& failure() const;
  int block() const;

  /// Steps until finished, lets the block settle, and judges the episode.
  EpisodeResult run();

 private:
  bool tight() const;  ///< the block's hole is a peg-in-hole (tight_clearance_m)
  void enter(ExpertPhase phase);
  void moveTo(const Eigen::Vector3d& p_m, double yaw_rad, double speed_mps);
  void fail(const std::string& why);
  double graspYaw() const;
  Eigen::Vector3d graspPoint() const;

  SimRobot& robot_;
  int block_;
  int hole_;
  ExpertOptions options_;
  ExpertPhase phase_ = ExpertPhase::kApproach;
  bool entered_ = false;
  bool gripper_closed_ = false;
  int phase_steps_ = 0;
  double yaw_ = 0;
  Eigen::Vector3d grasp_point_ = Eigen::Vector3d::Zero();
  Eigen::Isometry3d T_tcp_block_ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d insert_target_ = Eigen::Vector3d::Zero();
  double insert_yaw_ = 0;
  double start_time_s_ = 0;
  std::string failure_;
};

/// Judges a block after an episode (no stepping).
EpisodeResult judgeBlock(const World& world, int block);

/// Names of the world's blocks ordered by their true centre height, highest first: the order in
/// which a stack can be taken apart (for the tower scene, the seeded stacking order reversed).
std::vector<std::string> topDownOrder(const World& world);

/// Result of runSequence(): one entry per block, in the order they were run.
struct SequenceResult {
  std::vector<std::string> blocks;
  std::vector<EpisodeResult> results;  ///< each judged again once the whole sequence is over
  bool success = false;                ///< every block inserted through its own hole
};

/// Runs one Expert per block, one after the other in the same world (each starts where the last
/// one retreated to and plans from the poses as they are then). A block that fails does not stop
/// the sequence; the next block is still tried. Throws std::invalid_argument for an unknown block.
SequenceResult runSequence(SimRobot& robot, const std::vector<std::string>& blocks, const ExpertOptions& options = {});

}  // namespace servotree::sim
