// The robustness variations (issue 13): an appearance variation changes what the wrist camera
// sees and nothing else; an object variation is a real body in the world; every variation is
// drawn from the seed; bad input names what and where.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>

#include "servotree/sim/camera.hpp"
#include "servotree/sim/expert.hpp"
#include "servotree/sim/renderer.hpp"
#include "servotree/sim/variations.hpp"
#include "servotree/sim/world.hpp"
#include "sim_test_util.hpp"

using namespace servotree;
using namespace servotree::sim;

namespace {

constexpr std::uint64_t kSeed = 1003;

SceneSpec varied(const std::string& name, double strength = 1.0, const std::string& scene = "shape_sorting") {
  SceneSpec s = test::shippedScene(scene);
  VariationSpec v;
  v.name = name;
  v.strength = strength;
  overlayVariations(s, {v});
  return s;
}

// The wrist camera at the home pose after the blocks settled, as SimRobot renders it.
RenderedImages homeView(World& world) {
  world.stepFor(0.25);
  Renderer renderer(world);
  return renderer.render(world, wristView(world.scene().wrist_camera, world.T_base_tcp(), 256, 256));
}

bool same(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type()) return false;
  cv::Mat diff;
  cv::absdiff(a, b, diff);
  return cv::countNonZero(diff.reshape(1)) == 0;
}

// Share of pixels whose colour differs by more than 8 levels in some channel.
double changedShare(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat diff, channel_max;
  cv::absdiff(a, b, diff);
  cv::Mat channels[3];
  cv::split(diff, channels);
  channel_max = cv::max(cv::max(channels[0], channels[1]), channels[2]);
  return double(cv::countNonZero(channel_max > 8)) / double(a.total());
}

std::vector<double> settledState(const SceneSpec& scene, std::uint64_t seed) {
  World world(scene, seed);
  world.stepFor(1.0);
  return world.stateVector();
}

const std::vector<std::string> kAppearance = {"same_colour", "recolour",  "texture", "light",
                                              "depth_noise", "rgb_noise", "blur",    "mounting"};
const std::vector<std::string> kObjects = {"distractors", "occluder", "unseen_block"};

}  // namespace

TEST(Variations, EveryNameIsAppearanceOrObject) {
  EXPECT_EQ(variationNames().size(), kAppearance.size() + kObjects.size());
  for (const auto& n : kAppearance) EXPECT_TRUE(variationIsAppearance(n)) << n;
  for (const auto& n : kObjects) EXPECT_FALSE(variationIsAppearance(n)) << n;
}

TEST(Variations, AppearanceChangesTheFramesAndNotThePhysics) {
  const SceneSpec nominal = test::shippedScene("shape_sorting");
  World nominal_world(nominal, kSeed);
  const RenderedImages base = homeView(nominal_world);
  const std::vector<double> base_state = settledState(nominal, kSeed);
  for (const std::string& name : kAppearance) {
    SCOPED_TRACE(name);
    const SceneSpec scene = varied(name);
    World world(scene, kSeed);
    const RenderedImages view = homeView(world);
    if (name == "depth_noise") {
      EXPECT_FALSE(same(view.depth_m, base.depth_m));
      EXPECT_TRUE(same(view.rgb, base.rgb));
    } else {
      // Same colour changes only the blocks, a small part of the view.
      EXPECT_GT(changedShare(view.rgb, base.rgb), name == "same_colour" || name == "recolour" ? 0.005 : 0.05);
    }
    EXPECT_EQ(settledState(scene, kSeed), base_state) << "the bodies moved differently";
    EXPECT_EQ(world.propCount(), 0);
  }
}

TEST(Variations, StrengthZeroIsTheNominalScene) {
  World nominal_world(test::shippedScene("shape_sorting"), kSeed);
  const RenderedImages base = homeView(nominal_world);
  for (const std::string& name : variationNames()) {
    if (!variationHasStrength(name)) continue;
    SCOPED_TRACE(name);
    World world(varied(name, 0.0), kSeed);
    EXPECT_TRUE(same(homeView(world).rgb, base.rgb));
  }
}

