// Closed-loop servoing in the simulation: from a recorded demonstration's first keyframe (its
// first frame, taken at the scene's home pose), the TCP displaced by up to 3 cm and 15 degrees
// of yaw, KeyframeServo through the Robot interface brings it back within 2 mm and 1 degree, for
// each block. A handful of trials; the 50-trial figures come from `servotree sim servo-check`
// (docs/servo.md).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <map>
#include <vector>

#include "servotree/sim_servo/recording_to_demo.hpp"
#include "servotree/sim_servo/part_replay_trial.hpp"
#include "servotree/sim_servo/servo_trial.hpp"
#include "servotree/sim/recorder.hpp"
#include "sim_test_util.hpp"

using namespace servotree;

namespace {

struct RecordedDemo {
  servo::Demonstration demo;
  std::vector<Eigen::Isometry3d> block_poses;  // the simulator's truth per frame, for judging
};

// Recorded once per block for the whole suite (a recording takes seconds).
const RecordedDemo& recorded(const std::string& block) {
  static std::map<std::string, RecordedDemo> demos;
  auto it = demos.find(block);
  if (it != demos.end()) return it->second;
  const sim::Recording rec = sim::recordExpertEpisode(sim::test::shippedScene("shape_sorting"), 0, block);
  EXPECT_TRUE(rec.result.success) << rec.result.failure;
  RecordedDemo r{sim_servo::toDemonstration(rec, block + "_0"), {}};
  for (const sim::RecordedFrame& f : rec.frames) r.block_poses.push_back(f.T_base_block);
  return demos.emplace(block, std::move(r)).first->second;
}

const servo::Demonstration& recordDemo(const std::string& block) { return recorded(block).demo; }

class SimClosedLoop : public ::testing::TestWithParam<std::string> {};

}  // namespace

// The scene's home pose sees every block, so a demonstration's first frame can be servoed to.
TEST_P(SimClosedLoop, FirstKeyframeIsFrameZeroAndSeesTheBlock) {
  const servo::Demonstration& demo = recordDemo(GetParam());
  auto flow = servo::makeOpticalFlow("dis");
  EXPECT_EQ(sim_servo::firstServoedKeyframe(demo, *flow), 0u);
  EXPECT_GT(cv::countNonZero(demo.frames[0].mask), 200);
}

TEST_P(SimClosedLoop, SeededDisplacementsFromTheFirstKeyframeConvergeWithin2mmAnd1Degree) {
  const std::string block = GetParam();
  const sim::SceneSpec scene = sim::test::shippedScene("shape_sorting");
  const servo::Demonstration& demo = recordDemo(block);
  auto flow = servo::makeOpticalFlow("dis");
  const int trials = 5;
  int ok = 0;
  for (int t = 0; t < trials; ++t) {
    const sim_servo::TrialOffset offset = sim_servo::trialOffset(0, t, 0.03, 15 * M_PI / 180);
    const sim_servo::TrialResult r = sim_servo::runServoTrial(scene, demo, 0, block, offset, *flow);
    ASSERT_TRUE(r.start_reached) << r.status << ": " << r.reason;
    // The start really is displaced: the servo has work to do.
    EXPECT_GT(r.start_error_mm + std::abs(r.start_yaw_error_deg), 1.0);
    EXPECT_LT(r.block_drift_mm, 0.5) << "the arm must not touch the block";
    const bool success = sim_servo::trialSucceeded(r);
    ok += success;
    std::cout << block << " trial " << t << (success ? " ok: " : " outside 2 mm / 1 deg: ") << r.status << " after "
              << r.steps << " steps, " << r.error_mm << " mm, " << r.yaw_error_deg << " deg " << r.reason << "\n";
  }
  EXPECT_GE(ok, trials - 1);
}

