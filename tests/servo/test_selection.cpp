// Demo-selection distances and ranking on rendered scenes: the demo of the block that is in
// view ranks above the demo of a block that is not, for every distance.
#include <random>

#include <gtest/gtest.h>

#include "servotree/servo/flow_image.hpp"
#include "servotree/servo/mlp_training.hpp"
#include "servotree/servo/ranking.hpp"
#include "servotree/servo/selection_distances.hpp"
#include "support/servo_world.hpp"

namespace servotree::servo {
namespace {

using namespace testing;

class ServoSelection : public ::testing::Test {
 protected:
  ServoSelection() {
    // Demo of the yellow block, recorded in a scene with only the yellow block.
    ServoWorld yellow_world;
    yellow_world.scene = blockScene(true, false);
    const Eigen::Isometry3d yellow_pose = gripperDown(0.0, 0.0, 0.28, 0.2);
    yellow_ = demoFromView(yellow_world.renderAt(yellow_pose), 1, "yellow", yellow_world.T_tcp_cam, yellow_pose);
    // Demo of the blue block, recorded in a scene with only the blue block.
    ServoWorld blue_world;
    blue_world.scene = blockScene(false, true);
    blue_world.scene.texture_phase = 0.5;
    const Eigen::Isometry3d blue_pose = gripperDown(-0.08, 0.06, 0.28, -0.4);
    blue_ = demoFromView(blue_world.renderAt(blue_pose), 2, "blue", blue_world.T_tcp_cam, blue_pose);
    // Live: only the yellow block, seen from near (not at) the yellow demo's pose.
    live_world_.scene = blockScene(true, false);
    live_world_.T_base_tcp = gripperDown(0.008, -0.006, 0.285, 0.25);
    flow_ = makeOpticalFlow("dis");
  }

  Ranking rank(DistanceKind kind, const Mlp* mlp = nullptr) {
    SelectionParams p;
    p.distance = kind;
    p.mlp = mlp;
    return rankDemonstrations(live_world_.observe(), DemoSet::fromDemonstrations({blue_, yellow_}), *flow_, p);
  }

