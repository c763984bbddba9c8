// `servotree run TREE --sim`: the shipped trees driving the simulated Panda, as a user runs them,
// with a small pool recorded by `servotree record`; and the errors a user gets for bad input.
#include <gtest/gtest.h>

#include "cli_run.hpp"

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace {

using servotree::test::CliRun;

CliRun cli(const std::string& arguments, const std::string& env = "") { return servotree::test::runCli(arguments, env); }

fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(SERVOTREE_BINARY_DIR) / "test_run_sim_tmp" / name;
  fs::create_directories(p.parent_path());
  return p;
}

std::string tree(const std::string& name) { return (fs::path(SERVOTREE_SOURCE_DIR) / "trees" / name).string(); }

// Every block of one scene, in a folder of the calling test's own (CTest may run the tests at
// once, and a pool being recorded is locked); kept between runs, so a rerun records nothing.
fs::path poolOfScene(int seed) {
  const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  const fs::path pool = scratch(test + "_pool_" + std::to_string(seed));
  const CliRun r = cli("record --seeds " + std::to_string(seed) + " --objects all -j 2 --out '" + pool.string() + "'");
  EXPECT_EQ(r.status, 0) << r.output;
  return pool;
}

nlohmann::json readJson(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

}  // namespace

// With the demonstrations of this very scene in the pool, FlowControl-C must sort every block.
TEST(RunSim, SortingTreeInsertsEveryBlockWhenThePoolHoldsThisScene) {
  for (int seed : {3, 5}) {
    const fs::path pool = poolOfScene(seed);
    const fs::path result = scratch("sorting_" + std::to_string(seed) + ".json");
    const CliRun r = cli("run '" + tree("shape_sorting.xml") + "' --sim shape_sorting --seed " + std::to_string(seed) +
                         " --demos '" + pool.string() + "' --result '" + result.string() + "'");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("SelectDemo: selected"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("result: "), std::string::npos) << r.output;
    const nlohmann::json j = readJson(result);
    EXPECT_EQ(j["tree_status"], "SUCCESS");
    for (const char* block : {"square", "circle", "triangle"}) EXPECT_EQ(j["blocks"][block], "inserted") << seed << " " << block;
  }
}

