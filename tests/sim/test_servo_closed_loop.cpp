// Closed-loop servoing in the simulation: from a recorded demonstration's first servoed
// keyframe (and from the keyframe above the block), the TCP displaced by up to 3 cm and 15
// degrees of yaw, KeyframeServo through the Robot interface brings it back within 2 mm and 1
// degree. A handful of trials; the 50-trial figures come from `servotree sim servo-check`
// (docs/servo.md).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <vector>

#include "recording_to_demo.hpp"
#include "servo_check.hpp"
#include "servotree/sim/recorder.hpp"
#include "sim_test_util.hpp"

using namespace servotree;

namespace {

const servo::Demonstration& squareDemo() {
  static const servo::Demonstration demo = [] {
    const sim::Recording rec = sim::recordExpertEpisode(sim::test::shippedScene("shape_sorting"), 0, "square");
    EXPECT_TRUE(rec.result.success) << rec.result.failure;
    return cli::sim_util::toDemonstration(rec, "square_0");
  }();
  return demo;
}

}  // namespace

TEST(SimClosedLoop, FirstKeyframeSeesTheBlock) {
  const servo::Demonstration& demo = squareDemo();
  auto flow = servo::makeOpticalFlow("dis");
  const std::size_t frame = cli::sim_util::firstServoedKeyframe(demo, *flow);
  EXPECT_EQ(demo.frames[frame].part, "grasp");
  EXPECT_GT(cv::countNonZero(demo.frames[frame].mask), 200);
}

TEST(SimClosedLoop, SeededDisplacementsConvergeWithin2mmAnd1Degree) {
  const sim::SceneSpec scene = sim::test::shippedScene("shape_sorting");
  const servo::Demonstration& demo = squareDemo();
  auto flow = servo::makeOpticalFlow("dis");
  const std::size_t frame = cli::sim_util::firstServoedKeyframe(demo, *flow);
  const int trials = 5;
  int ok = 0;
  for (int t = 0; t < trials; ++t) {
    const cli::sim_util::TrialOffset offset = cli::sim_util::trialOffset(0, t, 0.03, 15 * M_PI / 180);
    const cli::sim_util::TrialResult r = cli::sim_util::runServoTrial(scene, demo, frame, "square", offset, *flow);
    ASSERT_TRUE(r.start_reached) << r.status << ": " << r.reason;
    // The start really is displaced: the servo has work to do.
    EXPECT_GT(r.start_error_mm + std::abs(r.start_yaw_error_deg), 1.0);
    EXPECT_LT(r.block_drift_mm, 0.5) << "the arm must not touch the block";
    const bool success = cli::sim_util::trialSucceeded(r);
    ok += success;
 std::cout << "trial " << t << (success ? " ok: " : " outside 2 mm / 1 deg: ") << r.status << " after " << r.steps << " steps, "
                    << r.error_mm << " mm, " << r.yaw_error_deg << " deg " << r.reason << "\n";
  }
  EXPECT_GE(ok, trials - 1);
}

// From the keyframe above the block (the demo's second keyframe), where the block fills more of
// the view: the triangle, whose first frame does not see it in this scene.
TEST(SimClosedLoop, TriangleFromTheKeyframeAboveTheBlockConverges) {
  const sim::SceneSpec scene = sim::test::shippedScene("shape_sorting");
  const sim::Recording rec = sim::recordExpertEpisode(scene, 0, "triangle");
  ASSERT_TRUE(rec.result.success) << rec.result.failure;
  const servo::Demonstration demo = cli::sim_util::toDemonstration(rec, "triangle_0");
  const std::vector<std::size_t> keyframes = demo.keyframeIndices();
  ASSERT_GE(keyframes.size(), 2u);
  const std::size_t frame = keyframes[1];
  EXPECT_EQ(demo.frames[frame].part, "grasp");
  auto flow = servo::makeOpticalFlow("dis");
  int ok = 0;
  for (int t = 0; t < 5; ++t) {
    const cli::sim_util::TrialOffset offset = cli::sim_util::trialOffset(0, t, 0.03, 15 * M_PI / 180);
    const cli::sim_util::TrialResult r = cli::sim_util::runServoTrial(scene, demo, frame, "triangle", offset, *flow);
    ASSERT_TRUE(r.start_reached) << r.status << ": " << r.reason;
    EXPECT_LT(r.block_drift_mm, 0.5) << "the arm must not touch the block";
    ok += cli::sim_util::trialSucceeded(r);
    std::cout << "trial " << t << ": " << r.status << " after " << r.steps << " steps, " << r.error_mm << " mm, "
              << r.yaw_error_deg << " deg " << r.reason << "\n";
  }
  EXPECT_GE(ok, 4);
}
