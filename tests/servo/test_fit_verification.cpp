// Fit verification (fit_verification.hpp) and the robust selection distance on the synthetic
// scene: a recoloured or relit view of the demo's block is accepted (and the servo converges on
// it), while another surface is refused: the bare table where the block lay, a block of the same
// colour and print in another shape, and a block of the same shape and colour with another print.
#include <gtest/gtest.h>

#include "servotree/servo/fit_verification.hpp"
#include "servotree/servo/ranking.hpp"
#include "servotree/servo/servo_controller.hpp"
#include "support/pose_error.hpp"
#include "support/servo_world.hpp"
#include "support/temp_dir.hpp"

namespace servotree::servo {
namespace {

using namespace testing;

TEST(ServoColourMap, AConsistentPerChannelChangeLeavesNoResidual) {
  Eigen::Matrix3Xf demo(3, 50), shifted(3, 50), unrelated(3, 50);
  cv::RNG rng(3);
  for (int i = 0; i < 50; ++i) {
    const float shade = static_cast<float>(rng.uniform(0.5, 1.0));
    demo.col(i) << 230 * shade, 200 * shade, 40 * shade;
    shifted.col(i) << 40 * shade + 5, 90 * shade, 230 * shade - 10;  // a hue turn of the same print
    unrelated.col(i) << static_cast<float>(rng.uniform(60, 200)), static_cast<float>(rng.uniform(60, 200)),
        static_cast<float>(rng.uniform(60, 200));
  }
  const std::optional<ColourMapResult> same = fitColourMap(demo, shifted);
  ASSERT_TRUE(same);
  EXPECT_GT(same->raw_error, 150.0);
  EXPECT_LT(same->mapped_error, 1.0);
  const std::optional<ColourMapResult> other = fitColourMap(demo, unrelated);
  ASSERT_TRUE(other);
  EXPECT_GT(other->mapped_error, 40.0);
  EXPECT_FALSE(fitColourMap(demo.leftCols(5), shifted.leftCols(5)));
}

class ServoFitVerification : public ::testing::Test {
 protected:
  void SetUp() override {
    world_.scene = blockScene(true, false);
    demo_pose_ = gripperDown(0.0, 0.0, 0.28, 0.2);
    demo_ = demoFromView(world_.renderAt(demo_pose_), 1, "yellow", world_.T_tcp_cam, demo_pose_);
    flow_ = makeOpticalFlow("dis:preset=medium");
  }

  // The servo from a displaced start, until Converged or Failed (at most 40 steps).
  ServoStep servoFrom(const Eigen::Isometry3d& start, Observation (*change)(Observation) = nullptr) {
    world_.T_base_tcp = start;
    KeyframeServo servo(DemoKeyframe::fromDemo(demo_, 0), 0.25, *flow_);
    ServoStep s;
    for (int i = 0; i < 40 && s.status != ServoStatus::Converged && s.status != ServoStatus::Failed; ++i) {
      s = servo.step(change ? change(world_.observe()) : world_.observe());
      if (s.T_base_tcp_goal) world_.T_base_tcp = *s.T_base_tcp_goal;
    }
    return s;
  }

  // One match at the demo's own pose, and the verdict on it.
  FitVerification verifyAtDemoPose() {
    world_.T_base_tcp = demo_pose_;
    const Observation live = world_.observe();
    const DemoKeyframe target = DemoKeyframe::fromDemo(demo_, 0);
    MatchParams params = ServoParams().match;
    params.locate_when_lost = false;  // the surface the flow finds where the block was, as it is
    const FrameMatch m = matchFrame(target, live, *flow_, params);
    return verifyFit(target, live, m);
  }

