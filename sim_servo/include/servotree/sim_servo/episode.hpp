// One simulated episode under a task tree (`servotree run --sim`, and so every episode of
// `servotree eval`): the scene's world at the episode's seed, the simulated Panda handed to the
// task nodes through their shared context, a video if asked, and the simulator's verdict per
// block once the tree has ended. The nodes never see the ground truth; it only scores the run.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "servotree/bt/status.hpp"
#include "servotree/nodes/task_context.hpp"
#include "servotree/sim/block_verdict.hpp"
#include "servotree/sim/scene.hpp"

namespace servotree::sim {
class World;
class SimRobot;
}  // namespace servotree::sim

namespace servotree::sim_servo {

class EpisodeSteps;
class EpisodeRecorder;

/// What the episode is asked for.
struct EpisodeOptions {
  std::uint64_t seed = 0;           ///< the scene's layout and every random choice of the episode
  std::string fault;                ///< "drop:p=..." (sim::parseFaultSpec); empty: none
  std::string flow = "dis";         ///< the optical flow (servo::makeOpticalFlow)
  std::string depth_noise = "off";  ///< off|d435 (sim::parseDepthNoise)
  std::string colour_balance = "off";  ///< off|grey_world (servo::parseColourBalance)
  std::string video;                ///< an MP4 file of the scene and wrist cameras; empty: none
  /// Each step's record also lists every candidate's three distances (the learned distance's
  /// inputs), for training it; costs one more ranking per selection.
  bool features = false;
};

/// Checks what an episode would check of the live scene and its settings before anything
/// runs: the scene loads, and the depth noise, the colour balance and each variation parse.
/// Throws std::invalid_argument (or sim::SceneError for the scene) saying what is wrong.
void checkEpisodeSettings(const std::string& scene, const std::string& depth_noise, const std::string& colour_balance,
                          const std::vector<std::string>& vary);

/// One block's verdict at the end.
struct BlockOutcome {
  std::string block;
  sim::BlockVerdict verdict = sim::BlockVerdict::kOnTable;
};

/// The episode's result: what `--result` holds (docs/eval.md, "the episode record").
struct EpisodeResult {
  std::string scene;
  std::uint64_t seed = 0;
  bt::NodeStatus tree_status = bt::NodeStatus::IDLE;
  double sim_time_s = 0;
  int faults_fired = 0;
  std::vector<BlockOutcome> blocks;
  int inserted = 0;
  nlohmann::json time_split;  ///< where the wall time went, in seconds per stage
  nlohmann::json steps;       ///< the steps as EpisodeSteps scores them

  /// The `--result` file's text.
  std::string toJson() const;
};

class SimulatedEpisode {
 public:
  /// Every task-node report, with the simulated time it came at.
  using EventSink = std::function<void(const nodes::StepEvent& event, double sim_time_s)>;

  /// `scene` is the live scene (variations applied); `pool_dir` the demonstration pool. Throws
  /// std::invalid_argument for a pool that is not a folder and for bad options, sim::SceneError
  /// and servo::DemoFormatError as the scene and the pool are loaded.
  SimulatedEpisode(const sim::SceneSpec& scene, const std::filesystem::path& pool_dir, const EpisodeOptions& options,
                   EventSink on_event);
  ~SimulatedEpisode();
  SimulatedEpisode(const SimulatedEpisode&) = delete;
  SimulatedEpisode& operator=(const SimulatedEpisode&) = delete;

  /// The context the task nodes share (robot, pool, flow, seed).
  nodes::TaskContextPtr context() { return context_; }
  /// After every tick of the tree: video frame, block bookkeeping.
  void afterTick();
  /// After the tree ended with `status`: lets the blocks settle and judges every block.
  EpisodeResult finish(bt::NodeStatus status);

 private:
  // How a block fared, from what the simulator saw during the episode.
  struct BlockWatch {
    Eigen::Vector3d start = Eigen::Vector3d::Zero();
    bool lifted = false;  // rose 2 cm above where it lay
    bool moved = false;   // displaced by more than 5 mm
  };
  using Clock = std::chrono::steady_clock;

  nlohmann::json timeSplit() const;
  nlohmann::json candidateFeatures(const nodes::StepEvent& e);

  EpisodeOptions options_;
  Clock::time_point started_ = Clock::now();  // the episode was made: the constructor body runs after
  double setup_s_ = 0;  // loading the scene and the pool, making the world and the robot
  sim::SceneSpec scene_;
  std::unique_ptr<sim::World> world_;
  std::unique_ptr<sim::SimRobot> robot_;
  nodes::TaskContextPtr context_;
  std::vector<BlockWatch> watch_;
  std::unique_ptr<EpisodeSteps> steps_;
  std::unique_ptr<EpisodeRecorder> video_;
};

}  // namespace servotree::sim_servo
