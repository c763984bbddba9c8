#include <gtest/gtest.h>

#include "cli_run.hpp"

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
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
  EXPECT_NE(r.output.find("no scene 'no_such_scene': neither a shipped scene ("), std::string::npos) << r.output;
  r = run("record --object square --depth-noise gaussian --out '" + out.string() + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--depth-noise: unknown depth noise 'gaussian' (off: exact depth, d435:"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(SimCli, SnapshotWritesAPicture) {
  const fs::path out = scratch("scene.png");
  const CliRun r = run("sim snapshot --scene tower --seed 2 --resolution 160x120 --out '" + out.string() + "'");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_GT(fs::file_size(out), 1000u);
}

TEST(SimCli, MissingEglIsAClearError) {
  // No EGL vendor library: the renderer must say so, not crash; that is the set-up, exit 2.
  const CliRun r = run("sim snapshot --out x.png", "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("no EGL device could be opened"), std::string::npos) << r.output;
}

// Exit 1 means "the expert failed"; a machine that cannot render is invalid set-up (2), for one
// demo and for a pool alike, and nothing is left behind.
TEST(SimCli, RecordWithoutAnEglDeviceExitsTwo) {
  const std::string no_egl = "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json";
  const fs::path out = scratch("no_egl_demo"), pool = scratch("no_egl_pool");
  CliRun r = run("record --object square --seed 3 --resolution 64x48 --out '" + out.string() + "'", no_egl);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("no EGL device could be opened"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
  r = run("record --seeds 0-1 --objects square --resolution 64x48 --out '" + pool.string() + "'", no_egl);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("no EGL device could be opened"), std::string::npos) << r.output;
}

// The scene file's wrist camera size is the default resolution; a scene given as a path (here
// without .json) is read from that path.
TEST(SimCli, RecordTakesTheScenesWristCameraSizeAndAScenePath) {
  const fs::path dir = scratch("own_scene");
  fs::create_directories(dir);
  std::ifstream in(std::string(SERVOTREE_SOURCE_DIR) + "/sim/scenes/shape_sorting.json");
  nlohmann::json scene = nlohmann::json::parse(in);
  scene["wrist_camera"]["width_px"] = 80;
  scene["wrist_camera"]["height_px"] = 60;
  std::ofstream(dir / "small") << scene.dump();
  const fs::path out = dir / "demo";
  const CliRun r = run("record --scene '" + (dir / "small").string() + "' --object circle --seed 4 --out '" +
                       out.string() + "'");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto demo = servotree::servo::loadDemonstration(out);
  EXPECT_EQ(demo.intrinsics.width, 80);
  EXPECT_EQ(demo.intrinsics.height, 60);
}

// --depth-noise d435 renders the D435-like model into the demo (dropouts, noise); off is exact.
TEST(SimCli, RecordWithDepthNoiseSavesNoisyDepth) {
  const fs::path clean = scratch("depth_clean"), noisy = scratch("depth_noisy");
  ASSERT_EQ(run("record --object square --seed 5 --resolution 64x64 --out '" + clean.string() + "'").status, 0);
  ASSERT_EQ(run("record --object square --seed 5 --resolution 64x64 --depth-noise d435 --out '" + noisy.string() + "'")
                .status,
            0);
  const auto a = servotree::servo::loadDemonstration(clean), b = servotree::servo::loadDemonstration(noisy);
  ASSERT_FALSE(a.frames.empty());
  ASSERT_FALSE(b.frames.empty());
  const cv::Mat da = a.frames[0].depth_m, db = b.frames[0].depth_m;
  ASSERT_EQ(da.size(), db.size());
  int differ = 0, dropped = 0;
  for (int v = 0; v < da.rows; ++v)
    for (int u = 0; u < da.cols; ++u) {
      differ += std::abs(da.at<float>(v, u) - db.at<float>(v, u)) > 1e-4f;
      dropped += da.at<float>(v, u) > 0 && db.at<float>(v, u) == 0;
    }
  EXPECT_GT(differ, da.rows * da.cols / 2);
  EXPECT_GT(dropped, 0);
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