  Demonstration yellow_, blue_;
  ServoWorld live_world_;
  std::unique_ptr<OpticalFlow> flow_;
};

TEST_F(ServoSelection, EveryImageDistanceRanksTheVisibleBlockFirst) {
  for (DistanceKind kind : {DistanceKind::PointQuality, DistanceKind::ColourQuality, DistanceKind::Reprojection}) {
    SCOPED_TRACE(toString(kind));
    const Ranking r = rank(kind);
    ASSERT_EQ(r.candidates.size(), 2u);
    ASSERT_TRUE(r.best);
    EXPECT_EQ(r.candidates[*r.best].name, "yellow");
    EXPECT_LT(r.candidates[1].score, r.candidates[0].score);
    EXPECT_EQ(r.order(), (std::vector<std::size_t>{1, 0}));
    // Diagnostics are kept for reports.
    ASSERT_TRUE(r.candidates[1].match);
    EXPECT_EQ(r.candidates[1].match->flow.type(), CV_32FC2);
  }
}

TEST_F(ServoSelection, DistancesOfTheMatchingDemoAreSmall) {
  const Ranking r = rank(DistanceKind::PointQuality);
  const CandidateScore& yellow = r.candidates[1];
  EXPECT_LT(yellow.point_quality.value, 0.002);
  EXPECT_GT(yellow.point_quality.support, 100u);
  EXPECT_LT(yellow.colour_quality.value, 20.0);
  ASSERT_TRUE(yellow.match->fit);
  EXPECT_GT(yellow.match->fit.fit->inlier_ratio, 0.8);
}

TEST_F(ServoSelection, ReprojectionOfAViewToItselfIsZeroAndGrowsWithMisalignment) {
  live_world_.T_base_tcp = yellow_.frames[0].T_base_tcp;
  const Observation self = live_world_.observe();
  const DemoKeyframe demo = DemoKeyframe::fromDemo(yellow_, 0);
  const cv::Mat zero(self.rgb.size(), CV_32FC2, cv::Scalar(0, 0));
  cv::Mat warped;
  const DistanceValue d0 = reprojectionDistance(demo, self, zero, &warped);
  EXPECT_LT(d0.value, 1e-9);
  EXPECT_EQ(cv::norm(warped, demo.view.rgb, cv::NORM_INF), 0.0);
  // Without flow to compensate, the error grows with the camera's offset.
  double previous = d0.value;
  for (double offset_m : {0.002, 0.005, 0.01, 0.02}) {
    live_world_.T_base_tcp = yellow_.frames[0].T_base_tcp * Eigen::Translation3d(offset_m, 0.0, 0.0);
    const double d = reprojectionDistance(demo, live_world_.observe(), zero).value;
    EXPECT_GT(d, previous) << offset_m;
    previous = d;
  }
  // With the real flow, a misaligned view still reprojects well (the flow explains it).
  live_world_.T_base_tcp = yellow_.frames[0].T_base_tcp * Eigen::Translation3d(0.01, 0.0, 0.0);
  const Observation moved = live_world_.observe();
  const cv::Mat flow = flow_->compute(demo.gray, flowInputGray(moved.rgb));
  EXPECT_LT(reprojectionDistance(demo, moved, flow).value, 0.5 * reprojectionDistance(demo, moved, zero).value);
}

TEST_F(ServoSelection, RandomDistanceIsSeeded) {
  SelectionParams p;
  p.distance = DistanceKind::Random;
  const DemoSet set = DemoSet::fromDemonstrations({blue_, yellow_, blue_});
  p.random_seed = 5;
  const Ranking a = rankDemonstrations(live_world_.observe(), set, *flow_, p);
  const Ranking b = rankDemonstrations(live_world_.observe(), set, *flow_, p);
  p.random_seed = 6;
  const Ranking c = rankDemonstrations(live_world_.observe(), set, *flow_, p);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(a.candidates[i].score, b.candidates[i].score);
    EXPECT_GE(a.candidates[i].score, 0.0);
    EXPECT_LT(a.candidates[i].score, 1.0);
  }
  EXPECT_NE(a.candidates[0].score, c.candidates[0].score);
}

TEST_F(ServoSelection, LearnedDistanceRanksTheVisibleBlockFirst) {
  // A network taught that small point/colour/reprojection distances mean success.
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> pq(0.0, 0.005), cq(0.0, 150.0), rp(0.0, 150.0);
  TrainingSet data;
  data.feature_names = {kLearnedInputNames[0], kLearnedInputNames[1], kLearnedInputNames[2]};
  data.features.resize(3, 600);
  data.success.resize(600);
  for (int i = 0; i < 600; ++i) {
    data.features.col(i) = Eigen::Vector3d(pq(rng), cq(rng), rp(rng));
    data.success[i] = data.features(0, i) < 0.0025 && data.features(1, i) < 60.0 ? 1.0 : 0.0;
  }
  TrainParams tp;
  tp.learning_rate = 3e-3;
  tp.iterations = 300;
  const Mlp mlp = trainMlp(data, tp);
  const Ranking r = rank(DistanceKind::Learned, &mlp);
  ASSERT_TRUE(r.best);
  EXPECT_EQ(r.candidates[*r.best].name, "yellow");
  EXPECT_LT(r.candidates[1].score, 0.5);
  EXPECT_GT(r.candidates[0].score, 0.5);
  EXPECT_THROW(rank(DistanceKind::Learned, nullptr), std::invalid_argument);
}

TEST_F(ServoSelection, NoFitGivesInfiniteScoreWithAReason) {
  Observation live = live_world_.observe();
  live.depth_m.setTo(0.0f);
  SelectionParams p;
  p.distance = DistanceKind::PointQuality;
  const Ranking r = rankDemonstrations(live, DemoSet::fromDemonstrations({yellow_}), *flow_, p);
  EXPECT_FALSE(r.best);
  EXPECT_FALSE(r.candidates[0].point_quality.finite());
  EXPECT_NE(r.candidates[0].note.find("too few points"), std::string::npos) << r.candidates[0].note;
  const Eigen::Vector3d x = learnedInputs(r.candidates[0].point_quality, r.candidates[0].colour_quality, r.candidates[0].reprojection);
  EXPECT_DOUBLE_EQ(x[0], 0.005);
}

TEST(ServoSelectionNames, DistanceNamesParse) {
  EXPECT_EQ(parseDistanceKind("color_quality"), DistanceKind::ColourQuality);
  EXPECT_EQ(parseDistanceKind("learned"), DistanceKind::Learned);
  EXPECT_THROW(parseDistanceKind("nearest"), std::invalid_argument);
}

}  // namespace
}  // namespace servotree::servo
