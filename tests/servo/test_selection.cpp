// Demo-selection distances and ranking on rendered scenes: the demo of the block that is in
// view ranks above the demo of a block that is not, for every distance; candidate filters,
// part frames read on demand, the seeded random draw and the learned network's input check.
#include <map>
#include <random>

#include <gtest/gtest.h>

#include "servotree/servo/flow_image.hpp"
#include "servotree/servo/mlp_training.hpp"
#include "servotree/servo/ranking.hpp"
#include "servotree/servo/selection_distances.hpp"
#include "support/grasp_demo.hpp"
#include "support/servo_world.hpp"
#include "support/temp_dir.hpp"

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

  Ranking rank(DistanceKind kind, const Mlp* mlp = nullptr, const CandidateFilter& filter = {}) {
    SelectionParams p;
    p.distance = kind;
    p.mlp = mlp;
    p.filter = filter;
    return rankDemonstrations(live_world_.observe(), DemoSet::fromDemonstrations({blue_, yellow_}), *flow_, p);
  }

  // The invalid_argument message of ranking {blue, yellow} with `filter`, or "" if none is thrown.
  std::string filterError(const CandidateFilter& filter) {
    try {
      rank(DistanceKind::Reprojection, nullptr, filter);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  }

  std::string learnedError(const Mlp& mlp) {
    try {
      rank(DistanceKind::Learned, &mlp);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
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

TEST_F(ServoSelection, BalancedColoursRankAsUnderTheDemosLight) {
  // The live camera under a dimmer, bluer light: every colour scaled per channel.
  Observation live = live_world_.observe();
  cv::multiply(live.rgb, cv::Scalar(0.45, 0.55, 0.8), live.rgb, 1.0, CV_8UC3);
  const DemoSet demos = DemoSet::fromDemonstrations({blue_, yellow_});
  for (DistanceKind kind : {DistanceKind::PointQuality, DistanceKind::ColourQuality, DistanceKind::Reprojection}) {
    SCOPED_TRACE(toString(kind));
    SelectionParams p;
    p.distance = kind;
    const Ranking plain = rankDemonstrations(live, demos, *flow_, p);
    p.match.balance_colours = true;
    const Ranking balanced = rankDemonstrations(live, demos, *flow_, p);
    ASSERT_TRUE(balanced.best);
    EXPECT_EQ(balanced.candidates[*balanced.best].name, "yellow");
    if (kind == DistanceKind::ColourQuality) {
      // The yellow block's colours differ from its demo's only by the light, which the balance undoes.
      EXPECT_LT(balanced.candidates[1].colour_quality.value, 20.0);
      EXPECT_GT(plain.candidates[1].colour_quality.value, 2 * balanced.candidates[1].colour_quality.value);
    }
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

TEST_F(ServoSelection, ObjectFilterRanksOnlyThatObjectsDemos) {
  CandidateFilter only_blue;
  only_blue.objects = {"object_2"};
  const Ranking r = rank(DistanceKind::Reprojection, nullptr, only_blue);
  ASSERT_EQ(r.candidates.size(), 1u);
  EXPECT_EQ(r.candidates[0].name, "blue");
  EXPECT_EQ(r.candidates[0].index, 0u);
  // The only candidate is the pick even though it matches the live view badly.
  EXPECT_EQ(r.best, std::optional<std::size_t>(0));

  CandidateFilter both;
  both.objects = {"object_1", "object_2"};
  EXPECT_EQ(rank(DistanceKind::Reprojection, nullptr, both).candidates.size(), 2u);
}

TEST_F(ServoSelection, NameFilterKeepsSetIndicesAndBestIsAPositionInCandidates) {
  CandidateFilter only_yellow;
  only_yellow.names = {"yellow"};
  const Ranking r = rank(DistanceKind::PointQuality, nullptr, only_yellow);
  ASSERT_EQ(r.candidates.size(), 1u);
  EXPECT_EQ(r.candidates[0].index, 1u);  // yellow is the second demo of the set
  EXPECT_EQ(r.candidates[0].frame, 0u);
  EXPECT_EQ(r.best, std::optional<std::size_t>(0));
  EXPECT_EQ(r.order(), (std::vector<std::size_t>{0}));
}

TEST_F(ServoSelection, UnknownFilterValuesListWhatTheSetHolds) {
  CandidateFilter object;
  object.objects = {"object_9"};
  std::string e = filterError(object);
  EXPECT_NE(e.find("no demo has object 'object_9'"), std::string::npos) << e;
  EXPECT_NE(e.find("asked for objects [object_9]"), std::string::npos) << e;
  EXPECT_NE(e.find("objects [object_2, object_1]"), std::string::npos) << e;
  EXPECT_NE(e.find("parts [grasp]"), std::string::npos) << e;

  CandidateFilter part;
  part.part = "insert";
  e = filterError(part);
  EXPECT_NE(e.find("no demo has part 'insert'"), std::string::npos) << e;
  EXPECT_NE(e.find("parts [grasp]"), std::string::npos) << e;

  CandidateFilter name;
  name.names = {"yellow", "red"};
  e = filterError(name);
  EXPECT_NE(e.find("no demo has name 'red'"), std::string::npos) << e;
  EXPECT_EQ(e.find("'yellow'"), std::string::npos) << e;
  EXPECT_NE(e.find("named [blue, yellow]"), std::string::npos) << e;
}

TEST_F(ServoSelection, FilterThatKeepsNoDemoSaysWhatWasAsked) {
  CandidateFilter filter;
  filter.objects = {"object_1"};
  filter.names = {"blue"};
  const std::string e = filterError(filter);
  EXPECT_NE(e.find("no demo passes the whole filter"), std::string::npos) << e;
  EXPECT_NE(e.find("asked for objects [object_1], names [blue]"), std::string::npos) << e;
  EXPECT_NE(e.find("2 demos with objects [object_2, object_1] and parts [grasp]"), std::string::npos) << e;

  EXPECT_THROW(rankDemonstrations(live_world_.observe(), DemoSet::fromDemonstrations({}), *flow_, SelectionParams()),
               std::invalid_argument);
}

TEST_F(ServoSelection, PartFilterComparesThePartsFirstFrameReadOnDemand) {
  // On disk: the yellow grasp demo (parts grasp 0-5, lift 6-8) and the one-frame blue demo.
  ServoWorld world;
  world.scene = blockScene(true, false);
  const Demonstration grasp = makeGraspDemo(world);
  testing::TempDir temp("selection-parts");
  saveDemonstration(grasp, temp.path() / "a_grasp_yellow");
  saveDemonstration(blue_, temp.path() / "b_blue");
  const DemoSet set = DemoSet::load(temp.path());
  EXPECT_EQ(set.parts(), (std::vector<std::string>{"grasp", "lift"}));
  EXPECT_EQ(set.partStart(0, "lift"), std::optional<std::size_t>(6));
  EXPECT_EQ(set.partStart(1, "lift"), std::nullopt);

  live_world_.T_base_tcp = grasp.frames[6].T_base_tcp;
  SelectionParams p;
  p.filter.part = "lift";
  const Ranking lift = rankDemonstrations(live_world_.observe(), set, *flow_, p);
  ASSERT_EQ(lift.candidates.size(), 1u);
  EXPECT_EQ(lift.candidates[0].name, "a_grasp_yellow");
  EXPECT_EQ(lift.candidates[0].frame, 6u);
  // The live view is where frame 6 was recorded, so it reprojects better than frame 0 does.
  p.filter.part = "grasp";
  const Ranking first = rankDemonstrations(live_world_.observe(), set, *flow_, p);
  ASSERT_EQ(first.candidates.size(), 2u);
  EXPECT_EQ(first.candidates[0].frame, 0u);
  EXPECT_LT(lift.candidates[0].score, 0.5 * first.candidates[0].score);

  // Frame 6 came from the folder, is kept for the next call, and the entry still holds frame 0 only.
  const DemoKeyframe a = set.target(0, 6);
  const DemoKeyframe b = set.target(0, 6);
  EXPECT_EQ(a.view.rgb.data, b.view.rgb.data);
  EXPECT_EQ(cv::norm(a.view.rgb, grasp.frames[6].rgb, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(a.mask, grasp.frames[6].mask, cv::NORM_INF), 0.0);
  EXPECT_TRUE(set[0].demo.frames[6].rgb.empty());
  EXPECT_EQ(set.target(0, 0).gray.data, set[0].first_gray.data);
  EXPECT_THROW(set.target(0, 9), std::out_of_range);

  // A set built in memory gives the same frame from its copy.
  const DemoSet memory = DemoSet::fromDemonstrations({grasp});
  EXPECT_EQ(cv::norm(memory.target(0, 6).view.rgb, grasp.frames[6].rgb, cv::NORM_INF), 0.0);
}

TEST_F(ServoSelection, RandomDrawIsUniformOverCandidatesAndRepeatable) {
  Demonstration a = blue_, b = yellow_, c = blue_;
  a.name = "a";
  b.name = "b";
  c.name = "c";
  const DemoSet set = DemoSet::fromDemonstrations({a, b, c});
  const Observation live = live_world_.observe();
  SelectionParams p;
  p.distance = DistanceKind::Random;
  const auto pick = [&](std::uint64_t draw) {
    p.random_draw = draw;
    const Ranking r = rankDemonstrations(live, set, *flow_, p);
    return r.candidates.at(r.best.value()).index;
  };
  std::map<std::size_t, int> count;
  std::vector<std::size_t> picks;
  for (std::uint64_t draw = 0; draw < 200; ++draw) {
    picks.push_back(pick(draw));
    ++count[picks.back()];
  }
  for (std::size_t i = 0; i < 3; ++i) EXPECT_GE(count[i], 40) << "demo " << i;
  for (std::uint64_t draw = 0; draw < 200; ++draw) EXPECT_EQ(pick(draw), picks[draw]) << draw;

  // Filtered out demos are never picked, and a demo's score does not depend on the others.
  p.random_draw = 7;
  const Ranking all = rankDemonstrations(live, set, *flow_, p);
  p.filter.names = {"a", "c"};
  for (std::uint64_t draw = 0; draw < 20; ++draw) EXPECT_NE(pick(draw), 1u) << draw;
  p.random_draw = 7;
  const Ranking ac = rankDemonstrations(live, set, *flow_, p);
  ASSERT_EQ(ac.candidates.size(), 2u);
  EXPECT_EQ(ac.candidates[1].index, 2u);
  EXPECT_EQ(ac.candidates[1].score, all.candidates[2].score);
}

TEST_F(ServoSelection, LearnedDistanceChecksTheWeightFilesInputNamesAndOrder) {
  testing::TempDir temp("selection-mlp");
  Mlp shuffled({3, 8, 1}, 4);
  shuffled.setInputNames({"reprojection", "point_quality_m", "colour_quality"});
  shuffled.save(temp.path() / "shuffled.txt");
  const Mlp loaded = Mlp::load(temp.path() / "shuffled.txt");
  std::string e = learnedError(loaded);
  EXPECT_NE(e.find("takes 3 inputs named [reprojection, point_quality_m, colour_quality]"), std::string::npos) << e;
  EXPECT_NE(e.find("[point_quality_m, colour_quality, reprojection], in this order"), std::string::npos) << e;

  Mlp two({2, 4, 1}, 4);
  two.setInputNames({"point_quality_m", "colour_quality"});
  e = learnedError(two);
  EXPECT_NE(e.find("takes 2 inputs named [point_quality_m, colour_quality]"), std::string::npos) << e;

  EXPECT_NE(learnedError(Mlp({3, 4, 1}, 4)).find("[x0, x1, x2]"), std::string::npos);  // never named

  Mlp named({3, 8, 1}, 4);
  named.setInputNames({kLearnedInputNames[0], kLearnedInputNames[1], kLearnedInputNames[2]});
  named.save(temp.path() / "named.txt");
  EXPECT_EQ(learnedError(Mlp::load(temp.path() / "named.txt")), "");
}

TEST(ServoSelectionNames, DistanceNamesParse) {
  EXPECT_EQ(parseDistanceKind("color_quality"), DistanceKind::ColourQuality);
  EXPECT_EQ(parseDistanceKind("learned"), DistanceKind::Learned);
  EXPECT_THROW(parseDistanceKind("nearest"), std::invalid_argument);
}

}  // namespace
}  // namespace servotree::servo
