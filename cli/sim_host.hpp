// `servotree run --sim`: the simulated robot a task tree drives. The run command is built
// without the simulation; cli/sim registers the host that builds the world, the robot and the
// task context, watches the episode (video, block motion) and judges every block at the end.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "servotree/bt/status.hpp"
#include "servotree/nodes/task_context.hpp"

namespace servotree::cli {

/// What `run` was asked for the simulation.
struct SimRunOptions {
  std::string scene;         ///< --sim: scene name or file
  std::uint64_t seed = 0;    ///< --seed: the scene's layout and every random choice of the episode
  std::string demos;         ///< --demos: a demo pool folder; empty = the default pool (recorded once)
  std::string fault;         ///< --fault drop:p=...
  std::string video;         ///< --video FILE.mp4
  std::string result;        ///< --result FILE.json
  std::string flow = "dis";  ///< --flow SPEC
  std::string depth_noise = "off";  ///< --depth-noise off|d435 (sim::parseDepthNoise)
  std::string colour_balance = "off";  ///< --colour-balance off|grey_world (servo::parseColourBalance)
  /// --vary NAME[:STRENGTH]: variations of the live scene on top of the scene file's own
  /// (sim::parseVariationOverlay); the default pool is still recorded without them.
  std::vector<std::string> vary;
  bool quiet = false;        ///< no per-step lines
  /// --features: each step of --result also lists every candidate's three distances (the
  /// learned distance's inputs), for training it; costs one more ranking per selection.
  bool features = false;
};

/// One simulated episode under a tree.
class SimEpisode {
 public:
  virtual ~SimEpisode() = default;
  /// The context the task nodes share (robot, pool, flow, seed).
  virtual nodes::TaskContextPtr context() = 0;
  /// After every tick of the tree: video frame, block bookkeeping.
  virtual void afterTick() = 0;
  /// After the tree ended with `status`: lets the blocks settle, prints the simulator's verdict
  /// per block and writes --result. Returns false when --result could not be written.
  virtual bool finish(bt::NodeStatus status) = 0;
};

using SimEpisodeFactory = std::function<std::unique_ptr<SimEpisode>(const SimRunOptions&)>;

/// Called once by cli/sim (static initialiser).
bool registerSimEpisodeFactory(SimEpisodeFactory factory);

/// A new episode. Throws std::invalid_argument (bad scene, pool or option: exit 2) or
/// std::runtime_error (the simulation is not built, rendering fails).
std::unique_ptr<SimEpisode> makeSimEpisode(const SimRunOptions& options);

}  // namespace servotree::cli
