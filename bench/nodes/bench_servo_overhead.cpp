// Node-layer overhead per control step: the grasp part of one demonstration replayed twice on
// the same scene, from the same start, with the same robot, flow and demo: once by a
// ServoToFrame node ticked by the engine (through nodes::TrackerDriver), once by a loop that
// drives servo::SequenceTracker itself. The simulation is deterministic, so both do the same
// control steps; what differs is the engine's tick, the node and the driver.
#include <benchmark/benchmark.h>

#include <array>
#include <chrono>
#include <optional>
#include <string>

#include "bench_registry.hpp"
#include "machine_load.hpp"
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
    const servo::TrackerAction a = tracker.step(robot.observe());
    if (a.kind == servo::TrackerActionKind::Done) return true;
    if (a.kind == servo::TrackerActionKind::Failed) return false;
    if (a.kind == servo::TrackerActionKind::MoveTcp && !robot.commandTcp(robot::TcpTarget::fullPose(a.T_base_tcp_goal)))
      return false;
    if (a.kind == servo::TrackerActionKind::SetGripper)
      robot.commandGripper(a.gripper);
    last = robot.advance().state;
    if (last == robot::MotionState::kFault || last == robot::MotionState::kBlocked) return false;
  }
  return false;
}

std::string servoTree(const std::string& demo) {
  return std::string(R"(<root BTCPP_format="4" main_tree_to_execute="T"><BehaviorTree ID="T">)") +
         R"(<ServoToFrame demo=")" + demo + R"(" part=")" + kPart + R"("/></BehaviorTree></root>)";
}

// From planning the part (as the node plans it in its first tick) to its end.
bool replayDirectly(SimRig& rig, const std::string& demo) {
  const nodes::TaskContext& ctx = *rig.context;
  const std::size_t index = *ctx.pool.find(demo);
  // Servo targets read from the demo folder when the tracker reaches them, as the node does.
  servo::SequenceTracker tracker(ctx.pool[index].demo, kPart, *ctx.flow, ctx.sequence,
                                 [&ctx, index](std::size_t frame) { return ctx.pool.target(index, frame); });
  return driveTracker(*rig.robot, tracker, ctx.max_ticks_per_node);
}

bool replayThroughNode(bt::Tree& tree) {
  bt::NodeStatus status;
  do status = tree.tickOnce();
  while (status == bt::NodeStatus::RUNNING);
  return status == bt::NodeStatus::SUCCESS;
}

void BM_ServoGraspPart(benchmark::State& state, BenchPool& pool, bool through_node) {
  double wall_s = 0.0, untimed_rest_s = 0.0;
  std::array<double, ShareClock::kShareCount> share_s{};
  long steps = 0;
  bool done = true;
  for (auto _ : state) {
    // Set-up out of both clocks: a fresh world (the same start every time), the demo
    // SelectDemo picks, the node's tree.
    state.PauseTiming();
    SimRig rig(pool.scene(), pool.load(), kSceneSeed);
    const std::string demo = selectDemo(rig);
    std::optional<bt::Tree> tree;
    if (through_node) tree = rig.factory->createTreeFromText(servoTree(demo));
    const long steps_before = rig.robot->controlSteps();
    rig.clock.reset();
    state.ResumeTiming();

    const auto start = std::chrono::steady_clock::now();
    done = (through_node ? replayThroughNode(*tree) : replayDirectly(rig, demo)) && done;
    const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    state.SetIterationTime(elapsed_s);

    wall_s += elapsed_s;
    untimed_rest_s += elapsed_s - rig.clock.timedSeconds();
    for (int p = 0; p < ShareClock::kShareCount; ++p) share_s[p] += rig.clock.exclusiveSeconds(static_cast<ShareClock::Share>(p));
    steps += rig.robot->controlSteps() - steps_before;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["steps"] = static_cast<double>(steps) / n;
  state.counters["wall_ms_per_step"] = 1e3 * wall_s / static_cast<double>(steps);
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
        ->UseManualTime()  // the wall time of the replay alone
        // The CPU column then holds the process's CPU time of the replays alone: on a shared
        // core it leaves out the time other processes had it, which the wall time includes.
        ->MeasureProcessCPUTime()
        ->Iterations(3)
        ->Unit(benchmark::kMillisecond);
}

}  // namespace servotree::bench