  ServoWorld world_;
  Eigen::Isometry3d demo_pose_;
  Demonstration demo_;
  std::unique_ptr<OpticalFlow> flow_;
};

// The live camera under a dimmer, bluer light than the demo's: every colour is scaled per channel.
Observation underOtherLight(Observation live) {
  cv::Mat dim;
  cv::multiply(live.rgb, cv::Scalar(0.45, 0.55, 0.8), dim, 1.0, CV_8UC3);
  live.rgb = dim;
  return live;
}

TEST_F(ServoFitVerification, TheDemosOwnViewIsAccepted) {
  const FitVerification v = verifyAtDemoPose();
  EXPECT_TRUE(v.accepted()) << v.problem;
  ASSERT_TRUE(v.shape);
  EXPECT_GT(v.shape->inside, 0.9);
  EXPECT_GT(v.shape->ring, 0.9);
  ASSERT_TRUE(v.zncc);
  EXPECT_GT(*v.zncc, 0.8);
}

// The same block and print painted sky blue. Its grey level stays near the yellow's: the flow
// works on grey, and on this small synthetic view a block turned from lighter to darker than the
// table loses the flow at its outline (the simulation's recolour keeps each block's value).
constexpr double kSkyBlue[3] = {110, 215, 250};

TEST_F(ServoFitVerification, ARecolouredBlockIsAcceptedAndServoedTo) {
  world_.scene.boxes[0].colour = {kSkyBlue[0], kSkyBlue[1], kSkyBlue[2]};
  const FitVerification v = verifyAtDemoPose();
  EXPECT_TRUE(v.accepted()) << v.problem;
  ASSERT_TRUE(v.colour);
  EXPECT_GT(v.colour->raw_error, 80.0);  // what the former colour check refused
  const ServoStep s = servoFrom(gripperDown(0.015, -0.01, 0.29, 0.2 + 8 * kDeg));
  ASSERT_EQ(s.status, ServoStatus::Converged) << s.reason;
  EXPECT_LT(translationError_m(world_.T_base_tcp, demo_pose_), 2e-3);
}

TEST_F(ServoFitVerification, ARelitBlockIsServoedToWithoutColourBalance) {
  const ServoStep s = servoFrom(gripperDown(0.015, -0.01, 0.29, 0.2 + 8 * kDeg), underOtherLight);
  ASSERT_EQ(s.status, ServoStatus::Converged) << s.reason;
  EXPECT_LT(translationError_m(world_.T_base_tcp, demo_pose_), 2e-3);
}

TEST_F(ServoFitVerification, TheBareTableWhereTheBlockLayIsRefused) {
  world_.scene = blockScene(false, false);
  const FitVerification v = verifyAtDemoPose();
  EXPECT_FALSE(v.accepted());
}

TEST_F(ServoFitVerification, TheBareTableIsRefusedByItsShapeAlone) {
  // Even were its texture to pass, the table around where the block lay is a block's height
  // from where the fit puts it.
  world_.T_base_tcp = demo_pose_;
  const Observation with_block = world_.observe();
  world_.scene = blockScene(false, false);
  const Observation live = world_.observe();
  const DemoKeyframe target = DemoKeyframe::fromDemo(demo_, 0);
  // The fit of the block's top onto the table: straight down by the block's height.
  const Eigen::Isometry3d A(Eigen::Translation3d(0.0, 0.0, 0.03));
  const std::optional<ShapeAgreement> table = shapeAgreement(target, live, A);
  ASSERT_TRUE(table);
  EXPECT_LT(table->ring, 0.3);
  const std::optional<ShapeAgreement> block = shapeAgreement(target, with_block, Eigen::Isometry3d::Identity());
  ASSERT_TRUE(block);
  EXPECT_GT(block->score(), 0.9);
}

TEST_F(ServoFitVerification, ABlockStandingOnAnotherHigherThanTheDemosAgreesAroundItsOutline) {
  // A tower: the demo's block stood on the table, the live one stands on a narrower block, 4 cm
  // higher (a square on a smaller block). Around its outline the scene falls away as in the demo,
  // but to the table 4 cm further down than the demo's: with the surroundings judged by their
  // depth alone the ring would refuse the right fit.
  world_.scene.boxes[0].T_world_box.translation().z() += 0.04;
  Box pedestal;
  pedestal.T_world_box = Eigen::Translation3d(0.01, -0.005, 0.02) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ());
  pedestal.half_extent_m = {0.01, 0.01, 0.02};
  pedestal.colour = {120, 120, 130};
  pedestal.id = 3;
  world_.scene.boxes.push_back(pedestal);
  world_.T_base_tcp = demo_pose_;
  const Observation live = world_.observe();
  const DemoKeyframe target = DemoKeyframe::fromDemo(demo_, 0);
  const Eigen::Isometry3d A(Eigen::Translation3d(0.0, 0.0, -0.04));  // the fit: 4 cm up (TCP z points down)
  const std::optional<ShapeAgreement> tower = shapeAgreement(target, live, A);
  ASSERT_TRUE(tower);
  EXPECT_GT(tower->inside, 0.9);
  EXPECT_GT(tower->ring, 0.8);
  ShapeParams by_depth_alone;
  by_depth_alone.surroundings_drop_m = 0.0;
  const std::optional<ShapeAgreement> strict = shapeAgreement(target, live, A, by_depth_alone);
  ASSERT_TRUE(strict);
  EXPECT_LT(strict->ring, 0.3);
}

TEST_F(ServoFitVerification, ASameColourSamePrintBlockOfAnotherShapeIsRefused) {
  // A block half as wide where the demo's lay, in its colour and with its print (the same box
  // id): only the shape tells them apart. At 256x256, so the mask's erosion and the one-pixel
  // tolerance of the depth comparison leave the difference visible.
  world_.intrinsics = defaultIntrinsics(256, 256);
  demo_ = demoFromView(world_.renderAt(demo_pose_), 1, "yellow", world_.T_tcp_cam, demo_pose_);
  const FitVerification own = verifyAtDemoPose();
  EXPECT_TRUE(own.accepted()) << own.problem;
  world_.scene.boxes[0].half_extent_m = {0.01, 0.01, 0.015};
  const FitVerification v = verifyAtDemoPose();
  EXPECT_FALSE(v.accepted()) << (v.shape ? v.shape->inside : -1) << " " << (v.shape ? v.shape->ring : -1);
  EXPECT_NE(v.problem.find("shape"), std::string::npos) << v.problem;
}

TEST_F(ServoFitVerification, ABarOfTheSameColourAndPrintScoresAFarWorseRobustDistance) {
  // A bar over half of the block's place: too much of it agrees for the servo's shape test
  // (which only refuses what is clearly not the object), but selection ranks it far behind.
  world_.T_base_tcp = demo_pose_;
  const DemoKeyframe target = DemoKeyframe::fromDemo(demo_, 0);
  MatchParams params = SelectionParams().match;
  params.locate_when_lost = false;
  const Observation own_view = world_.observe();
  const RobustDistance own = robustDistance(target, own_view, matchFrame(target, own_view, *flow_, params));
  world_.scene.boxes[0].half_extent_m = {0.032, 0.011, 0.015};
  const Observation bar_view = world_.observe();
  const RobustDistance bar = robustDistance(target, bar_view, matchFrame(target, bar_view, *flow_, params));
  ASSERT_TRUE(own.value.finite() && bar.value.finite());
  EXPECT_GT(bar.value.value, own.value.value + 20.0) << own.summary() << " / " << bar.summary();
}

TEST_F(ServoFitVerification, TheTablesPrintDoesNotCorrelateWithTheBlocks) {
  // The texture test alone, at the demo's own pose (no flow): the block's print against itself,
  // relit and recoloured, and against the table's print where the block lay.
  world_.T_base_tcp = demo_pose_;
  const DemoKeyframe target = DemoKeyframe::fromDemo(demo_, 0);
  const cv::Mat still(target.mask.size(), CV_32FC2, cv::Scalar(0, 0));
  const std::optional<double> own = textureCorrelation(target.view.rgb, world_.observe().rgb, still, target.mask);
  const std::optional<double> relit = textureCorrelation(target.view.rgb, underOtherLight(world_.observe()).rgb, still, target.mask);
  world_.scene.boxes[0].colour = {40, 90, 230};  // any recolour: no flow involved here
  const std::optional<double> blue = textureCorrelation(target.view.rgb, world_.observe().rgb, still, target.mask);
  world_.scene = blockScene(false, false);
  const std::optional<double> table = textureCorrelation(target.view.rgb, world_.observe().rgb, still, target.mask);
  ASSERT_TRUE(own && relit && blue && table);
  EXPECT_GT(*own, 0.99);
  EXPECT_GT(*relit, 0.95);
  EXPECT_GT(*blue, 0.95);
  EXPECT_LT(*table, 0.2);
}

// Selection: two demos (the yellow block, the blue one); live, only the yellow block, painted
// sky blue, nearer the blue block's colour than its own. The robust distance still prefers the yellow block's demo, and the
// other demo, whose flow lands on bare table, scores far worse.
TEST_F(ServoFitVerification, TheRobustDistanceSelectsARecolouredBlocksOwnDemo) {
  TempDir dir("fit-verification");
  world_.scene = blockScene(true, true);
  const Eigen::Isometry3d home = gripperDown(-0.03, 0.03, 0.34, 0.0);
  const RenderedView view = world_.renderAt(home);
  saveDemonstration(demoFromView(view, 1, "yellow", world_.T_tcp_cam, home), dir.path() / "yellow");
  saveDemonstration(demoFromView(view, 2, "blue", world_.T_tcp_cam, home), dir.path() / "blue");
  const DemoSet set = DemoSet::load(dir.path());
  world_.scene = blockScene(true, false);
  world_.scene.boxes[0].colour = {kSkyBlue[0], kSkyBlue[1], kSkyBlue[2]};
  world_.T_base_tcp = home;
  SelectionParams params;
  params.distance = DistanceKind::Robust;
  const Ranking r = rankDemonstrations(world_.observe(), set, *flow_, params);
  ASSERT_TRUE(r.best);
  EXPECT_EQ(r.candidates[*r.best].name, "yellow") << r.candidates[0].note << " / " << r.candidates[1].note;
  const double yellow = r.candidates[*r.best].score;
  const double blue = r.candidates[1 - *r.best].score;
  EXPECT_GT(blue, yellow + 30.0) << r.candidates[0].note << " / " << r.candidates[1].note;
}

}  // namespace
}  // namespace servotree::servo
