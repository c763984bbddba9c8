#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <fstream>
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
  j["box"]["holes"][2]["shape"] = "hexagon";
  EXPECT_NE(errorOf(j).find("bad.json: box.holes[2].shape: unknown shape 'hexagon'"), std::string::npos);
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
    EXPECT_NEAR((poses[0].translation() - poses[1].translation()).head<2>().norm(), 0.0, 1e-12);
  }
  EXPECT_EQ(bottoms.size(), 3u);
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
