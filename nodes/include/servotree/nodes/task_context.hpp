// What every task node shares (docs/architecture.md, "The task layer"): the robot, the
// demonstration pool, the optical flow, the servo and selection parameters, the episode's seed
// and a place to report steps.
// Handed to the nodes when they are registered (registerTaskNodes); a plugin's nodes get the same
// object through SERVOTREE_REGISTER_TASK_NODES (task_plugin.hpp). No global state: two trees
// with two contexts drive two robots.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "servotree/nodes/held_width.hpp"
#include "servotree/robot/robot.hpp"
#include "servotree/servo/demo_set.hpp"
#include "servotree/servo/flow.hpp"
#include "servotree/servo/ranking.hpp"
#include "servotree/servo/sequence_tracker.hpp"

namespace servotree::nodes {

/// One line of progress from a task node ("SelectDemo: square_3 (reprojection 21.4)").
struct StepEvent {
  std::string node;     ///< the node's name in the tree
  std::string kind;     ///< "select", "servo", "grasp", "insert", "recover", ...
  std::string message;  ///< for a person
  std::string json;     ///< the same as one JSON object (per-candidate scores, errors), for traces
};

struct TaskContext {
  /// The robot every node moves; must outlive the tree. Not thread-safe: one tree drives it.
  robot::Robot* robot = nullptr;
  /// The demonstrations to select from and replay.
  servo::DemoSet pool;
  /// Optical flow for servoing and selection.
  std::unique_ptr<servo::OpticalFlow> flow;
  servo::SequenceParams sequence;
  servo::SelectionParams selection;
  /// Seed of the episode: the random distance's draws and any other random choice of a node.
  std::uint64_t seed = 0;
  /// Selections made so far this episode (the random distance's draw index).
  std::uint64_t selections = 0;
  /// The live object the last selection found its demo's object on (the robust distance's
  /// footprint, base frame), for the servo of that demo's part to keep to; none after a
  /// selection that found none.
  struct SelectedObject {
    std::string demo, part;
    servo::Footprint footprint;
  };
  std::optional<SelectedObject> selected_object;
  /// The widths at which the closed fingers hold something.
  HeldWidth held;
  /// Control ticks a node may spend on one job before it fails with a timeout.
  int max_ticks_per_node = 1500;
  /// Where nodes report their steps; may be empty.
  std::function<void(const StepEvent&)> report;

  /// The robot, or a clear error when none was given.
  robot::Robot& arm() const;
  /// True when the measured width says the fingers hold something.
  bool holding(double gripper_width_m) const { return held.holds(gripper_width_m); }
  void emit(const StepEvent& event) const {
    if (report) report(event);
  }
};

using TaskContextPtr = std::shared_ptr<TaskContext>;

}  // namespace servotree::nodes
