#include <gtest/gtest.h>

#include "cli_run.hpp"

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include "servotree/servo/demo.hpp"

namespace fs = std::filesystem;

namespace {

using servotree::test::CliRun;

CliRun run(const std::string& arguments, const std::string& env = "") { return servotree::test::runCli(arguments, env); }

fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(SERVOTREE_BINARY_DIR) / "test_sim_cli_tmp" / name;
  fs::remove_all(p);
  fs::create_directories(p.parent_path());
  return p;
}

}  // namespace

TEST(SimCli, RecordWritesADemonstrationThatLoads) {
  const fs::path out = scratch("square_3");
  const CliRun r = run("record --scene shape_sorting --object square --seed 3 --resolution 64x48 --out '" + out.string() + "'");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto demo = servotree::servo::loadDemonstration(out);
  EXPECT_EQ(demo.target_object, "square");
  EXPECT_EQ(demo.intrinsics.width, 64);
  EXPECT_EQ(demo.intrinsics.height, 48);
  EXPECT_GT(demo.frames.size(), 50u);
  // Never overwrites unless told to.
  const CliRun again = run("record --object square --seed 3 --resolution 64x48 --out '" + out.string() + "'");
  EXPECT_EQ(again.status, 2);
  EXPECT_NE(again.output.find("already exists"), std::string::npos) << again.output;
}

TEST(SimCli, InvalidInputIsRefusedWithExitStatusTwo) {
  const fs::path out = scratch("bad");
  CliRun r = run("record --object hexagon --out '" + out.string() + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("no block 'hexagon' (blocks: square, circle, triangle)"), std::string::npos) << r.output;
  r = run("record --object square --seed minus1 --out '" + out.string() + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--seed"), std::string::npos);
  r = run("record --object square --resolution 256 --out '" + out.string() + "'");
  EXPECT_EQ(r.status, 2);
  r = run("sim snapshot --scene no_such_scene --out x.png");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("no_such_scene.json: cannot open scene file"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(SimCli, SnapshotWritesAPicture) {
  const fs::path out = scratch("scene.png");
  const CliRun r = run("sim snapshot --scene tower --seed 2 --resolution 160x120 --out '" + out.string() + "'");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_GT(fs::file_size(out), 1000u);
}

TEST(SimCli, MissingEglIsAClearError) {
  // No EGL vendor library: the renderer must say so, not crash.
  const CliRun r = run("sim snapshot --out x.png", "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("no EGL device could be opened"), std::string::npos) << r.output;
}

TEST(SimCli, ExpertUnstacksTheTowerInOneEpisodePerSeed) {
  const CliRun r = run("sim expert --scene tower --seeds 1 --first-seed 3");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("taken 1    1/1 (100.0 %)  highest block at the start"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("episode    1/1 (100.0 %)  every block inserted"), std::string::npos) << r.output;
  // Scattered scenes keep one block per episode and print no per-episode rate.
  const CliRun scattered = run("sim expert --scene shape_sorting --seeds 1 --object circle");
  ASSERT_EQ(scattered.status, 0) << scattered.output;
  EXPECT_NE(scattered.output.find("circle     1/1 (100.0 %)"), std::string::npos) << scattered.output;
  EXPECT_EQ(scattered.output.find("every block inserted"), std::string::npos) << scattered.output;
}

TEST(SimCli, ExpertModesAreCheckedBeforeAnythingRuns) {
  CliRun r = run("sim expert --scene tower --unstack --separate");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--unstack and --separate exclude each other"), std::string::npos) << r.output;
  r = run("sim expert --scene tower --object square");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--object needs --separate"), std::string::npos) << r.output;
}
