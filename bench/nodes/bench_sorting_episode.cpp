// One whole shape-sorting episode: trees/shape_sorting.xml ticked to its end on the simulated
// Panda, the wrist camera rendered at the pool's resolution (256x256) in every control period
// (or, as `run --sim` does, only when a node observes), with the share of each part of the work
// (physics, rendering, flow, fitting, ranking, ...). Each repetition is the next scene of a
// list, so the median over repetitions is the median episode over scenes. Run it on one core
// (taskset -c N): the figure is for one core.
#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "bench_registry.hpp"
#include "machine_load.hpp"
#include "servotree/bt/blackboard.hpp"
#include "sim_rig.hpp"

namespace servotree::bench {
namespace {

struct EpisodeSet {
  const char* label;
  std::vector<std::uint64_t> seeds;
  bool frame_every_step;
};

// Scenes whose own demos are in the pool (development seeds, as the run --sim tests use), where
// the tree sorts all three blocks; and unseen scenes (evaluation seeds), where an episode ends
// wherever the tree fails, reported with how many blocks it inserted.
const std::vector<EpisodeSet>& episodeSets() {
  static const std::vector<EpisodeSet> sets = {
      {"pool_scenes/frame_every_step", {0, 1, 2, 3, 4}, true},
      {"pool_scenes/frame_on_observe", {0, 1, 2, 3, 4}, false},
      {"unseen_scenes/frame_every_step", {1000, 1001, 1002, 1003, 1004}, true}};
  return sets;
}

void BM_SortingEpisode(benchmark::State& state, BenchPool& pool, const EpisodeSet& episodes, std::size_t& next) {
  const std::uint64_t seed = episodes.seeds[next++ % episodes.seeds.size()];
  SimRig rig(pool.scene(), pool.load(), seed, episodes.frame_every_step);
  rig.factory->registerBehaviorTreeFromFile(std::string(SERVOTREE_SOURCE_DIR) + "/trees/shape_sorting.xml");
  auto blackboard = bt::Blackboard::create();
  blackboard->set("distance", std::string("reprojection"));  // what `run --sim` sets
  bt::Tree tree = rig.factory->createTree(rig.factory->mainTreeId(), blackboard);

  bt::NodeStatus status = bt::NodeStatus::IDLE;
  double episode_s = 0.0;
  for (auto _ : state) {
    rig.clock.reset();
    const auto start = std::chrono::steady_clock::now();
    do status = tree.tickOnce();
    while (status == bt::NodeStatus::RUNNING);
    episode_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    state.SetIterationTime(episode_s);
  }
  const ShareClock& clock = rig.clock;
  for (int s = 0; s < ShareClock::kShareCount; ++s) {
    const auto share = static_cast<ShareClock::Share>(s);
    state.counters[std::string(ShareClock::name(share)) + "_pct"] = 100.0 * clock.exclusiveSeconds(share) / episode_s;
  }
  // The rest: the engine, the tracker's own work (correspondences, loss, goals), reading servo
  // targets from the demo folders, grey images, the nodes' reports.
  state.counters["other_pct"] = 100.0 * (episode_s - clock.timedSeconds()) / episode_s;
  // SelectDemo's ticks with the rendering and flow inside them.
  state.counters["selection_incl_pct"] = 100.0 * clock.inclusiveSeconds(ShareClock::kRanking) / episode_s;
  state.counters["control_steps"] = static_cast<double>(rig.robot->controlSteps());
  state.counters["frames"] = static_cast<double>(rig.robot->observations());
  state.counters["sim_s"] = rig.world->time();
  state.counters["seed"] = static_cast<double>(seed);
  state.counters["success"] = status == bt::NodeStatus::SUCCESS ? 1 : 0;
  state.counters["inserted"] = rig.settleAndCountInserted();  // after the timed episode
  state.counters["load1"] = loadAverage1();
}

}  // namespace

void registerSortingEpisodeBenchmarks(BenchPool& pool) {
  for (const EpisodeSet& episodes : episodeSets()) {
    auto next = std::make_shared<std::size_t>(0);  // the repetition's scene, shared by its copies
    benchmark::RegisterBenchmark((std::string("BM_SortingEpisode/") + episodes.label).c_str(),
                                 [&pool, &episodes, next](benchmark::State& state) {
                                   BM_SortingEpisode(state, pool, episodes, *next);
                                 })
        ->UseManualTime()          // the episode's wall time
        ->MeasureProcessCPUTime()  // and its CPU time, less when other processes shared the core
        ->Iterations(1)
        ->Repetitions(static_cast<int>(episodes.seeds.size()))
        ->Unit(benchmark::kSecond);
  }
}

}  // namespace servotree::bench
