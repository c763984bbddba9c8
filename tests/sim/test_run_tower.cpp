// The tower scene end to end, as a user runs it: `servotree record` takes the blocks above each
// recorded block off first (so each demo shows its block at the level where it lies once they are
// gone), and `servotree run trees/tower.xml --sim tower` unstacks the tower with such a pool.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_run.hpp"
#include "servotree/servo/demo.hpp"

namespace fs = std::filesystem;

namespace {

using servotree::test::CliRun;

// Top-down order circle, triangle, square (square at the bottom): every block sits at another
// level and two of them have blocks above.
constexpr int kSeed = 1;
constexpr double kBlockHeightM = 0.04;  // every block of the tower scene

fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(SERVOTREE_BINARY_DIR) / "test_run_tower_tmp" / name;
  fs::create_directories(p.parent_path());
  return p;
}

// The tower's blocks at kSeed, in a folder of the calling test's own (CTest may run the tests at
// once, and a pool being recorded is locked); kept between runs, so a rerun records nothing.
fs::path towerPool() {
  const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  const fs::path pool = scratch(test + "_pool");
  const CliRun r = servotree::test::runCli("record --scene tower --seeds " + std::to_string(kSeed) +
                                           " --objects all -j 2 --out '" + pool.string() + "'");
  EXPECT_EQ(r.status, 0) << r.output;
  return pool;
}

nlohmann::json readJson(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

// TCP height (base frame) of the frame the gripper first closes in: where the block was grasped.
double graspHeightM(const servotree::servo::Demonstration& demo) {
  for (const auto& f : demo.frames)
    if (f.gripper_command == servotree::servo::GripperCommand::kClose) return f.T_base_tcp.translation().z();
  ADD_FAILURE() << demo.name << " never closes the gripper";
  return NAN;
}

}  // namespace

TEST(RunTower, EachDemoGraspsItsBlockAtItsLevelAfterTheBlocksAboveAreTakenOff) {
  const fs::path pool = towerPool();
  const nlohmann::json index = readJson(pool / "index.json");
  ASSERT_EQ(index.at("demos").size(), 3u);
  // Blocks above each block, from the index; one block per level.
  std::map<std::string, std::vector<std::string>> above;
  for (const nlohmann::json& d : index.at("demos")) {
    EXPECT_EQ(d.at("status"), "ok") << d.dump();
    above[d.at("object")] = d.at("taken_off_first").get<std::vector<std::string>>();
  }
  EXPECT_EQ(above["circle"], std::vector<std::string>{});
  EXPECT_EQ(above["triangle"], std::vector<std::string>{"circle"});
  EXPECT_EQ(above["square"], (std::vector<std::string>{"circle", "triangle"}));

  const auto top = servotree::servo::loadDemonstrationManifest(pool / ("circle_" + std::to_string(kSeed)));
  const auto middle = servotree::servo::loadDemonstrationManifest(pool / ("triangle_" + std::to_string(kSeed)));
  const auto bottom = servotree::servo::loadDemonstrationManifest(pool / ("square_" + std::to_string(kSeed)));
  // Each grasp one block lower: the expert really took the blocks above off before recording.
  EXPECT_NEAR(graspHeightM(top) - graspHeightM(middle), kBlockHeightM, 0.005);
  EXPECT_NEAR(graspHeightM(middle) - graspHeightM(bottom), kBlockHeightM, 0.005);
  // And came back: every demo starts at the home pose, the pose the tree selects from.
  for (const auto* demo : {&middle, &bottom}) {
    const Eigen::Isometry3d& start = demo->frames.front().T_base_tcp;
    const Eigen::Isometry3d& home = top.frames.front().T_base_tcp;
    EXPECT_LT((start.translation() - home.translation()).norm(), 0.001) << demo->name;
    EXPECT_LT(Eigen::AngleAxisd(start.linear().transpose() * home.linear()).angle(), 0.01) << demo->name;
  }
}

// The single-demo form does the same, and a dry run of a pool says what each job takes off.
TEST(RunTower, RecordingACoveredBlockTakesTheBlocksAboveOffFirst) {
  const std::string seed = std::to_string(kSeed);
  const fs::path out = scratch("square_single");
  fs::remove_all(out);
  const CliRun single = servotree::test::runCli("record --scene tower --object square --seed " + seed + " --out '" +
                                                out.string() + "'");
  ASSERT_EQ(single.status, 0) << single.output;
  EXPECT_NE(single.output.find("taking off first (unrecorded): circle triangle"), std::string::npos) << single.output;
  const auto demo = servotree::servo::loadDemonstrationManifest(out);
  EXPECT_EQ(demo.target_object, "square");
  // The bottom block of the tower: grasped half a block above the table.
  EXPECT_NEAR(graspHeightM(demo), kBlockHeightM / 2, 0.005);

  const CliRun dry = servotree::test::runCli("record --scene tower --seeds " + seed + " --objects all --dry-run --out '" +
                                             scratch("dry_run_pool").string() + "'");
  ASSERT_EQ(dry.status, 0) << dry.output;
  EXPECT_NE(dry.output.find("circle, seed " + seed + ": to record\n"), std::string::npos) << dry.output;
  EXPECT_NE(dry.output.find("triangle, seed " + seed + ": to record after taking off circle\n"), std::string::npos)
      << dry.output;
  EXPECT_NE(dry.output.find("square, seed " + seed + ": to record after taking off circle, triangle\n"),
            std::string::npos)
      << dry.output;
  EXPECT_FALSE(fs::exists(scratch("dry_run_pool")));
}

// With the per-block demos of this very tower in the pool, the tree must take the blocks off in
// the order they lie, top first, and insert each into its hole.
TEST(RunTower, TowerTreeUnstacksTheTowerTopFirst) {
  const fs::path pool = towerPool();
  const fs::path result = scratch("tower.json");
  const std::string tree = (fs::path(SERVOTREE_SOURCE_DIR) / "trees" / "tower.xml").string();
  const CliRun r = servotree::test::runCli("run '" + tree + "' --sim tower --seed " + std::to_string(kSeed) +
                                           " --demos '" + pool.string() + "' --result '" + result.string() + "'");
  EXPECT_EQ(r.status, 0) << r.output;
  const nlohmann::json j = readJson(result);
  EXPECT_EQ(j["tree_status"], "SUCCESS") << r.output;
  for (const char* block : {"square", "circle", "triangle"}) EXPECT_EQ(j["blocks"][block], "inserted") << block;
  // The selections, in the order the tree made them.
  std::vector<std::string> selected;
  const std::string marker = "SelectDemo: selected ";
  for (std::size_t at = r.output.find(marker); at != std::string::npos; at = r.output.find(marker, at + 1)) {
    const std::size_t name = at + marker.size();
    selected.push_back(r.output.substr(name, r.output.find(' ', name) - name));
  }
  const std::string s = std::to_string(kSeed);
  EXPECT_EQ(selected, (std::vector<std::string>{"circle_" + s, "triangle_" + s, "square_" + s})) << r.output;
}
