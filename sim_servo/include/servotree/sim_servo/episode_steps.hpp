// The steps of one simulated episode as the evaluation scores them (docs/eval.md): a step starts
// at each demonstration selection (a SelectDemo `select` report) and lasts until the next one
// or the end of the episode. The task nodes' reports say what the tree did (the demo selected,
// every candidate's score, servo steps, the node that failed and why); the world's ground truth
// says what happened (the block in hand, where it ended). Ground truth is only read here, to
// score the run afterwards; no node ever sees it.
#pragma once

#include <chrono>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "servotree/nodes/task_context.hpp"
#include "servotree/sim/world.hpp"

namespace servotree::sim_servo {

class EpisodeSteps {
 public:
  /// `world` must outlive this object; its blocks are taken to rest where they are now.
  explicit EpisodeSteps(const sim::World& world);

  /// Every task-node report, in order.
  void onEvent(const nodes::StepEvent& event);
  /// Every candidate's distances at the selection reported next (run --features).
  void setFeatures(nlohmann::json features) { next_features_ = std::move(features); }
  /// After every tick: which block the gripper carries.
  void afterTick();
  /// After the blocks have settled at the end of the episode: closes the last step and returns
  /// every step as a JSON array (fields in docs/eval.md, "steps").
  nlohmann::json finish();

 private:
  struct Step {
    nlohmann::json select;            // the selection's report (demo, candidates)
    nlohmann::json features;          // every candidate's three distances, when asked for
    std::string in_hand;              // the block last carried during the step; empty if none
    int servo_steps = 0;              // control steps of the servo and insert replays reported
    long ticks = 0;                   // control periods the step lasted
    std::string failed_node, failed_type, reason;  // the first action that failed in the step
    std::chrono::steady_clock::time_point started;
    double sim_started_s = 0;
  };
  void open(const nlohmann::json& select);
  void close();
  std::string verdictOf(const Step& step) const;

  const sim::World& world_;
  std::vector<double> rest_z_m_;  // each block's height lying on the table
  bool open_ = false;
  Step step_;
  nlohmann::json steps_ = nlohmann::json::array();
  std::vector<nlohmann::json> pending_failures_;
  nlohmann::json next_features_;  // failures reported before the first selection
};

}  // namespace servotree::sim_servo
