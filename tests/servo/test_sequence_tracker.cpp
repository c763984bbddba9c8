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
      {Kind::Servo, 0}, {Kind::Replay, 3}, {Kind::Replay, 4}, {Kind::Servo, 4},
      {Kind::Replay, 4}, {Kind::Gripper, 4}, {Kind::Replay, 5}};
  EXPECT_EQ(got, expected);
  EXPECT_EQ(plan[5].command, GripperCommand::kClose);
  EXPECT_DOUBLE_EQ(plan[3].threshold, ThresholdParams{}.tight);
  EXPECT_GT(plan[0].threshold, ThresholdParams{}.tight);
}

// The block has moved since the demo; the grasp must follow it. The block has turned against
// the table, so DIS smooths some of the table's flow into the block's: full resolution, the
// forward-backward check and a shrunk mask keep that bias well under a degree.
class ServoSequenceMovedBlock : public ServoSequence {
 protected:
  ServoSequenceMovedBlock() {
    world_.intrinsics = defaultIntrinsics(256, 256);
    demo_ = makeGraspDemo(world_);
    params_.servo.match.check_consistency = true;
    params_.servo.match.correspondences.mask_erosion_px = 4;
    for (Box& b : world_.scene.boxes) b.T_world_box = moved_ * b.T_world_box;
    world_.T_base_tcp = gripperDown(0.025, 0.01, 0.29, 0.2 - 0.1);
  }
  const Eigen::Isometry3d moved_ =
      Eigen::Translation3d(0.012, -0.008, 0.0) * Eigen::AngleAxisd(0.12, Eigen::Vector3d::UnitZ());
  SequenceParams params_;
};

TEST_F(ServoSequenceMovedBlock, ReplaysThePartRelativeToWhereTheBlockNowIs) {
  SequenceTracker tracker(demo_, "grasp", *flow_, params_);
  const Run r = run(tracker);
  ASSERT_EQ(r.last.kind, TrackerActionKind::Done) << r.last.reason;
  EXPECT_EQ(r.gripper, (std::vector<GripperCommand>{GripperCommand::kClose}));
  const Eigen::Isometry3d expected = moved_ * demo_.frames[5].T_base_tcp;
  EXPECT_LT(translationError_m(world_.T_base_tcp, expected), 2e-3);
  EXPECT_LT(rotationError_rad(world_.T_base_tcp, expected), 1.0 * kDeg);
  EXPECT_TRUE(tracker.finished());
  EXPECT_TRUE(tracker.reachedByFit().empty());
  EXPECT_EQ(tracker.step(world_.observe()).kind, TrackerActionKind::Done);
}

TEST_F(ServoSequenceMovedBlock, AViewBeyondReachCountsAsReachedWhereItsFitPutsItAndThePartGoesOn) {
  // The robot refuses the first goal towards the start view (out of its reach): that view only
  // shows the block from afar, and its fit says where the block is, so the part goes on from
  // the pose the fit gives without visiting it, and the grasp keyframe is servoed as before.
  SequenceTracker tracker(demo_, "grasp", *flow_, params_);
  const Eigen::Isometry3d start = world_.T_base_tcp;
  const TrackerAction first = tracker.step(world_.observe());
  ASSERT_EQ(first.kind, TrackerActionKind::MoveTcp) << first.reason;
  ASSERT_EQ(first.item, 0u);
  ASSERT_TRUE(first.servo);
  EXPECT_TRUE(tracker.goalRefused("goal refused: out of reach"));
  EXPECT_EQ(tracker.reachedByFit(), (std::vector<std::size_t>{0}));
  EXPECT_EQ(world_.T_base_tcp.matrix(), start.matrix());  // nothing moved
  const TrackerAction next = tracker.step(world_.observe());
  ASSERT_EQ(next.kind, TrackerActionKind::MoveTcp);
  EXPECT_EQ(next.item, 1u);  // the replay after the start view
  const Eigen::Isometry3d fitted_view = start * first.servo->correction;
  const Eigen::Isometry3d expected_waypoint =
      fitted_view * demo_.frames[0].T_base_tcp.inverse() * demo_.frames[next.frame].T_base_tcp;
  EXPECT_LT(translationError_m(next.T_base_tcp_goal, expected_waypoint), 1e-9);
  world_.T_base_tcp = next.T_base_tcp_goal;
  const Run r = run(tracker);
  ASSERT_EQ(r.last.kind, TrackerActionKind::Done) << r.last.reason;
  EXPECT_EQ(r.gripper, (std::vector<GripperCommand>{GripperCommand::kClose}));
  ASSERT_EQ(tracker.converged().size(), 1u);  // the pre-grasp keyframe only
  EXPECT_EQ(tracker.converged()[0].frame, 4u);
  const Eigen::Isometry3d expected = moved_ * demo_.frames[5].T_base_tcp;
  EXPECT_LT(translationError_m(world_.T_base_tcp, expected), 2e-3);
  EXPECT_LT(rotationError_rad(world_.T_base_tcp, expected), 1.0 * kDeg);
}

