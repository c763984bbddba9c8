// One simulated episode set up as `servotree run --sim` sets it up: the shape-sorting world at a
// seed, the simulated Panda rendering its wrist camera at the pool's resolution, a task context
// with the pool and the default flow, and a factory with the task nodes. Every part is the real
// one; the robot, the flow, the fits and the SelectDemo / ObjectsOnTable ticks are only wrapped
// to be timed on the rig's ShareClock.
#pragma once

#include <cstdint>
#include <memory>

#include "servotree/bt/factory.hpp"
#include "servotree/nodes/task_context.hpp"
#include "servotree/servo/demo_set.hpp"
#include "servotree/sim/scene.hpp"
#include "servotree/sim/sim_robot.hpp"
#include "servotree/sim/world.hpp"
#include "share_clock.hpp"
#include "timed_robot.hpp"

namespace servotree::bench {

struct SimRig {
  /// `frame_every_step`: render the camera in every control period, also where no node
  /// observes (TimedRobot). Throws what the world, the renderer or the flow throw (no EGL
  /// device, bad scene).
  SimRig(const sim::SceneSpec& scene, servo::DemoSet pool, std::uint64_t seed, bool frame_every_step = false);
  SimRig(const SimRig&) = delete;
  SimRig& operator=(const SimRig&) = delete;

  /// Lets the blocks settle (as `run --sim` does before judging) and counts those inserted
  /// through their hole: the simulator's verdict, read after the tree has ended.
  int settleAndCountInserted();

  ShareClock clock;  // first: the timed parts below refer to it
  std::unique_ptr<sim::World> world;
  std::unique_ptr<sim::SimRobot> sim_robot;
  std::unique_ptr<TimedRobot> robot;  // what the nodes drive
  nodes::TaskContextPtr context;
  std::unique_ptr<bt::BehaviorTreeFactory> factory;
};

}  // namespace servotree::bench