TEST(Variations, AMountingErrorMovesTheImageButNotTheReportedCameraPose) {
  World nominal_world(test::shippedScene("shape_sorting"), kSeed);
  World world(varied("mounting", 1.0), kSeed);
  SimRobot nominal_robot(nominal_world), robot(world);
  const Eigen::Isometry3d T_error = world.scene().wrist_camera.T_camreported_cam;
  EXPECT_GT(T_error.translation().norm(), 0.0059);
  EXPECT_LT(T_error.translation().norm(), 0.0061);
  EXPECT_NEAR(Eigen::AngleAxisd(T_error.linear()).angle(), 2 * M_PI / 180, 1e-9);
  // The observation still says the nominal T_tcp_cam, as after a poor hand-eye calibration.
  EXPECT_TRUE(robot.observe().T_tcp_cam.isApprox(nominal_robot.observe().T_tcp_cam, 1e-12));
  EXPECT_FALSE(same(robot.renderWrist().depth_m, nominal_robot.renderWrist().depth_m));
}

TEST(Variations, DistractorsAreMovableBodiesThatFitNoHole) {
  for (double strength : {0.25, 0.5, 1.0}) {
    World world(varied("distractors", strength), kSeed);
    ASSERT_EQ(world.propCount(), static_cast<int>(std::ceil(4 * strength)));
    for (int i = 0; i < world.propCount(); ++i) {
      const PropSpec& p = world.scene().props[i];
      EXPECT_EQ(p.role, PropSpec::Role::kDistractor);
      EXPECT_GT(p.mass_kg, 0);
      for (const HoleSpec& hole : world.scene().box.holes) EXPECT_LT(bestFitGap(p.footprint, hole), 0) << p.name;
    }
  }
  // A block dropped on a distractor comes to rest on top of it: the distractor is a body.
  World world(varied("distractors", 1.0), kSeed);
  world.stepFor(0.5);
  for (int i = 0; i < world.propCount(); ++i) {
    const PropSpec& p = world.scene().props[i];
    const Eigen::Isometry3d T_prop = world.propPose(i);
    EXPECT_NEAR(T_prop.translation().z(), p.height_m / 2, 1e-3) << p.name << " rests on the table";
    Eigen::Isometry3d T_drop = Eigen::Isometry3d::Identity();
    T_drop.translation() = T_prop.translation() + Eigen::Vector3d(0, 0, p.height_m / 2 + 0.04);
    World fresh(varied("distractors", 1.0), kSeed);
    fresh.placeBlock(0, T_drop);
    fresh.stepFor(0.3);
    const double block_bottom = fresh.blockPose(0).translation().z() - world.scene().blocks[0].height_m / 2;
    EXPECT_NEAR(block_bottom, p.height_m, 0.004) << p.name;
  }
}

TEST(Variations, TheOccluderIsAFixedPostInTheHomeView) {
  for (std::uint64_t seed : {1000, 1001, 1002, 1003, 1004}) {
    SCOPED_TRACE(seed);
    World world(varied("occluder", 1.0), seed);
    ASSERT_EQ(world.propCount(), 1);
    const PropSpec& post = world.scene().props[0];
    EXPECT_EQ(post.role, PropSpec::Role::kOccluder);
    EXPECT_EQ(post.mass_kg, 0);
    EXPECT_NEAR(post.diameter_m, 0.03, 1e-12);
    const RenderedImages view = homeView(world);
    EXPECT_GT(cv::countNonZero(view.mask == kOccluderId), 100) << "the post is not in view";
    // A block dropped onto its top stays there: the post is a body, not a picture.
    World fresh(varied("occluder", 1.0), seed);
    Eigen::Isometry3d T_drop = Eigen::Isometry3d::Identity();
    T_drop.translation() = fresh.propPose(0).translation() + Eigen::Vector3d(0, 0, post.height_m / 2 + 0.025);
    fresh.placeBlock(1, T_drop);
    fresh.stepFor(0.3);
    EXPECT_GT(fresh.blockPose(1).translation().z(), post.height_m);
  }
}