// The hard case: another scene, the block shifted by up to 2 cm and turned by up to 20 degrees
// from where the demo saw it; the whole grasp and insert parts are replayed through the task
// layer's tracker and driver, and the simulator judges the block.
TEST_P(SimClosedLoop, MovedBlockInAnotherSceneIsGraspedAndInsertedAndTightKeyframesConvergeForReal) {
  const std::string block = GetParam();
  const sim::SceneSpec scene = sim::test::shippedScene("shape_sorting");
  const servo::Demonstration& demo = recordDemo(block);
  auto flow = servo::makeOpticalFlow("dis");
  sim_servo::LiveSceneSpec live;
  live.seed_offset = 500;
  live.max_shift_m = 0.02;
  live.max_turn_rad = 20 * M_PI / 180;
  sim_servo::PartReplayParams params;
  params.demo_block_poses = recorded(block).block_poses;
  for (int t = 0; t < 2; ++t) {
    const sim_servo::PartReplayResult r =
        sim_servo::runPartReplayTrial(scene, demo, {"grasp", "insert"}, block, *flow, params, live, 7, t);
    EXPECT_EQ(r.verdict, "inserted") << block << " trial " << t << ": " << r.failed_part << " " << r.reason;
    EXPECT_GT(std::hypot(r.block_move.dx_m, r.block_move.dy_m) + std::abs(r.block_move.dyaw_rad), 0.002);
    int tight = 0;
    for (const sim_servo::KeyframeError& e : r.keyframes) {
      if (!e.tight()) continue;
      ++tight;
      EXPECT_DOUBLE_EQ(e.threshold_used, e.threshold) << "a tight keyframe is never relaxed";
      EXPECT_TRUE(sim_servo::withinTolerance(e))
          << block << " trial " << t << " frame " << e.frame << ": converged " << e.error_mm << " mm, "
          << e.yaw_error_deg << " deg off";
    }
    EXPECT_EQ(tight, 2) << "before the close and before the release";
  }
}

// One keyframe (the hover above the block, tight threshold) with the block moved against the
// demo and the start displaced: it converges within 2 mm / 1 degree of the true pose, or it
// does not converge; it never reports Converged while outside.
TEST_P(SimClosedLoop, MovedBlockNeverConvergesOutsideTheTolerance) {
  const std::string block = GetParam();
  const sim::SceneSpec scene = sim::test::shippedScene("shape_sorting");
  const servo::Demonstration& demo = recordDemo(block);
  auto flow = servo::makeOpticalFlow("dis");
  sim_servo::LiveSceneSpec live;
  live.seed_offset = 600;
  live.max_shift_m = 0.02;
  live.max_turn_rad = 20 * M_PI / 180;
  sim_servo::TrialParams params;
  params.servo.max_threshold = params.threshold;  // a tight keyframe is not relaxed
  const std::size_t hover = sim_servo::servoedKeyframes(demo, *flow).at(1);
  int within = 0;
  for (int t = 0; t < 3; ++t) {
    const sim_servo::TrialOffset offset = sim_servo::trialOffset(11, t, 0.02, 10 * M_PI / 180);
    const sim_servo::TrialResult r =
        sim_servo::runServoTrial(scene, demo, hover, block, offset, *flow, params, live, 11, t);
    const bool ok = sim_servo::trialSucceeded(r);
    within += ok;
    EXPECT_TRUE(ok || !r.converged) << block << " trial " << t << ": converged " << r.error_mm << " mm, "
                                    << r.yaw_error_deg << " deg off";
  }
  EXPECT_GE(within, 2) << block;
}

// A drop during the carry shows in the measured gripper width and ends the replay as "dropped".
TEST(SimPartReplay, CarryDropIsDetectedFromTheGripperWidth) {
  const sim::SceneSpec scene = sim::test::shippedScene("shape_sorting");
  const servo::Demonstration& demo = recordDemo("square");
  auto flow = servo::makeOpticalFlow("dis");
  sim_servo::PartReplayParams params;
  params.fault = sim::parseFaultSpec("drop:p=1,seed=3");
  const sim_servo::PartReplayResult r =
      sim_servo::runPartReplayTrial(scene, demo, {"grasp", "insert"}, "square", *flow, params, {}, 0, 0);
  EXPECT_TRUE(r.grasped);
  EXPECT_TRUE(r.dropped);
  EXPECT_EQ(r.verdict, "dropped");
  EXPECT_EQ(r.failed_part, "insert");
  EXPECT_NE(r.reason.find("gripper width"), std::string::npos) << r.reason;
}

INSTANTIATE_TEST_SUITE_P(Blocks, SimClosedLoop, ::testing::Values("square", "circle", "triangle"));
