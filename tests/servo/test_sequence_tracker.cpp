// Sequence tracking over a demo part, closed loop in the synthetic scene with a perfect robot:
// the plan, servoing to the keyframes, replaying the recorded relative motion, the gripper.
#include <gtest/gtest.h>

#include "servotree/servo/sequence_tracker.hpp"
#include "support/grasp_demo.hpp"
#include "support/pose_error.hpp"

namespace servotree::servo {
namespace {

using namespace testing;
using Kind = PlanItem::Kind;

class ServoSequence : public ::testing::Test {
 protected:
  ServoSequence() {
    world_.scene = blockScene(true, false);
    demo_ = makeGraspDemo(world_);
    flow_ = makeOpticalFlow("dis");
  }

  struct Run {
    TrackerAction last;
    std::vector<GripperCommand> gripper;
    int ticks = 0;
  };
  Run run(SequenceTracker& tracker, int max_ticks = 200) {
    Run r;
    for (; r.ticks < max_ticks; ++r.ticks) {
      r.last = tracker.step(world_.observe());
      if (r.last.kind == TrackerActionKind::MoveTcp) world_.T_base_tcp = r.last.T_base_tcp_goal;
      if (r.last.kind == TrackerActionKind::SetGripper) r.gripper.push_back(r.last.gripper);
      if (r.last.kind == TrackerActionKind::Done || r.last.kind == TrackerActionKind::Failed) break;
    }
    return r;
  }

  ServoWorld world_;
  Demonstration demo_;
  std::unique_ptr<OpticalFlow> flow_;
};

TEST_F(ServoSequence, PlanServoesStartAndPreGraspAndReplaysTheRest) {
  SequenceTracker tracker(demo_, "grasp", *flow_);
  const std::vector<PlanItem>& plan = tracker.plan();
  std::vector<std::pair<Kind, std::size_t>> got;
  for (const PlanItem& item : plan) got.emplace_back(item.kind, item.frame);
  const std::vector<std::pair<Kind, std::size_t>> expected = {
      {Kind::Servo, 0}, {Kind::Replay, 3}, {Kind::Replay, 4}, {Kind::Servo, 4}, {Kind::Gripper, 4}, {Kind::Replay, 5}};
  EXPECT_EQ(got, expected);
  EXPECT_EQ(plan[4].command, GripperCommand::Close);
  EXPECT_DOUBLE_EQ(plan[3].threshold, ThresholdParams{}.tight);
  EXPECT_GT(plan[0].threshold, ThresholdParams{}.tight);
}

TEST_F(ServoSequence, ReplaysThePartRelativeToWhereTheBlockNowIs) {
  // The block has moved since the demo; the grasp must follow it. The block has turned against
  // the table, so DIS smooths some of the table's flow into the block's: full resolution, the
  // forward-backward check and a shrunk mask keep that bias well under a degree.
  world_.intrinsics = defaultIntrinsics(256, 256);
  demo_ = makeGraspDemo(world_);
  SequenceParams params;
  params.servo.match.check_consistency = true;
  params.servo.match.correspondences.mask_erosion_px = 2;
  const Eigen::Isometry3d M = Eigen::Translation3d(0.012, -0.008, 0.0) * Eigen::AngleAxisd(0.12, Eigen::Vector3d::UnitZ());
  for (Box& b : world_.scene.boxes) b.T_world_box = M * b.T_world_box;
  world_.T_base_tcp = gripperDown(0.025, 0.01, 0.29, 0.2 - 0.1);
  SequenceTracker tracker(demo_, "grasp", *flow_, params);
  const Run r = run(tracker);
  ASSERT_EQ(r.last.kind, TrackerActionKind::Done) << r.last.reason;
  EXPECT_EQ(r.gripper, (std::vector<GripperCommand>{GripperCommand::Close}));
  const Eigen::Isometry3d expected = M * demo_.frames[5].T_base_tcp;
  EXPECT_LT(translationError_m(world_.T_base_tcp, expected), 2e-3);
  EXPECT_LT(rotationError_rad(world_.T_base_tcp, expected), 1.0 * kDeg);
  EXPECT_TRUE(tracker.finished());
  EXPECT_EQ(tracker.step(world_.observe()).kind, TrackerActionKind::Done);
}

TEST_F(ServoSequence, MissingBlockFailsWithAReason) {
  world_.scene = blockScene(false, false);
  world_.scene.texture_phase = 2.0;
  world_.T_base_tcp = demo_.frames[0].T_base_tcp;
  SequenceTracker tracker(demo_, "grasp", *flow_);
  const Run r = run(tracker);
  EXPECT_EQ(r.last.kind, TrackerActionKind::Failed);
  EXPECT_FALSE(r.last.reason.empty());
  EXPECT_TRUE(r.gripper.empty());  // it never got to the grasp
}

TEST_F(ServoSequence, ServoedFramesNeedImages) {
  Demonstration header = demo_;
  header.frames[4].rgb.release();
  EXPECT_THROW(SequenceTracker(header, "grasp", *flow_), std::invalid_argument);
  EXPECT_THROW(SequenceTracker(demo_, "insert", *flow_), std::invalid_argument);
}

}  // namespace
}  // namespace servotree::servo
