// Node-layer overhead per control step: the grasp part of one demonstration replayed twice on
// the same scene, from the same start, with the same robot, flow and demo: once by a
// ServoToFrame node ticked by the engine (through nodes::TrackerDriver), once by a loop that
// drives servo::SequenceTracker itself. The simulation is deterministic, so both do the same
// control steps; what differs is the engine's tick, the node and the driver.
#include <benchmark/benchmark.h>

#include <array>
#include <chrono>
#include <ctime>
#include <string>

#include "bench_registry.hpp"
#include "machine_load.hpp"
#include "servotree/nodes/robot_servo.hpp"
#include "servotree/servo/sequence_tracker.hpp"
#include "sim_rig.hpp"

namespace servotree::bench {
namespace {

// A development scene whose own demos are in the pool: the replay converges, as it should for
// a per-step figure that covers servoing, replayed motion and the gripper.
constexpr std::uint64_t kSceneSeed = 3;
constexpr const char* kPart = "grasp";

// The demo SelectDemo picks in this scene, chosen by the real node (untimed).
std::string selectDemo(SimRig& rig) {
  bt::Tree tree = rig.factory->createTreeFromText(
      R"(<root BTCPP_format="4" main_tree_to_execute="T"><BehaviorTree ID="T">)"
      R"(<SelectDemo part="grasp" demo="{demo}"/></BehaviorTree></root>)");
  if (tree.tickOnce() != bt::NodeStatus::SUCCESS) throw std::runtime_error("SelectDemo found no demo in scene 3");
  return tree.rootBlackboard()->get<std::string>("demo");
}

// What a caller without the task layer writes: observe, let the tracker decide, execute its
// action, let one control period pass; stop when the part is done or cannot go on.
bool driveTracker(robot::Robot& robot, servo::SequenceTracker& tracker, int max_ticks) {
  robot::MotionState last = robot::MotionState::kIdle;
  for (int tick = 0; tick < max_ticks; ++tick) {
    const servo::TrackerAction a = tracker.step(nodes::toServoObservation(robot.observe(), last != robot::MotionState::kMoving));
    if (a.kind == servo::TrackerActionKind::Done) return true;
    if (a.kind == servo::TrackerActionKind::Failed) return false;
    if (a.kind == servo::TrackerActionKind::MoveTcp && !robot.commandTcp(robot::TcpTarget::fullPose(a.T_base_tcp_goal)))
      return false;
    if (a.kind == servo::TrackerActionKind::SetGripper)
      robot.commandGripper(a.gripper == servo::GripperCommand::Close ? robot::GripperCommand::kClose
                                                                     : robot::GripperCommand::kOpen);
    last = robot.advance().state;
    if (last == robot::MotionState::kFault || last == robot::MotionState::kBlocked) return false;
  }
  return false;
}

struct Replay {
  double seconds = 0.0;      // wall time from planning the part to its end
  double cpu_seconds = 0.0;  // the process's CPU time over the same span
  bool done = false;
};

// Wall and CPU time from construction on: on a loaded machine the CPU time leaves out the time
// other processes had the core, which the wall time includes.
class Stopwatch {
 public:
  Stopwatch() : wall_(std::chrono::steady_clock::now()), cpu_(std::clock()) {}
  Replay stop(bool done) const {
    return {std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_).count(),
            static_cast<double>(std::clock() - cpu_) / CLOCKS_PER_SEC, done};
  }