TEST(Variations, AnOccluderWithinReachHidesPartOfABlockFromHome) {
  SceneSpec scene = test::shippedScene("shape_sorting");
  VariationSpec v;
  v.name = "occluder";
  v.within_reach = true;
  overlayVariations(scene, {v});
  for (std::uint64_t seed : {1000, 1001, 1002, 1003, 1004}) {
    SCOPED_TRACE(seed);
    World world(scene, seed);
    ASSERT_EQ(world.propCount(), 1);
    EXPECT_GT(world.scene().props[0].mass_kg, 0) << "movable: the hand may push it";
    const RenderedImages view = homeView(world);
    EXPECT_NEAR(world.propPose(0).translation().z(), world.scene().props[0].height_m / 2, 1e-3) << "it stands";
    World nominal(nominalScene(scene), seed);
    const RenderedImages base = homeView(nominal);
    int most_hidden = 0;
    for (int b = 0; b < world.blockCount(); ++b)
      most_hidden = std::max(most_hidden, cv::countNonZero(base.mask == kFirstBlockId + b) -
                                              cv::countNonZero(view.mask == kFirstBlockId + b));
    EXPECT_GT(most_hidden, 20);
  }
}

TEST(Variations, ObjectVariationsLeaveEveryBlockInsertableByTheExpert) {
  SimRobotOptions physics_only = test::noRender();
  for (const std::string& name : kObjects)
    for (std::uint64_t seed : {1000, 1001, 1002, 1004}) {
      const SceneSpec scene = varied(name, 1.0);
      for (const BlockSpec& b : scene.blocks) {
        World world(scene, seed);
        SimRobot robot(world, physics_only);
        const EpisodeResult r = Expert(robot, b.name).run();
        EXPECT_TRUE(r.success) << name << " seed " << seed << " " << b.name << ": " << r.failure;
      }
    }
}

TEST(Variations, TheUnseenBlockIsAHexagonThatPassesItsHole) {
  for (std::uint64_t seed : {1000, 1001, 1002, 1003, 1004, 1005}) {
    World world(varied("unseen_block"), seed);
    const SceneSpec& s = world.scene();
    int hexagons = 0;
    for (int b = 0; b < world.blockCount(); ++b) {
      if (s.blocks[b].shape != ShapeKind::kHexagon) continue;
      ++hexagons;
      const HoleSpec& hole = s.box.holes[s.holeIndex(s.blocks[b].hole)];
      // The scene loader's check: at least 0.2 mm to spare at the best yaw.
      EXPECT_GE(bestFitGap(shapeOutline(ShapeKind::kHexagon, s.blocks[b].size_m, 0.0), hole), 0.0002);
      // Let go above its hole at that yaw: it falls in.
      Eigen::Isometry3d T = world.holePose(s.holeIndex(s.blocks[b].hole));
      T.translation().z() += s.blocks[b].height_m / 2 + 0.01;
      world.placeBlock(b, T);
      world.stepFor(1.5);
      EXPECT_TRUE(world.blockStatus(b).inserted) << "seed " << seed << " block " << s.blocks[b].name;
    }
    EXPECT_EQ(hexagons, 1);
  }
}

