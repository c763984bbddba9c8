// bench_recover: the figures of docs/recover.md, measured in the real simulation (Bullet world,
// EGL wrist camera, grasp demos the expert records in scene 0 when the program starts). Block
// poses are set and judged from the simulator's ground truth; Recover sees only the wrist camera
// and the TCP pose. Each benchmark runs its whole measurement once (one iteration), prints one
// line per case as it goes and reports the figures as counters:
//   BM_RecoverScores/BLOCK      the block's demo scored where Recover ranks (scenes 0-19)
//   BM_RecoverThenGrasp/BLOCK   the block dropped at six spots: Recover, then the grasp part
// Run: build/bin/bench_recover --benchmark_counters_tabular=true (docs/benchmarks.md).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "servotree/bt/factory.hpp"
#include "servotree/nodes/recover.hpp"
#include "servotree/nodes/tracker_driver.hpp"
#include "servotree/robot/pose.hpp"
#include "servotree/servo/ranking.hpp"
#include "servotree/servo/sequence_tracker.hpp"
#include "servotree/servo/table_clusters.hpp"
#include "servotree/sim/recorder.hpp"
#include "servotree/sim/sim_robot.hpp"
#include "servotree/sim/world.hpp"
#include "recover_rig.hpp"

namespace servotree::bench {
namespace {

using nodes::Recover;

const std::vector<std::string> kBlocks = {"square", "circle", "triangle"};

// The expert's demos of the shape-sorting scene, recorded once per program (nodes_test_util.hpp).
using nodes::test::recordedDemo;
using nodes::test::shapeSorting;
servo::DemoSet poolOf(const std::vector<std::string>& blocks) { return nodes::test::recordedPool(blocks); }

// Records the demos of `blocks` (if not yet), so that the timed part does not; false, with the
// benchmark skipped, when the expert or the renderer fails.
bool recorded(benchmark::State& state, const std::vector<std::string>& blocks) {
  try {
    for (const std::string& b : blocks) recordedDemo(b);
    return true;
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return false;
  }
}

std::string recoverTree(const std::string& attributes = "") {
  return "<root BTCPP_format=\"4\" main_tree_to_execute=\"T\"><BehaviorTree ID=\"T\"><Recover " + attributes +
         "/></BehaviorTree></root>";
}

using Rig = nodes::test::RecoverRig;

// Scores of one kind: their count, range, median and how many are within Recover's max_score.
struct Summary {
  std::vector<double> values;
  std::vector<double> sorted() const {
    std::vector<double> v = values;
    std::sort(v.begin(), v.end());
    return v;
  }
  int under() const {
    return static_cast<int>(
        std::count_if(values.begin(), values.end(), [](double x) { return x <= Recover::kDefaultMaxScore; }));
  }
  std::string text() const {
    if (values.empty()) return "n 0";
    const std::vector<double> v = sorted();
    char buffer[128];
    std::snprintf(buffer, sizeof(buffer), "n %zu, min %.1f, median %.1f, max %.1f, %d under max_score", v.size(),
                  v.front(), v[v.size() / 2], v.back(), under());
    return buffer;
  }
  /// `<name>_n`, `_min`, `_median`, `_max`, `_under` (0 for an empty summary, with n 0).
  void report(benchmark::State& state, const std::string& name) const {
    const std::vector<double> v = sorted();
    state.counters[name + "_n"] = static_cast<double>(v.size());
    state.counters[name + "_min"] = v.empty() ? 0.0 : v.front();
    state.counters[name + "_median"] = v.empty() ? 0.0 : v[v.size() / 2];
    state.counters[name + "_max"] = v.empty() ? 0.0 : v.back();
    state.counters[name + "_under"] = under();
  }
};

// The scores of the block's seed-0 grasp demo, alone as the pool, over scenes 0-19 (see
// BM_RecoverScores); `refused`: cluster poses outside the workspace or without a joint solution.
struct ScoreFigures {
  Summary home, home_gone, cluster, cluster_gone, other, axis;
  int refused = 0;
};

ScoreFigures measureScores(const std::string& b) {
  const std::string demo = b + "_0";
  ScoreFigures f;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    Rig rig(seed, poolOf({b}));
    const std::optional<Eigen::Vector2d> ray = nodes::foregroundRay(rig.context->pool.target(0, 0));
    if (!ray) throw std::runtime_error("demo " + demo + " shows no foreground in its first frame");
    const robot::Observation o = rig.robot->observe();
    const Eigen::Isometry3d T_obs = o.T_base_tcp;
    f.home.values.push_back(rig.scoreNow(demo));
    const std::vector<servo::TableCluster> clusters = servo::findTableClusters(servo::rgbdView(o), T_obs * o.T_tcp_cam);
    const auto clusterOf = [&](const std::string& block) -> const servo::TableCluster* {
      const Eigen::Vector2d p = rig.world->blockPose(rig.block(block)).translation().head<2>();
      for (const servo::TableCluster& c : clusters)
        if ((c.centroid_base.head<2>() - p).norm() < 0.02) return &c;
      return nullptr;
    };
    const Eigen::Isometry3d kept = rig.world->blockPose(rig.block(b));
    for (const std::string& o_block : kBlocks) {
      const servo::TableCluster* c = clusterOf(o_block);
      if (o_block == b || !c) continue;
      const auto T = nodes::poseShowingPointAlongRay(T_obs, o.T_tcp_cam, *ray, c->centroid_base);
      if (T && rig.moveTcp(*T)) f.other.values.push_back(rig.scoreNow(demo));
    }
    const servo::TableCluster* mine = clusterOf(b);
    rig.moveTcp(T_obs);
    rig.placeBlock(b, 0.95, 0.50);
    f.home_gone.values.push_back(rig.scoreNow(demo));
    rig.world->placeBlock(rig.block(b), kept);
    rig.world->stepFor(0.2);
    if (!mine) continue;
    // The simpler rule for comparison: the cluster on the optical axis.
    const auto T_axis =
        nodes::poseShowingPointAlongRay(T_obs, o.T_tcp_cam, Eigen::Vector2d::Zero(), mine->centroid_base);
    if (T_axis && rig.moveTcp(*T_axis)) f.axis.values.push_back(rig.scoreNow(demo));
    const auto T = nodes::poseShowingPointAlongRay(T_obs, o.T_tcp_cam, *ray, mine->centroid_base);
    if (!T || !rig.moveTcp(*T)) {
      ++f.refused;
      continue;
    }
    f.cluster.values.push_back(rig.scoreNow(demo));
    rig.placeBlock(b, 0.95, 0.50);
    f.cluster_gone.values.push_back(rig.scoreNow(demo));
  }
  return f;
}

// Scenes 0-19, the block's seed-0 grasp demo alone as the pool: the demo's reprojection score at
// the home pose with the block where the scene put it (home) and with the block taken off the
// table (home_gone); then, from the pose Recover moves to for the block's cluster (found from
// the home view), with the block there (cluster) and taken away (cluster_gone), and, for every
// other block's cluster, that block shown where the demo shows its own (other); and from the
// pose that puts the block's cluster on the optical axis (axis), the simpler rule.
void BM_RecoverScores(benchmark::State& state, const std::string& b) {
  if (!recorded(state, {b})) return;
  ScoreFigures f;
  try {
    for (auto _ : state) f = measureScores(b);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  std::printf("%s_0 at home: block there %s | block gone %s\n", b.c_str(), f.home.text().c_str(),
              f.home_gone.text().c_str());
  std::printf("%s_0 at its cluster's pose: block there %s | block gone %s | another block there %s\n", b.c_str(),
              f.cluster.text().c_str(), f.cluster_gone.text().c_str(), f.other.text().c_str());
  std::printf("%s_0 with the block's cluster on the optical axis instead: %s\n", b.c_str(), f.axis.text().c_str());
  std::printf("%s_0: cluster poses refused (workspace, joint limits): %d\n", b.c_str(), f.refused);
  std::fflush(stdout);
  f.home.report(state, "home");
  f.home_gone.report(state, "home_gone");
  f.cluster.report(state, "cluster");
  f.cluster_gone.report(state, "cluster_gone");
  f.other.report(state, "other");
  f.axis.report(state, "axis");
  state.counters["refused"] = f.refused;
}

// What happened to the drops of one block (see BM_RecoverThenGrasp).
struct DropFigures {
  int drops = 0, found = 0, right_demo = 0, in_view = 0, held = 0;
  Summary scores, ticks;  // of the drops Recover found
};

DropFigures measureDrops(const std::string& b) {
  const std::vector<Eigen::Vector2d> spots = {{0.30, 0.08},  {0.33, 0.09},  {0.36, 0.10},
                                              {0.36, -0.44}, {0.42, -0.45}, {0.30, -0.42}};
  const double k_block = static_cast<double>(std::find(kBlocks.begin(), kBlocks.end(), b) - kBlocks.begin());
  DropFigures f;
  for (std::size_t k = 0; k < spots.size(); ++k) {
    Rig rig(0, poolOf(kBlocks));
    rig.placeBlock(b, spots[k].x(), spots[k].y(), 0.4 * static_cast<double>(k) + k_block);
    const int home_px = rig.pixelsOf(b);
    if (!rig.moveTcp(Eigen::Vector3d(spots[k].x(), spots[k].y(), 0.16))) continue;
    bt::Tree tree = rig.factory.createTreeFromText(recoverTree("objects=\"" + b + "\""));
    int ticks = 0;
    bt::NodeStatus status = bt::NodeStatus::RUNNING;
    while (status == bt::NodeStatus::RUNNING && ticks < 3000) {
      status = tree.tickOnce();
      ++ticks;
    }
    ++f.drops;
    const auto bb = tree.rootBlackboard();
    std::printf("%-8s at (%.2f, %.2f), %3d px at home: %s after %d ticks, %d clusters", b.c_str(), spots[k].x(),
                spots[k].y(), home_px, std::string(bt::toString(status)).c_str(), ticks,
                bb->get<int>("clusters_visited"));
    if (status != bt::NodeStatus::SUCCESS) {
      std::printf(": %s\n", bb->get<std::string>("reason").c_str());
      continue;
    }
    ++f.found;
    f.ticks.values.push_back(ticks);
    const std::string demo = bb->get<std::string>("demo");
    const double score = bb->get<double>("score");
    f.scores.values.push_back(score);
    const int px = rig.pixelsOf(b);
    f.right_demo += demo == b + "_0";
    f.in_view += px > 300;
    std::printf(", %s %.1f, %d px", demo.c_str(), score, px);
    const servo::Demonstration full = rig.context->pool.loadFull(*rig.context->pool.find(demo));
    servo::SequenceTracker tracker(full, "grasp", *rig.context->flow, rig.context->sequence);
    nodes::TrackerDriver driver(*rig.robot, tracker);
    nodes::DriverTick t;
    for (int i = 0; i < 1500; ++i) {
      t = driver.tick();
      if (t.done() || t.failed()) break;
    }
    for (int i = 0; i < 10; ++i) rig.robot->advance();
    const double width_m = rig.robot->observe().gripper_width_m;
    const bool ok = t.done() && rig.context->holding(width_m);
    f.held += ok;
    std::printf("; grasp part %s\n", ok ? "holds it" : (t.error.empty() ? "closed on nothing" : t.error.c_str()));
    std::fflush(stdout);
  }
  return f;
}

// The block dropped at six table positions outside (or at the edge of) the home view, the arm
// 16 cm above it; Recover with the three seed-0 demos, restricted to the dropped block's object
// as a tree would after a drop; then the grasp part of the demo it reports, replayed from there.
void BM_RecoverThenGrasp(benchmark::State& state, const std::string& b) {
  if (!recorded(state, kBlocks)) return;
  DropFigures f;
  try {
    for (auto _ : state) f = measureDrops(b);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  std::printf("%s: %d drops: Recover found %d (the right demo %d, in view %d); the grasp part then held %d\n",
              b.c_str(), f.drops, f.found, f.right_demo, f.in_view, f.held);
  std::fflush(stdout);
  state.counters["drops"] = f.drops;
  state.counters["found"] = f.found;
  state.counters["right_demo"] = f.right_demo;
  state.counters["in_view"] = f.in_view;
  state.counters["held"] = f.held;
  const std::vector<double> scores = f.scores.sorted(), ticks = f.ticks.sorted();
  state.counters["score_min"] = scores.empty() ? 0.0 : scores.front();
  state.counters["score_max"] = scores.empty() ? 0.0 : scores.back();
  state.counters["ticks_min"] = ticks.empty() ? 0.0 : ticks.front();
  state.counters["ticks_max"] = ticks.empty() ? 0.0 : ticks.back();
}

// One iteration each: a measurement is a fixed set of cases, not a loop to time.
#define SERVOTREE_RECOVER_BENCH(function, block)          \
  BENCHMARK_CAPTURE(function, block, std::string(#block)) \
      ->Iterations(1)                                     \
      ->UseRealTime()                                     \
      ->MeasureProcessCPUTime()                           \
      ->Unit(benchmark::kSecond)
SERVOTREE_RECOVER_BENCH(BM_RecoverScores, square);
SERVOTREE_RECOVER_BENCH(BM_RecoverScores, circle);
SERVOTREE_RECOVER_BENCH(BM_RecoverScores, triangle);
SERVOTREE_RECOVER_BENCH(BM_RecoverThenGrasp, square);
SERVOTREE_RECOVER_BENCH(BM_RecoverThenGrasp, circle);
SERVOTREE_RECOVER_BENCH(BM_RecoverThenGrasp, triangle);

}  // namespace
}  // namespace servotree::bench
