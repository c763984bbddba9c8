// `sim snapshot` and `sim expert` as library code: the start picture's size and kinds, the
// picture beside the nominal scene, an unreachable TCP; the expert's rates per block, per
// position in the stack and per episode.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "servotree/sim/expert_rates.hpp"
#include "servotree/sim/snapshot.hpp"
#include "sim_test_util.hpp"

using namespace servotree;

TEST(Snapshot, SizesKindsAndThePictureBesideTheNominalScene) {
  const sim::SceneSpec scene = sim::test::shippedScene("shape_sorting");
  sim::SnapshotOptions options;
  options.width_px = 96;
  options.height_px = 64;
  const sim::Snapshot colour = sim::takeSnapshot(scene, 1, options);
  EXPECT_EQ(colour.rgb.cols, 96);
  EXPECT_EQ(colour.rgb.rows, 64);
  EXPECT_EQ(colour.rgb.type(), CV_8UC3);
  EXPECT_FALSE(colour.gl_renderer.empty());

  options.beside_nominal = true;
  const sim::Snapshot both = sim::takeSnapshot(scene, 1, options);
  EXPECT_EQ(both.rgb.cols, 2 * 96 + 2);  // a gap of max(2, width / 64) pixels
  EXPECT_EQ(both.rgb.rows, 64);
  // The scene has no variations of its own: both halves are the same picture.
  EXPECT_EQ(cv::norm(both.rgb(cv::Rect(0, 0, 96, 64)), both.rgb(cv::Rect(98, 0, 96, 64)), cv::NORM_INF), 0);

  options = {};
  options.wrist = true;
  options.image = sim::SnapshotImage::kMask;
  const sim::Snapshot mask = sim::startPicture(scene, 1, options);
  EXPECT_EQ(mask.rgb.cols, scene.wrist_camera.width_px);  // the wrist camera's own size
  EXPECT_EQ(mask.rgb.rows, scene.wrist_camera.height_px);
  EXPECT_EQ(mask.rgb.type(), CV_8UC3);
}

TEST(Snapshot, AnUnreachableTcpIsItsOwnError) {
  sim::SnapshotOptions options;
  options.wrist = true;
  options.width_px = options.height_px = 32;
  options.p_tcp_m = Eigen::Vector3d(3.0, 3.0, 3.0);
  EXPECT_THROW(sim::startPicture(sim::test::shippedScene("shape_sorting"), 0, options), sim::UnreachableTcpError);
}

TEST(ExpertRates, SeparateCountsPerBlockAndReportsEachAsItEnds) {
  const sim::SceneSpec scene = sim::test::shippedScene("shape_sorting");
  std::vector<std::string> reported;
  const sim::ExpertRates rates =
      sim::expertSeparate(scene, {"circle"}, 0, 2, [&](const sim::SuccessRate& r, const auto& failures) {
        reported.push_back(r.label);
        EXPECT_EQ(failures.size(), r.episodes - r.successes);
      });
  EXPECT_EQ(reported, std::vector<std::string>{"circle"});
  ASSERT_EQ(rates.per_block.size(), 1u);
  EXPECT_EQ(rates.per_block[0].episodes, 2u);
  EXPECT_EQ(rates.episodes, 2);
  EXPECT_TRUE(rates.per_position.empty());
  EXPECT_FALSE(rates.per_episode);
  EXPECT_EQ(rates.failures.size(), 2u - rates.per_block[0].successes);
  EXPECT_GT(rates.meanWallSeconds(), 0);
}

TEST(ExpertRates, UnstackingCountsPerBlockPositionAndEpisode) {
  const sim::SceneSpec scene = sim::test::shippedScene("tower");
  const sim::ExpertRates rates = sim::expertUnstack(scene, 3, 1);
  ASSERT_EQ(rates.per_block.size(), scene.blocks.size());
  ASSERT_EQ(rates.per_position.size(), scene.blocks.size());
  ASSERT_TRUE(rates.per_episode);
  EXPECT_EQ(rates.episodes, 1);
  EXPECT_EQ(rates.per_position[0].label, "taken 1");
  EXPECT_EQ(rates.per_episode->label, "episode");
  EXPECT_EQ(rates.per_episode->successes, 1) << "the CLI test's seed 3 unstacks every block";
  EXPECT_TRUE(rates.good());
  for (const sim::ExpertFailure& f : rates.failures) EXPECT_GE(f.position, 0);
}

TEST(ExpertRates, TheBarIs95Percent) {
  EXPECT_TRUE((sim::SuccessRate{"square", 19, 20}.good()));
  EXPECT_FALSE((sim::SuccessRate{"square", 18, 20}.good()));
  sim::ExpertRates rates;
  rates.per_block = {{"square", 20, 20}};
  rates.per_episode = sim::SuccessRate{"episode", 18, 20};
  EXPECT_FALSE(rates.good());
  rates.per_episode->successes = 20;
  EXPECT_TRUE(rates.good());
}