// One forced drop during the carry: the recovery tree recovers, selects again and still sorts.
TEST(RunSim, RecoveryTreeRegraspsAfterAForcedDrop) {
  const fs::path pool = poolOfScene(3);
  const fs::path result = scratch("recovery.json");
  const CliRun r = cli("run '" + tree("shape_sorting_recovery.xml") + "' --sim shape_sorting --seed 3 --demos '" +
                       pool.string() + "' --fault drop:p=1,max=1 --result '" + result.string() + "'");
  EXPECT_NE(r.output.find("dropped while carrying"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Recover:"), std::string::npos) << r.output;
  const nlohmann::json j = readJson(result);
  EXPECT_EQ(j["faults_fired"], 1);
  int inserted = 0;
  for (const char* block : {"square", "circle", "triangle"}) inserted += j["blocks"][block] == "inserted";
  EXPECT_GE(inserted, 2) << r.output;
}

// The shipped tree tries a failed step again and leaves out the demo that failed: after the
// forced drop, the next selection of the same step takes another demo (here, of another block:
// the pool of scene 3 has one demo per block).
TEST(RunSim, ShippedTreeTriesAFailedStepAgainWithoutTheDemoThatFailed) {
  const fs::path pool = poolOfScene(3);
  const fs::path result = scratch("retry.json");
  const CliRun r = cli("run '" + tree("shape_sorting.xml") + "' --sim shape_sorting --seed 3 --demos '" + pool.string() +
                       "' --fault drop:p=1,max=1 --result '" + result.string() + "'");
  EXPECT_NE(r.output.find("Recover:"), std::string::npos) << r.output;
  const nlohmann::json j = readJson(result);
  EXPECT_EQ(j["faults_fired"], 1);
  const nlohmann::json& steps = j["steps"];
  std::size_t dropped = steps.size();
  for (std::size_t k = 0; k < steps.size(); ++k)
    if (steps[k]["reason"].get<std::string>().find("dropped while carrying") != std::string::npos) dropped = k;
  ASSERT_LT(dropped + 1, steps.size()) << r.output;  // the job went on after the drop
  EXPECT_NE(steps[dropped + 1]["selected_demo"], steps[dropped]["selected_demo"]) << r.output;
  for (const nlohmann::json& c : steps[dropped + 1]["candidates"])  // ranked, but left out
    EXPECT_EQ(c.value("left_out", false), c["name"] == steps[dropped]["selected_demo"]) << c.dump();
  int inserted = 0;
  for (const char* block : {"square", "circle", "triangle"}) inserted += j["blocks"][block] == "inserted";
  EXPECT_GE(inserted, 2) << r.output;
}

TEST(RunSim, BadInputIsExitStatusTwoWithTheReason) {
  const CliRun no_pool = cli("run '" + tree("shape_sorting.xml") + "' --sim shape_sorting --demos /nonexistent/pool");
  EXPECT_EQ(no_pool.status, 2) << no_pool.output;
  EXPECT_NE(no_pool.output.find("/nonexistent/pool"), std::string::npos) << no_pool.output;

  const CliRun bad_fault = cli("run '" + tree("shape_sorting.xml") + "' --sim shape_sorting --fault drop:p=2");
  EXPECT_EQ(bad_fault.status, 2) << bad_fault.output;
  EXPECT_NE(bad_fault.output.find("p must be in [0, 1]"), std::string::npos) << bad_fault.output;

  const CliRun bad_noise = cli("run '" + tree("shape_sorting.xml") + "' --sim shape_sorting --demos '" +
                               poolOfScene(3).string() + "' --depth-noise gaussian");
  EXPECT_EQ(bad_noise.status, 2) << bad_noise.output;
  EXPECT_NE(bad_noise.output.find("unknown depth noise 'gaussian'"), std::string::npos) << bad_noise.output;
  const CliRun bad_balance = cli("run '" + tree("shape_sorting.xml") + "' --sim shape_sorting --demos '" +
                                 poolOfScene(3).string() + "' --colour-balance auto");
  EXPECT_EQ(bad_balance.status, 2) << bad_balance.output;
  EXPECT_NE(bad_balance.output.find("--colour-balance 'auto': expected off or grey_world"), std::string::npos)
      << bad_balance.output;

  const CliRun no_sim = cli("run '" + tree("shape_sorting.xml") + "' --seed 3");
  EXPECT_EQ(no_sim.status, 2) << no_sim.output;

  const CliRun unknown_scene = cli("run '" + tree("shape_sorting.xml") + "' --sim no_such_scene");
  EXPECT_EQ(unknown_scene.status, 2) << unknown_scene.output;

  // A node given an unknown distance: the node, the tree's file and line, and the name.
  const fs::path bad_tree = scratch("bad_distance.xml");
  std::ofstream(bad_tree) << "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">\n"
                             "  <BehaviorTree ID=\"Main\">\n"
                             "    <SelectDemo distance=\"nearest\"/>\n"
                             "  </BehaviorTree>\n"
                             "</root>\n";
  const CliRun bad_distance = cli("run '" + bad_tree.string() + "' --sim shape_sorting --demos '" + poolOfScene(3).string() + "'");
  EXPECT_EQ(bad_distance.status, 2) << bad_distance.output;
  EXPECT_NE(bad_distance.output.find("SelectDemo"), std::string::npos) << bad_distance.output;
  EXPECT_NE(bad_distance.output.find("nearest"), std::string::npos) << bad_distance.output;
}

// With --trace, the task nodes' steps sit beside the status changes: every selection lists
// every candidate with its score.
TEST(RunSim, TraceHoldsEverySelectionsCandidatesAndScores) {
  const fs::path pool = poolOfScene(3);
  const fs::path trace = scratch("sorting_3.jsonl");
  const CliRun r = cli("run '" + tree("shape_sorting.xml") + "' --sim shape_sorting --seed 3 --quiet --demos '" +
                       pool.string() + "' --trace '" + trace.string() + "'");
  ASSERT_NE(r.status, 2) << r.output;
  std::ifstream in(trace);
  std::string line;
  int selections = 0, status_changes = 0;
  while (std::getline(in, line)) {
    const nlohmann::json e = nlohmann::json::parse(line);
    ASSERT_TRUE(e.contains("t_us")) << line;
    if (e.contains("status")) ++status_changes;
    if (e.value("kind", "") != "select") continue;
    ++selections;
    ASSERT_TRUE(e["candidates"].is_array()) << line;
    EXPECT_EQ(e["candidates"].size(), 3u) << line;
    for (const nlohmann::json& c : e["candidates"]) {
      EXPECT_TRUE(c.contains("name")) << line;
      EXPECT_TRUE(c.contains("score")) << line;
    }
  }
  EXPECT_GE(selections, 1);
  EXPECT_GT(status_changes, 10);
}
