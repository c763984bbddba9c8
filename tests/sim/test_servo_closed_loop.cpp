// Closed-loop servoing in the simulation: from a recorded demonstration's first keyframe (its
// first frame, taken at the scene's home pose), the TCP displaced by up to 3 cm and 15 degrees
// of yaw, KeyframeServo through the Robot interface brings it back within 2 mm and 1 degree, for
// each block. A handful of trials; the 50-trial figures come from `servotree sim servo-check`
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

servo::Demonstration recordDemo(const std::string& block) {
  const sim::Recording rec = sim::recordExpertEpisode(sim::test::shippedScene("shape_sorting"), 0, block);
  EXPECT_TRUE(rec.result.success) << rec.result.failure;
  return cli::sim_util::toDemonstration(rec, block + "_0");
}

class SimClosedLoop : public ::testing::TestWithParam<std::string> {};

}  // namespace

// The scene's home pose sees every block, so a demonstration's first frame can be servoed to.
TEST_P(SimClosedLoop, FirstKeyframeIsFrameZeroAndSeesTheBlock) {
  const servo::Demonstration demo = recordDemo(GetParam());
  auto flow = servo::makeOpticalFlow("dis");
  EXPECT_EQ(cli::sim_util::firstServoedKeyframe(demo, *flow), 0u);
  EXPECT_GT(cv::countNonZero(demo.frames[0].mask), 200);
}

TEST_P(SimClosedLoop, SeededDisplacementsFromTheFirstKeyframeConvergeWithin2mmAnd1Degree) {
  const std::string block = GetParam();
  const sim::SceneSpec scene = sim::test::shippedScene("shape_sorting");
  const servo::Demonstration demo = recordDemo(block);
  auto flow = servo::makeOpticalFlow("dis");
  const int trials = 5;
  int ok = 0;
  for (int t = 0; t < trials; ++t) {
    const cli::sim_util::TrialOffset offset = cli::sim_util::trialOffset(0, t, 0.03, 15 * M_PI / 180);
    const cli::sim_util::TrialResult r = cli::sim_util::runServoTrial(scene, demo, 0, block, offset, *flow);
    ASSERT_TRUE(r.start_reached) << r.status << ": " << r.reason;
    // The start really is displaced: the servo has work to do.
    EXPECT_GT(r.start_error_mm + std::abs(r.start_yaw_error_deg), 1.0);
    EXPECT_LT(r.block_drift_mm, 0.5) << "the arm must not touch the block";
    const bool success = cli::sim_util::trialSucceeded(r);
    ok += success;
    std::cout << block << " trial " << t << (success ? " ok: " : " outside 2 mm / 1 deg: ") << r.status << " after "
              << r.steps << " steps, " << r.error_mm << " mm, " << r.yaw_error_deg << " deg " << r.reason << "\n";
  }
  EXPECT_GE(ok, trials - 1);
}

INSTANTIATE_TEST_SUITE_P(Blocks, SimClosedLoop, ::testing::Values("square", "circle", "triangle"));
