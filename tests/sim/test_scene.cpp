#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "servotree/sim/placement.hpp"
#include "servotree/robot/pose.hpp"
#include "servotree/sim/scene.hpp"
#include "servotree/sim/world.hpp"
#include "sim_test_util.hpp"

using namespace servotree::sim;

namespace {
nlohmann::json shippedJson() {
  std::ifstream in(test::scenePath("shape_sorting"));
  return nlohmann::json::parse(in);
}
std::string errorOf(const nlohmann::json& j) {
  try {
    parseScene(j.dump(), "bad.json");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Scene, ShippedScenesLoad) {
  const SceneSpec s = test::shippedScene("shape_sorting");
  EXPECT_EQ(s.name, "shape_sorting");
  ASSERT_EQ(s.blocks.size(), 3u);
  ASSERT_EQ(s.box.holes.size(), 3u);
  EXPECT_EQ(s.blocks[s.blockIndex("triangle")].shape, ShapeKind::kTriangle);
  const SceneSpec t = test::shippedScene("tower");
  EXPECT_EQ(t.placement.mode, PlacementMode::kTower);
}

TEST(Scene, BadFieldsAreNamedWithTheFile) {
  auto j = shippedJson();
  j["blocks"][1]["mass_kg"] = -1;
  EXPECT_EQ(errorOf(j), "bad.json: blocks[1].mass_kg: expected a number > 0, got -1");
  j = shippedJson();
  j["box"]["holes"][2]["shape"] = "star";
  EXPECT_NE(errorOf(j).find("bad.json: box.holes[2].shape: unknown shape 'star'"), std::string::npos);
  j = shippedJson();
  j["blocks"][0].erase("size_m");
  EXPECT_EQ(errorOf(j), "bad.json: blocks[0].size_m: missing");
  j = shippedJson();
  j["blocks"][0]["hole"] = "star";
  EXPECT_EQ(errorOf(j), "bad.json: blocks[0].hole: no hole named 'star'");
  j = shippedJson();
  j["table"]["material"]["color"] = {1.0, 2.0, 0.0};
  EXPECT_NE(errorOf(j).find("table.material.color"), std::string::npos);
}

TEST(Scene, UnreadableAndInvalidJsonAreReported) {
  try {
    loadScene("/nonexistent/scene.json");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
  EXPECT_THROW(parseScene("{ not json", "x.json"), SceneError);
}

TEST(Placement, SameSeedSamePosesAndBlocksKeepApart) {
  const SceneSpec s = test::shippedScene("shape_sorting");
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    const auto a = drawBlockPoses(s, seed), b = drawBlockPoses(s, seed);
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_TRUE(a[i].isApprox(b[i], 0));
      for (std::size_t k = 0; k < i; ++k)
        EXPECT_GE((a[i].translation() - a[k].translation()).head<2>().norm(), s.placement.min_separation_m);
    }
  }
  EXPECT_FALSE(drawBlockPoses(s, 1)[0].isApprox(drawBlockPoses(s, 2)[0]));
}

TEST(Placement, TowerStacksEveryOrderOverSeeds) {
  const SceneSpec s = test::shippedScene("tower");
  std::set<int> bottoms;
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    const auto poses = drawBlockPoses(s, seed);
    int bottom = 0;
    for (std::size_t i = 0; i < poses.size(); ++i)
      if (poses[i].translation().z() < poses[bottom].translation().z()) bottom = static_cast<int>(i);
    bottoms.insert(bottom);
  }
  EXPECT_EQ(bottoms.size(), 3u);
}

// Stacked by hand, not by a machine: every block its own few-millimetre shift and yaw.
TEST(Placement, TowerBlocksAreShiftedAndTurnedPerSeed) {
  const SceneSpec s = test::shippedScene("tower");
  const double o = s.placement.tower_offset_m;
  ASSERT_GT(o, 0.001);
  double widest_m = 0;
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    const auto poses = drawBlockPoses(s, seed);
    for (std::size_t i = 0; i < poses.size(); ++i)
      for (std::size_t k = 0; k < i; ++k) {
        const double d = (poses[i].translation() - poses[k].translation()).head<2>().norm();
        EXPECT_LE(d, 2 * std::sqrt(2.0) * o + 1e-12) << "seed " << seed;
        widest_m = std::max(widest_m, d);
        const double dyaw = std::abs(Eigen::AngleAxisd(poses[i].linear().transpose() * poses[k].linear()).angle());
        EXPECT_GT(dyaw, 1e-6) << "seed " << seed << ": blocks " << i << " and " << k << " share a yaw";
      }
  }
  EXPECT_GT(widest_m, o);  // not one axis
}