 private:
  std::chrono::steady_clock::time_point wall_;
  std::clock_t cpu_;
};

std::string servoTree(const std::string& demo) {
  return std::string(R"(<root BTCPP_format="4" main_tree_to_execute="T"><BehaviorTree ID="T">)") +
         R"(<ServoToFrame demo=")" + demo + R"(" part=")" + kPart + R"("/></BehaviorTree></root>)";
}

Replay replayDirectly(SimRig& rig, const std::string& demo) {
  const nodes::TaskContext& ctx = *rig.context;
  rig.clock.reset();
  // Timed from planning the part on, as the node plans it in its first tick.
  const Stopwatch watch;
  const std::size_t index = *ctx.pool.find(demo);
  // Servo targets read from the demo folder when the tracker reaches them, as the node does.
  servo::SequenceTracker tracker(ctx.pool[index].demo, kPart, *ctx.flow, ctx.sequence,
                                 [&ctx, index](std::size_t frame) { return ctx.pool.target(index, frame); });
  return watch.stop(driveTracker(*rig.robot, tracker, ctx.max_ticks_per_node));
}

Replay replayThroughNode(SimRig& rig, const std::string& demo) {
  bt::Tree tree = rig.factory->createTreeFromText(servoTree(demo));
  rig.clock.reset();
  const Stopwatch watch;
  bt::NodeStatus status;
  do status = tree.tickOnce();
  while (status == bt::NodeStatus::RUNNING);
  return watch.stop(status == bt::NodeStatus::SUCCESS);
}

void BM_ServoGraspPart(benchmark::State& state, BenchPool& pool, bool through_node) {
  double wall_s = 0.0, cpu_s = 0.0, untimed_rest_s = 0.0;
  std::array<double, ShareClock::kShareCount> share_s{};
  long steps = 0;
  bool done = true;
  for (auto _ : state) {
    SimRig rig(pool.scene(), pool.load(), kSceneSeed);  // the same start every time
    const std::string demo = selectDemo(rig);
    const long steps_before = rig.robot->controlSteps();
    const Replay r = through_node ? replayThroughNode(rig, demo) : replayDirectly(rig, demo);
    // The CPU time is the figure: the overhead is a fraction of a percent, and on a shared core
    // the wall time swings by more than that with what else runs.
    state.SetIterationTime(r.cpu_seconds);
    done = done && r.done;
    wall_s += r.seconds;
    cpu_s += r.cpu_seconds;
    untimed_rest_s += r.seconds - rig.clock.timedSeconds();
    for (int p = 0; p < ShareClock::kShareCount; ++p) share_s[p] += rig.clock.exclusiveSeconds(static_cast<ShareClock::Share>(p));
    steps += rig.robot->controlSteps() - steps_before;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["steps"] = static_cast<double>(steps) / n;
  state.counters["wall_ms_per_step"] = 1e3 * wall_s / static_cast<double>(steps);
  state.counters["cpu_ms_per_step"] = 1e3 * cpu_s / static_cast<double>(steps);
  // Wall time outside the robot, the flow and the fits: the tracker's own work plus, through
  // the node, the engine, the node and the driver; the difference between the two variants is
  // the node layer's cost without the swings of rendering, physics and flow in it.
  state.counters["rest_us_per_step"] = 1e6 * untimed_rest_s / static_cast<double>(steps);
  for (int p : {ShareClock::kPhysics, ShareClock::kRendering, ShareClock::kFlow, ShareClock::kFitting})
    state.counters[std::string(ShareClock::name(static_cast<ShareClock::Share>(p))) + "_us_per_step"] =
        1e6 * share_s[p] / static_cast<double>(steps);
  state.counters["done"] = done ? 1 : 0;
  state.counters["load1"] = loadAverage1();
  state.SetLabel(through_node ? "ServoToFrame node, engine ticks" : "SequenceTracker driven directly");
}

}  // namespace

void registerServoOverheadBenchmarks(BenchPool& pool) {
  for (const bool through_node : {false, true})
    benchmark::RegisterBenchmark(through_node ? "BM_ServoGraspPart/node" : "BM_ServoGraspPart/direct",
                                 [&pool, through_node](benchmark::State& state) { BM_ServoGraspPart(state, pool, through_node); })
        ->UseManualTime()
        ->Iterations(3)
        ->Unit(benchmark::kMillisecond);
}

}  // namespace servotree::bench