TEST(Variations, EveryVariationIsReproducibleForItsSeedAndDrawnAnewForAnother) {
  for (const std::string& name : variationNames()) {
    SCOPED_TRACE(name);
    const SceneSpec scene = varied(name, 0.7);
    World a(scene, kSeed), b(scene, kSeed);
    const RenderedImages va = homeView(a), vb = homeView(b);
    EXPECT_TRUE(same(va.rgb, vb.rgb));
    EXPECT_TRUE(same(va.depth_m, vb.depth_m));
    EXPECT_EQ(a.stateVector(), b.stateVector());
    if (name == "blur") continue;  // nothing to draw: the same blur on every seed
    // What the variation drew differs between seeds: compare the variation's effect alone
    // (varied minus nominal), over a few seeds since a choice among three blocks may repeat.
    bool differs = false;
    auto effect = [&](std::uint64_t seed) {
      World w(scene, seed), n(nominalScene(scene), seed);
      const RenderedImages vw = homeView(w), vn = homeView(n);
      cv::Mat drgb, ddepth;
      cv::subtract(vw.rgb, vn.rgb, drgb, cv::noArray(), CV_16SC3);
      cv::subtract(vw.depth_m, vn.depth_m, ddepth);
      return std::make_pair(drgb, ddepth);
    };
    const auto first = effect(kSeed);
    for (std::uint64_t seed = kSeed + 1; seed < kSeed + 4 && !differs; ++seed) {
      const auto other = effect(seed);
      differs = !same(first.first, other.first) || !same(first.second, other.second);
    }
    EXPECT_TRUE(differs);
  }
}

TEST(Variations, BadOverlaysNameWhatIsWrong) {
  auto message = [](const std::string& text) {
    try {
      parseVariationOverlay(text);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_EQ(message("recolor:0.5"), "--vary 'recolor:0.5': unknown variation 'recolor' (did you mean 'recolour'?)");
  EXPECT_NE(message("wobble").find("known: same_colour recolour"), std::string::npos) << message("wobble");
  EXPECT_EQ(message("recolour:1.5"), "--vary 'recolour:1.5': the strength must be a number in [0, 1], got '1.5'");
  EXPECT_EQ(message("recolour:half"), "--vary 'recolour:half': the strength must be a number in [0, 1], got 'half'");
  EXPECT_NE(message("same_colour:0.3").find("same_colour has no strength"), std::string::npos);
  EXPECT_EQ(parseVariationOverlay("light:0.25").strength, 0.25);
  EXPECT_EQ(parseVariationOverlay("light").strength, 1.0);
}

TEST(Variations, BadSceneFieldsNameTheFileAndTheField) {
  const std::string base = R"({"base": "shape_sorting", "variations": )";
  auto message = [&](const std::string& variations) {
    try {
      parseScene(base + variations + "}", "x.json");
    } catch (const SceneError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_EQ(message(R"({"recolur": {}})"), "x.json: variations.recolur: unknown variation (did you mean 'recolour'?)");
  EXPECT_EQ(message(R"({"recolour": {"strenght": 0.5}})"),
            "x.json: variations.recolour.strenght: unknown field (did you mean 'strength'?)");
  EXPECT_EQ(message(R"({"light": {"strength": 2}})"),
            "x.json: variations.light.strength: expected a number in [0, 1], got 2");
  EXPECT_EQ(message(R"({"depth_noise": {"strength": 0.5}})"),
            "x.json: variations.depth_noise.strength: depth_noise has no strength");
  EXPECT_EQ(message(R"({"occluder": {"within_reach": 1}})"),
            "x.json: variations.occluder.within_reach: expected true or false, got 1");
  EXPECT_EQ(message(R"({"occluder": {"block": "star"}})"),
            "x.json: variations.occluder.block: no block named 'star' (blocks: square, circle, triangle)");
  EXPECT_EQ(message(R"({"light": {}})"), "(accepted)");
  const SceneSpec s = parseScene(base + R"({"light": {"strength": 0.5}, "same_colour": {"block": "circle"}})" + "}", "x.json");
  ASSERT_EQ(s.variations.size(), 2u);
  EXPECT_EQ(s.name, "shape_sorting");
  EXPECT_EQ(s.variations[1].block, "circle");
}