TEST_F(ServoSequenceMovedBlock, AGoalRefusedAtTheKeyframeBeforeTheGraspFailsThePart) {
  // There the fingers need the pose itself: no going on without it.
  SequenceTracker tracker(demo_, "grasp", *flow_, params_);
  TrackerAction a;
  for (int i = 0; i < 200; ++i) {
    a = tracker.step(world_.observe());
    ASSERT_NE(a.kind, TrackerActionKind::Failed) << a.reason;
    ASSERT_NE(a.kind, TrackerActionKind::SetGripper);
    if (a.kind == TrackerActionKind::MoveTcp && a.servo && a.frame == 4) break;
    if (a.kind == TrackerActionKind::MoveTcp) world_.T_base_tcp = a.T_base_tcp_goal;
  }
  ASSERT_EQ(a.frame, 4u);
  EXPECT_FALSE(tracker.goalRefused("goal refused: out of reach"));
  EXPECT_TRUE(tracker.reachedByFit().empty());
  const TrackerAction failed = tracker.step(world_.observe());
  EXPECT_EQ(failed.kind, TrackerActionKind::Failed);
  EXPECT_EQ(failed.reason, "goal refused: out of reach");
}

TEST_F(ServoSequenceMovedBlock, AMotionTowardsAViewThatNeverComesToRestCountsAsReachedByItsFit) {
  // Near the edge of the arm's reach the joints slow down and the motion does not end.
  params_.wait_for_rest_limit = 5;
  SequenceTracker tracker(demo_, "grasp", *flow_, params_);
  const TrackerAction first = tracker.step(world_.observe());
  ASSERT_EQ(first.kind, TrackerActionKind::MoveTcp) << first.reason;
  Observation moving = world_.observe();
  moving.arm_at_rest = false;
  TrackerAction a;
  int waits = 0;
  for (; waits < 20; ++waits) {
    a = tracker.step(moving);
    if (a.kind != TrackerActionKind::Wait) break;
  }
  EXPECT_GE(waits, 3);
  ASSERT_EQ(a.kind, TrackerActionKind::MoveTcp) << a.reason;
  EXPECT_EQ(a.item, 1u);
  EXPECT_EQ(tracker.reachedByFit(), (std::vector<std::size_t>{0}));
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

TEST_F(ServoSequence, FlaggedServoTargetsReplaceTheRuleAndAPartWithoutAStartServoAnchorsWhereItIs) {
  demo_.frames[4].servo_target = true;  // only the pre-grasp frame
  SequenceTracker tracker(demo_, "grasp", *flow_);
  ASSERT_FALSE(tracker.plan().empty());
  EXPECT_EQ(tracker.plan()[0].kind, Kind::Anchor);
  // Before any servo converged, waypoints are the demo's own poses in the base frame.
  world_.T_base_tcp = demo_.frames[0].T_base_tcp * Eigen::Translation3d(0.004, 0.0, 0.0);
  ASSERT_EQ(tracker.plan()[1].kind, Kind::Replay);
  for (int i = 0; i < 10; ++i) {
    const TrackerAction a = tracker.step(world_.observe());
    ASSERT_EQ(a.kind, TrackerActionKind::MoveTcp);
    if (a.item != 1) break;  // the waypoint was reached; this is the next item's move
    world_.T_base_tcp = a.T_base_tcp_goal;
  }
  EXPECT_LT(translationError_m(world_.T_base_tcp, demo_.frames[tracker.plan()[1].frame].T_base_tcp), 1e-3);
}

TEST_F(ServoSequence, ServoingAFrameWhoseMaskShowsTheHeldObjectIsRefused) {
  // A format 1 demo masks the block in the fingers; the frame before the release cannot be a target.
  Demonstration demo = demo_;
  demo.frames[8].gripper_command = GripperCommand::kOpen;  // a release after frame 7
  try {
    SequenceTracker tracker(demo, "lift", *flow_);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("frame 6"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("held in the fingers"), std::string::npos) << e.what();
  }
  for (std::size_t i = 6; i < demo.frames.size(); ++i) demo.frames[i].mask_anchor = MaskAnchor::Place;
  EXPECT_NO_THROW(SequenceTracker(demo, "lift", *flow_));
}

TEST_F(ServoSequence, ServoWaitsWhileTheArmMovesAndTheGripperUntilTheFingersSettle) {
  world_.T_base_tcp = demo_.frames[0].T_base_tcp;
  SequenceTracker tracker(demo_, "grasp", *flow_);
  Observation moving = world_.observe();
  moving.arm_at_rest = false;
  const TrackerAction wait = tracker.step(moving);
  EXPECT_EQ(wait.kind, TrackerActionKind::Wait);
  EXPECT_EQ(wait.reason, "arm moving");
  EXPECT_FALSE(wait.servo);

  // Run to the gripper command, then let the fingers close over a few ticks.
  TrackerAction a;
  for (int i = 0; i < 100; ++i) {
    a = tracker.step(world_.observe());
    if (a.kind == TrackerActionKind::SetGripper) break;
    if (a.kind == TrackerActionKind::MoveTcp) world_.T_base_tcp = a.T_base_tcp_goal;
    ASSERT_NE(a.kind, TrackerActionKind::Failed) << a.reason;
  }
  ASSERT_EQ(a.kind, TrackerActionKind::SetGripper);
  int waits = 0;
  for (double width : {0.07, 0.06, 0.05, 0.045, 0.041, 0.041, 0.041, 0.041, 0.041}) {
    Observation o = world_.observe();
    o.gripper_width_m = width;
    a = tracker.step(o);
    if (a.kind != TrackerActionKind::Wait) break;
    ++waits;
  }
  EXPECT_GE(waits, 7);  // 5 while closing, then 3 still ticks to call it settled
  EXPECT_NE(a.kind, TrackerActionKind::Failed) << a.reason;
  EXPECT_EQ(tracker.converged().size(), 2u);  // frame 0 and frame 4, with their steps
  EXPECT_EQ(tracker.converged()[1].frame, 4u);
  EXPECT_LT(*tracker.converged()[1].step.loss, tracker.converged()[1].base_threshold);
}

TEST_F(ServoSequence, TightKeyframesAreNotRelaxed) {
  // Every move lands 3 mm off (replayed waypoints count as reached within 5 mm here), so the
  // loss stays near 0.3: relaxed, the threshold would pass it within the step limit; a tight
  // keyframe keeps its own threshold and fails instead.
  SequenceParams params;
  params.replay_tolerance_m = 0.005;
  params.servo.step_limit = 30;
  params.servo.relax_after_steps = 2;
  world_.T_base_tcp = demo_.frames[4].T_base_tcp * Eigen::Translation3d(0.003, 0, 0);
  demo_.frames[4].servo_target = true;
  SequenceTracker tracker(demo_, "grasp", *flow_, params);
  double largest_threshold = 0.0;
  for (int i = 0; i < 200; ++i) {
    const TrackerAction a = tracker.step(world_.observe());
    if (a.servo && a.frame == 4) largest_threshold = std::max(largest_threshold, a.servo->threshold);
    if (a.kind == TrackerActionKind::MoveTcp)
      world_.T_base_tcp = a.T_base_tcp_goal * Eigen::Translation3d(0.003, 0, 0);
    if (a.kind == TrackerActionKind::Failed || a.kind == TrackerActionKind::SetGripper) {
      EXPECT_EQ(a.kind, TrackerActionKind::Failed);
      break;
    }
  }
  EXPECT_GT(largest_threshold, 0.0);
  EXPECT_DOUBLE_EQ(largest_threshold, ThresholdParams{}.tight);
}

TEST_F(ServoSequence, HaltStopsAndResetStartsAgainLoadingTargetsOnlyWhenReached) {
  std::vector<std::size_t> loaded;
  Demonstration header = demo_;
  for (DemoFrame& f : header.frames) f.rgb.release();
  const KeyframeSource source = [&](std::size_t frame) {
    loaded.push_back(frame);
    return DemoKeyframe::fromDemo(demo_, frame);
  };
  world_.T_base_tcp = demo_.frames[0].T_base_tcp;
  SequenceTracker tracker(header, "grasp", *flow_, {}, source);
  EXPECT_TRUE(loaded.empty());
  tracker.step(world_.observe());
  EXPECT_EQ(loaded, (std::vector<std::size_t>{0}));
  tracker.halt();
  const TrackerAction halted = tracker.step(world_.observe());
  EXPECT_EQ(halted.kind, TrackerActionKind::Failed);
  EXPECT_EQ(halted.reason, "halted");
  tracker.reset();
  EXPECT_EQ(tracker.currentItem(), 0u);
  EXPECT_NE(tracker.step(world_.observe()).kind, TrackerActionKind::Failed);
  EXPECT_EQ(loaded, (std::vector<std::size_t>{0, 0}));
}

TEST_F(ServoSequence, ServoedFramesNeedImages) {
  Demonstration header = demo_;
  header.frames[4].rgb.release();
  EXPECT_THROW(SequenceTracker(header, "grasp", *flow_), std::invalid_argument);
  EXPECT_THROW(SequenceTracker(demo_, "insert", *flow_), std::invalid_argument);
}

}  // namespace
}  // namespace servotree::servo