// The shifted tower still stands: after a second of physics every block is where it was drawn.
TEST(Placement, ShiftedTowersStandOnEverySeed) {
  const SceneSpec s = test::shippedScene("tower");
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    World world(s, seed);
    const auto drawn = drawBlockPoses(s, seed);
    world.stepFor(1.0);
    for (int i = 0; i < world.blockCount(); ++i)
      EXPECT_LT((world.blockPose(i).translation() - drawn[i].translation()).norm(), 0.002)
          << "seed " << seed << " block " << s.blocks[i].name;
  }
}

TEST(Scene, UnknownFieldsAreRejectedWithADidYouMean) {
  auto j = shippedJson();
  j["box"]["holes"][0]["clearence_m"] = 0.002;
  EXPECT_EQ(errorOf(j), "bad.json: box.holes[0].clearence_m: unknown field (did you mean 'clearance_m'?)");
  j = shippedJson();
  j["blocks"][2]["material"]["colour"] = {0.1, 0.2, 0.3};
  EXPECT_EQ(errorOf(j), "bad.json: blocks[2].material.colour: unknown field (did you mean 'color'?)");
  j = shippedJson();
  j["wrist_camera"]["fov_deg"] = 60;
  EXPECT_NE(errorOf(j).find("bad.json: wrist_camera.fov_deg: unknown field (known: width_px"), std::string::npos)
      << errorOf(j);
  j = shippedJson();
  j["placment"] = j["placement"];
  EXPECT_EQ(errorOf(j), "bad.json: placment: unknown field (did you mean 'placement'?)");
}

TEST(Scene, ABlockThatCannotPassItsHoleIsRejected) {
  auto j = shippedJson();
  j["box"]["holes"][0]["clearance_m"] = 0.0;  // square block 40 mm, hole 40 mm: no way through
  EXPECT_NE(errorOf(j).find("bad.json: blocks[0]: the square block (size_m 0.04) cannot pass through hole 'square'"),
            std::string::npos)
      << errorOf(j);
  j = shippedJson();
  j["blocks"][2]["size_m"] = 0.060;  // triangle 60 mm for a hole cut for 48 mm + 3 mm
  EXPECT_NE(errorOf(j).find("bad.json: blocks[2]: the triangle block"), std::string::npos) << errorOf(j);
  j = shippedJson();
  j["blocks"][0]["hole"] = "circle";  // a 40 mm square's diagonal is 57 mm: not through a 50 mm circle
  EXPECT_NE(errorOf(j).find("blocks[0]: the square block"), std::string::npos) << errorOf(j);
  j = shippedJson();
  j["blocks"][1]["hole"] = "square";  // a 44 mm circle passes a 46 mm square hole
  EXPECT_EQ(errorOf(j), "");
  j = shippedJson();
  j["box"]["holes"][0]["clearance_m"] = 0.0005;  // tight but possible
  EXPECT_EQ(errorOf(j), "");
}

TEST(Scene, AScenePathIsTakenAsAPath) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("servotree_scene_path_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string with_ext = (dir / "mine.json").string(), without_ext = (dir / "plain").string();
  std::ofstream(with_ext) << shippedJson().dump();
  std::ofstream(without_ext) << shippedJson().dump();
  EXPECT_EQ(resolveScenePath(with_ext), with_ext);
  EXPECT_EQ(resolveScenePath(without_ext), without_ext);
  EXPECT_EQ(resolveScenePath((dir / "mine").string()), with_ext);  // ".json" may be left off
  EXPECT_EQ(resolveScenePath("tower"), test::scenePath("tower"));
  try {
    resolveScenePath((dir / "missing").string());
    FAIL();
  } catch (const SceneError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what, (dir / "missing").string() + ": no such scene file (nor " + (dir / "missing").string() + ".json)");
  }
  try {
    resolveScenePath("shape_sortin");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("no scene 'shape_sortin': neither a shipped scene ("), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("shape_sorting"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(Scene, EpisodesStartAtTheHomePose) {
  const SceneSpec s = test::shippedScene("shape_sorting");
  ASSERT_TRUE(s.home.given);
  const World world(s, 0);
  const Eigen::Isometry3d T = world.T_base_tcp();
  EXPECT_LT((T.translation() - s.home.p_tcp_m).norm(), 1e-3);
  EXPECT_LT(std::abs(servotree::robot::yawOfGripperDown(T) - s.home.yaw_rad), 1e-3);
  EXPECT_GT(-T.linear()(2, 2), 0.999);  // gripper pointing down
}

TEST(Scene, AnUnreachableOrLowHomeIsASceneError) {
  auto j = shippedJson();
  j["home"]["p_tcp_m"] = {1.6, 0.0, 0.3};
  const SceneSpec far = parseScene(j.dump(), "far.json");
  try {
    World world(far, 0);
    FAIL() << "an unreachable home must be refused";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("far.json: home.p_tcp_m: the arm cannot reach"), std::string::npos) << e.what();
  }
  j["home"]["p_tcp_m"] = {0.5, 0.0, 0.01};
  EXPECT_EQ(errorOf(j), "bad.json: home.p_tcp_m: the TCP would start less than 5 cm above the table");
}
