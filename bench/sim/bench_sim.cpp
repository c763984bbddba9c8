// Simulation speed: physics steps per second of the shape-sorting scene, render rate of
// RGB + depth + mask (with read-back) at 256x256 and 640x480, and one scripted-expert episode.
#include <benchmark/benchmark.h>

#include "servotree/sim/camera.hpp"
#include "servotree/sim/expert.hpp"
#include "servotree/sim/recorder.hpp"
#include "servotree/sim/renderer.hpp"
#include "servotree/sim/world.hpp"

using namespace servotree::sim;

namespace {

const SceneSpec& scene() {
  static const SceneSpec s = loadScene(std::string(SERVOTREE_SOURCE_DIR) + "/sim/scenes/shape_sorting.json");
  return s;
}

// Physics alone, the arm holding its pose and the blocks resting: one item = one 1/240 s step.
void BM_PhysicsStep(benchmark::State& state) {
  World world(scene(), 1);
  for (auto _ : state) world.step();
  state.SetItemsProcessed(state.iterations());
  state.counters["x_real_time"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * world.timeStep(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PhysicsStep)->Unit(benchmark::kMicrosecond);

// Physics while the expert carries a block (contacts between fingers and block, arm moving).
void BM_PhysicsStepCarrying(benchmark::State& state) {
  World world(scene(), 1);
  SimRobotOptions o;
  o.render = false;
  SimRobot robot(world, o);
  Expert expert(robot, "square");
  while (expert.phase() != ExpertPhase::kOverHole) expert.step();
  JointVector q = world.jointPositions();
  world.setJointTargets(q, JointVector::Zero());
  for (auto _ : state) world.step();
  state.SetItemsProcessed(state.iterations());
  state.counters["x_real_time"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * world.timeStep(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PhysicsStepCarrying)->Unit(benchmark::kMicrosecond);

// RGB + depth + mask of the wrist camera, read back into cv::Mats. One item = one frame.
void BM_RenderWrist(benchmark::State& state) {
  World world(scene(), 1);
  Renderer renderer(world);
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
  SimRobotOptions o;
  o.render = false;
  SimRobot robot(world, o);
  Expert expert(robot, "circle");
  while (expert.phase() != ExpertPhase::kGrasp) expert.step();  // blocks in view
  const CameraView view = wristView(scene().wrist_camera, world.T_base_tcp(), w, h);
  for (auto _ : state) benchmark::DoNotOptimize(renderer.render(world, view));
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(renderer.glRenderer());
}
BENCHMARK(BM_RenderWrist)->Args({256, 256})->Args({640, 480})->Unit(benchmark::kMillisecond);

// One scripted-expert episode end to end (physics, IK, control), without and with recording the
// wrist camera at 256x256 every control period.
void BM_ExpertEpisode(benchmark::State& state) {
  std::uint64_t seed = 0;
  const char* names[3] = {"square", "circle", "triangle"};
  for (auto _ : state) {
    World world(scene(), seed);
    SimRobotOptions o;
    o.render = false;
    SimRobot robot(world, o);
    Expert expert(robot, names[seed % 3]);
    benchmark::DoNotOptimize(expert.run());
    ++seed;
  }
}
BENCHMARK(BM_ExpertEpisode)->Unit(benchmark::kMillisecond)->Iterations(12);

void BM_ExpertEpisodeRecorded(benchmark::State& state) {
  std::uint64_t seed = 0;
  const char* names[3] = {"square", "circle", "triangle"};
  for (auto _ : state) {
    benchmark::DoNotOptimize(recordExpertEpisode(scene(), seed, names[seed % 3]));
    ++seed;
  }
}
BENCHMARK(BM_ExpertEpisodeRecorded)->Unit(benchmark::kMillisecond)->Iterations(6);

}  // namespace
