// FlowControl servoing to one keyframe, closed loop in the synthetic scene with a perfect robot:
// convergence, maximum step, step limit, threshold relaxation, and failures that never claim
// convergence.
#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "servotree/servo/servo_controller.hpp"
#include "servotree/servo/servo_loss.hpp"
#include "servotree/servo/step_limit.hpp"
#include "support/pose_error.hpp"
#include "support/servo_world.hpp"

namespace servotree::servo {
namespace {

using namespace testing;

TEST(ServoLoss, FollowsTheFlowControlFormula) {
  const Eigen::Isometry3d A = Eigen::Translation3d(0.003, 0.004, -0.006) * Eigen::AngleAxisd(0.01, Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(yawOf(A), 0.01, 1e-12);
  EXPECT_NEAR(servoLoss(A), 100 * 0.005 + 3 * 15 * 0.01 + 50 * 0.006 / 3, 1e-12);
  EXPECT_EQ(servoLoss(Eigen::Isometry3d::Identity()), 0.0);
  // A tilt (6-DoF mode only) counts too.
  const Eigen::Isometry3d tilted(Eigen::AngleAxisd(0.01, Eigen::Vector3d::UnitX()));
  EXPECT_NEAR(tiltOf(tilted), 0.01, 1e-12);
  EXPECT_NEAR(servoLoss(tilted), 45 * 0.01, 1e-9);
}

TEST(ServoStepLimit, ScalesTranslationAndRotationTogether) {
  const Eigen::Isometry3d A = Eigen::Translation3d(0.08, 0.0, 0.0) * Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ());
  const Eigen::Isometry3d s = limitStep(A, 0.02, 1.0);
  EXPECT_NEAR(s.translation().norm(), 0.02, 1e-12);
  EXPECT_NEAR(yawOf(s), 0.05, 1e-12);
  const Eigen::Isometry3d r = limitStep(A, 1.0, 0.1);
  EXPECT_NEAR(yawOf(r), 0.1, 1e-12);
  EXPECT_NEAR(r.translation().norm(), 0.04, 1e-12);
  EXPECT_TRUE(limitStep(A, 1.0, 1.0).matrix() == A.matrix());
}

class ServoClosedLoop : public ::testing::Test {
 protected:
  void SetUp() override {
    world_.scene = blockScene(true, false);
    demo_pose_ = gripperDown(0.0, 0.0, 0.28, 0.2);
    const RenderedView demo_view = world_.renderAt(demo_pose_);
    demo_ = demoFromView(demo_view, 1, "yellow", world_.T_tcp_cam, demo_pose_);
    flow_ = makeOpticalFlow("dis:preset=medium");
  }

  // Runs until Converged/Failed or max_steps; returns the last step.
  ServoStep run(KeyframeServo& servo, int max_steps, int* steps_taken = nullptr) {
    ServoStep s;
    for (int i = 0; i < max_steps; ++i) {
      s = servo.step(world_.observe());
      if (steps_taken) *steps_taken = i + 1;
      if (s.status == ServoStatus::Converged || s.status == ServoStatus::Failed) {
        if (s.T_base_tcp_goal) world_.T_base_tcp = *s.T_base_tcp_goal;
        return s;
      }
      if (s.T_base_tcp_goal) world_.T_base_tcp = *s.T_base_tcp_goal;
    }
    return s;
  }

  ServoWorld world_;
  Eigen::Isometry3d demo_pose_;
  Demonstration demo_;
  std::unique_ptr<OpticalFlow> flow_;
};

TEST_F(ServoClosedLoop, ConvergesToTheDemoPoseFromADisplacedStart) {
  world_.T_base_tcp = gripperDown(0.02, -0.015, 0.295, 0.2 + 10 * kDeg);
  KeyframeServo servo(DemoKeyframe::fromDemo(demo_, 0), 0.25, *flow_);
  int steps = 0;
  const ServoStep last = run(servo, 40, &steps);
  ASSERT_EQ(last.status, ServoStatus::Converged) << last.reason;
  EXPECT_LT(*last.loss, 0.25);
  EXPECT_LT(translationError_m(world_.T_base_tcp, demo_pose_), 2e-3);
  EXPECT_LT(rotationError_rad(world_.T_base_tcp, demo_pose_), 1.0 * kDeg);
  EXPECT_LT(steps, 20);
  // Once converged it stays converged until reset.
  EXPECT_EQ(servo.step(world_.observe()).status, ServoStatus::Converged);
}

TEST_F(ServoClosedLoop, SeededDisplacementsUpTo3cmAnd15DegreesConverge) {
  // The closed-loop protocol, on the synthetic scene: 20 seeded starts within 3 cm
  // (horizontal), 1 cm (vertical) and 15 degrees of yaw of the demo pose.
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int converged = 0;
  for (int trial = 0; trial < 20; ++trial) {
    double dx, dy;
    do {
      dx = u(rng);
      dy = u(rng);
    } while (dx * dx + dy * dy > 1.0);
    world_.T_base_tcp = demo_pose_ * Eigen::Translation3d(0.03 * dx, 0.03 * dy, 0.01 * u(rng)) *
                        Eigen::AngleAxisd(15 * kDeg * u(rng), Eigen::Vector3d::UnitZ());
    KeyframeServo servo(DemoKeyframe::fromDemo(demo_, 0), 0.25, *flow_);
    const ServoStep last = run(servo, 60);
    if (last.status == ServoStatus::Converged && translationError_m(world_.T_base_tcp, demo_pose_) < 2e-3 &&
        rotationError_rad(world_.T_base_tcp, demo_pose_) < 1.0 * kDeg)
      ++converged;
  }
  EXPECT_GE(converged, 19);  // 95 %
}

TEST_F(ServoClosedLoop, AnArmThatOvershootsEveryMoveTwofoldStillConverges) {
  // Each move lands twice as far as commanded, so the next correction points back as far as
  // the last: at full gain the servo would swing about the keyframe for ever. Every reversal
  // halves the gain (down to a quarter), and the swing dies out.
  world_.T_base_tcp = gripperDown(0.012, -0.008, 0.285, 0.2 + 4 * kDeg);
  ServoParams params;
  params.match_geometry = false;
  KeyframeServo servo(DemoKeyframe::fromDemo(demo_, 0), 0.25, *flow_, params);
  ServoStep s;
  int steps = 0;
  for (; steps < 40 && s.status != ServoStatus::Converged && s.status != ServoStatus::Failed; ++steps) {
    s = servo.step(world_.observe());
    if (!s.T_base_tcp_goal) continue;
    const Eigen::Isometry3d move = world_.T_base_tcp.inverse() * *s.T_base_tcp_goal;
    world_.T_base_tcp = world_.T_base_tcp * move * move;
  }
  ASSERT_EQ(s.status, ServoStatus::Converged) << s.reason;
  EXPECT_LT(translationError_m(world_.T_base_tcp, demo_pose_), 3e-3);
}

TEST_F(ServoClosedLoop, SixDofModeAlsoRemovesRollAndPitch) {
  world_.T_base_tcp = demo_pose_ * Eigen::Translation3d(0.01, -0.008, 0.005) *
                      Eigen::AngleAxisd(3 * kDeg, Eigen::Vector3d(1.0, 0.5, 0.0).normalized()) *
                      Eigen::AngleAxisd(5 * kDeg, Eigen::Vector3d::UnitZ());
  ServoParams params;
  params.match.ransac.dof = FitDof::Full6;
  KeyframeServo servo(DemoKeyframe::fromDemo(demo_, 0), 0.25, *flow_, params);
  const ServoStep last = run(servo, 40);
  ASSERT_EQ(last.status, ServoStatus::Converged) << last.reason;
  EXPECT_LT(translationError_m(world_.T_base_tcp, demo_pose_), 2e-3);
  EXPECT_LT(rotationError_rad(world_.T_base_tcp, demo_pose_), 1.0 * kDeg);
}

TEST_F(ServoClosedLoop, NeverCommandsMoreThanTheMaximumStep) {
  world_.T_base_tcp = gripperDown(0.035, 0.02, 0.28, 0.2);
  ServoParams params;
  params.max_step_m = 0.01;
  KeyframeServo servo(DemoKeyframe::fromDemo(demo_, 0), 0.25, *flow_, params);
  for (int i = 0; i < 3; ++i) {
    const ServoStep s = servo.step(world_.observe());
    ASSERT_EQ(s.status, ServoStatus::Moving) << s.reason;
    ASSERT_TRUE(s.T_base_tcp_goal);
    EXPECT_LE(translationError_m(*s.T_base_tcp_goal, world_.T_base_tcp), 0.01 + 1e-9);
    world_.T_base_tcp = *s.T_base_tcp_goal;
  }
}

TEST_F(ServoClosedLoop, StepLimitEndsInFailureNotConvergence) {
  world_.T_base_tcp = gripperDown(0.03, 0.02, 0.28, 0.2);
  ServoParams params;
  params.max_step_m = 0.002;
  params.step_limit = 3;
  KeyframeServo servo(DemoKeyframe::fromDemo(demo_, 0), 0.25, *flow_, params);
  const ServoStep last = run(servo, 10);
  EXPECT_EQ(last.status, ServoStatus::Failed);
  EXPECT_NE(last.reason.find("step limit of 3 reached"), std::string::npos) << last.reason;
  EXPECT_EQ(servo.step(world_.observe()).status, ServoStatus::Failed);
  servo.reset();
  EXPECT_NE(servo.step(world_.observe()).status, ServoStatus::Failed);
}

TEST_F(ServoClosedLoop, PoorResidualStepsCautiouslyAndNeverConverges) {
  // Every fit is "poor" by a residual limit no fit meets: the servo still steps (half the
  // correction) so the view changes, but never reports Converged.
  world_.T_base_tcp = gripperDown(0.02, -0.015, 0.28, 0.15);
  ServoParams params;
  params.max_mean_residual_m = 1e-7;
  KeyframeServo servo(DemoKeyframe::fromDemo(demo_, 0), 0.25, *flow_, params);
  const double start_error_m = translationError_m(world_.T_base_tcp, demo_pose_);
  for (int i = 0; i < 8; ++i) {
    const ServoStep s = servo.step(world_.observe());
    ASSERT_EQ(s.status, ServoStatus::Moving) << "step " << i << ": " << s.reason;
    EXPECT_NE(s.reason.find("cautious step, poor fit: mean residual"), std::string::npos) << s.reason;
    ASSERT_TRUE(s.T_base_tcp_goal);
    world_.T_base_tcp = *s.T_base_tcp_goal;
  }
  EXPECT_LT(translationError_m(world_.T_base_tcp, demo_pose_), 0.5 * start_error_m);
  // Without cautious steps the same fit holds the arm still and fails after five in a row.
  params.cautious_min_inlier_ratio = 0.0;
  KeyframeServo still(DemoKeyframe::fromDemo(demo_, 0), 0.25, *flow_, params);
  ServoStep s;
  for (int i = 0; i < 5; ++i) s = still.step(world_.observe());
  EXPECT_EQ(s.status, ServoStatus::Failed);
  EXPECT_FALSE(s.T_base_tcp_goal);
}

TEST_F(ServoClosedLoop, ThresholdRelaxesAfterSomeStepsUpToTheCap) {
  ServoParams params;
  params.relax_after_steps = 10;
  params.relax_factor_per_step = 1.1;
  params.max_threshold = 0.5;
  KeyframeServo servo(DemoKeyframe::fromDemo(demo_, 0), 0.25, *flow_, params);
  EXPECT_DOUBLE_EQ(servo.thresholdAt(1), 0.25);
  EXPECT_DOUBLE_EQ(servo.thresholdAt(10), 0.25);
  EXPECT_NEAR(servo.thresholdAt(12), 0.25 * 1.21, 1e-12);
  EXPECT_DOUBLE_EQ(servo.thresholdAt(100), 0.5);
}

TEST_F(ServoClosedLoop, MissingObjectNeverConverges) {
  // Flow always finds something; with the block gone it must still not claim the keyframe.
  world_.scene = blockScene(false, false);
  world_.scene.texture_phase = 1.0;
  world_.T_base_tcp = demo_pose_;
  KeyframeServo servo(DemoKeyframe::fromDemo(demo_, 0), 0.25, *flow_);
  for (int i = 0; i < 10; ++i) {
    const ServoStep s = servo.step(world_.observe());
    ASSERT_NE(s.status, ServoStatus::Converged) << "step " << i;
    if (s.status == ServoStatus::Failed) break;
    if (s.T_base_tcp_goal) world_.T_base_tcp = *s.T_base_tcp_goal;
  }
}

TEST_F(ServoClosedLoop, SameBlockInAnotherColourIsRefusedOnlyByTheFormerColourCheck) {
  // The demo's block, print and place, painted sky blue (its grey level near the yellow's, so
  // the flow on grey still follows it): the former raw colour check refuses it, the fit
  // verification (colours after a per-channel map, print, shape) accepts it.
  world_.scene.boxes[0].colour = {110, 215, 250};
  world_.T_base_tcp = demo_pose_;
  ServoParams params;
  params.match.locate_object = false;
  params.match.locate_when_lost = false;
  params.match.check_consistency = false;
  params.match_geometry = false;  // the grey image's checks are what this test is about
  ServoParams former = params;
  former.max_mean_colour_error = 80.0;
  former.verify_fit = false;
  KeyframeServo raw(DemoKeyframe::fromDemo(demo_, 0), 0.25, *flow_, former);
  const ServoStep s = raw.step(world_.observe());
  EXPECT_EQ(s.status, ServoStatus::FitFailed);
  EXPECT_NE(s.reason.find("poor fit: inliers' mean colour error"), std::string::npos) << s.reason;
  // Balancing the colours to the demo view's undoes a light change, not a block's other colour.
  ServoParams balanced = former;
  balanced.match.balance_colours = true;
  KeyframeServo balanced_servo(DemoKeyframe::fromDemo(demo_, 0), 0.25, *flow_, balanced);
  const ServoStep b = balanced_servo.step(world_.observe());
  EXPECT_EQ(b.status, ServoStatus::FitFailed) << b.reason;
  KeyframeServo verified(DemoKeyframe::fromDemo(demo_, 0), 0.25, *flow_, params);
  const ServoStep g = verified.step(world_.observe());
  EXPECT_TRUE(g.status == ServoStatus::Moving || g.status == ServoStatus::Converged) << g.reason;
  EXPECT_TRUE(g.T_base_tcp_goal);
}

// The live camera under a dimmer, bluer light than the demo's: every colour is scaled per channel.
Observation underOtherLight(Observation live) {
  cv::Mat dim;
  cv::multiply(live.rgb, cv::Scalar(0.45, 0.55, 0.8), dim, 1.0, CV_8UC3);
  live.rgb = dim;
  return live;
}

TEST_F(ServoClosedLoop, OtherLightIsRefusedByTheFormerColourCheckAndServoedToByDefault) {
  const Eigen::Isometry3d start = gripperDown(0.015, -0.01, 0.29, 0.2 + 8 * kDeg);
  world_.T_base_tcp = start;
  ServoParams former;
  former.match_geometry = false;  // the grey image's checks are what this test is about
  former.max_mean_colour_error = 80.0;
  former.verify_fit = false;
  KeyframeServo plain(DemoKeyframe::fromDemo(demo_, 0), 0.25, *flow_, former);
  const ServoStep refused = plain.step(underOtherLight(world_.observe()));
  EXPECT_EQ(refused.status, ServoStatus::FitFailed) << refused.reason;

  // Either the colour balance or, by default, the fit verification takes the new light.
  for (const bool balance : {true, false}) {
    world_.T_base_tcp = start;
    ServoParams params = balance ? former : ServoParams();
    params.match_geometry = false;
    params.match.balance_colours = balance;
    KeyframeServo servo(DemoKeyframe::fromDemo(demo_, 0), 0.25, *flow_, params);
    ServoStep s;
    for (int i = 0; i < 40 && s.status != ServoStatus::Converged && s.status != ServoStatus::Failed; ++i) {
      s = servo.step(underOtherLight(world_.observe()));
      if (s.T_base_tcp_goal) world_.T_base_tcp = *s.T_base_tcp_goal;
    }
    ASSERT_EQ(s.status, ServoStatus::Converged) << (balance ? "balanced: " : "default: ") << s.reason;
    EXPECT_LT(translationError_m(world_.T_base_tcp, demo_pose_), 2e-3);
  }
}

TEST_F(ServoClosedLoop, ABlockThatLooksNothingLikeTheDemosIsServoedToByItsShapeInDepth) {
  // Every live colour turned into another (red and blue swapped, then inverted: a new light, a new
  // paint and a new table at once): the grey image has little left of the demo's, the depth
  // all of it. The servo converges on the match in depth: on this block's few steps in depth
  // it is less precise in yaw than a print (1 degree here).
  world_.T_base_tcp = gripperDown(0.015, -0.01, 0.29, 0.2 + 8 * kDeg);
  KeyframeServo servo(DemoKeyframe::fromDemo(demo_, 0), 0.25, *flow_);
  const cv::Mat mask_before = servo.target().mask.clone();
  ServoStep s;
  int by_geometry = 0;
  for (int i = 0; i < 40 && s.status != ServoStatus::Converged && s.status != ServoStatus::Failed; ++i) {
    Observation live = world_.observe();
    cv::Mat swapped, inverted;
    cv::cvtColor(live.rgb, swapped, cv::COLOR_RGB2BGR);
    cv::bitwise_not(swapped, inverted);
    live.rgb = inverted;
    s = servo.step(live);
    by_geometry += s.by_geometry ? 1 : 0;
    if (s.T_base_tcp_goal) world_.T_base_tcp = *s.T_base_tcp_goal;
  }
  ASSERT_EQ(s.status, ServoStatus::Converged) << s.reason;
  EXPECT_TRUE(s.by_geometry);
  EXPECT_GT(by_geometry, 0);
  EXPECT_LT(translationError_m(world_.T_base_tcp, demo_pose_), 2e-3);
  EXPECT_LT(rotationError_rad(world_.T_base_tcp, demo_pose_), 1.5 * kDeg);
  EXPECT_EQ(cv::countNonZero(servo.target().mask != mask_before), 0) << "the match changed the keyframe's mask";
}

TEST_F(ServoClosedLoop, UnrelatedLiveImageGivesFitFailuresThenFailure) {
  world_.T_base_tcp = demo_pose_;
  Observation live = world_.observe();
  cv::RNG rng(7);
  rng.fill(live.rgb, cv::RNG::UNIFORM, 0, 256);  // no structure: flow is noise, on grey and on depth
  rng.fill(live.depth_m, cv::RNG::UNIFORM, 0.2, 0.4);
  ServoParams params;
  params.max_consecutive_fit_failures = 3;
  KeyframeServo servo(DemoKeyframe::fromDemo(demo_, 0), 0.25, *flow_, params);
  for (int i = 0; i < 2; ++i) {
    const ServoStep s = servo.step(live);
    EXPECT_EQ(s.status, ServoStatus::FitFailed);
    EXPECT_FALSE(s.T_base_tcp_goal);
    EXPECT_NE(s.reason.find("demo 'yellow' frame 0: "), std::string::npos) << s.reason;
  }
  const ServoStep s = servo.step(live);
  EXPECT_EQ(s.status, ServoStatus::Failed);
  EXPECT_NE(s.reason.find("3 failed fits in a row"), std::string::npos) << s.reason;
}

TEST_F(ServoClosedLoop, NoDepthMeansNoFitRatherThanIdentity) {
  world_.T_base_tcp = demo_pose_;
  Observation live = world_.observe();
  live.depth_m.setTo(0.0f);
  KeyframeServo servo(DemoKeyframe::fromDemo(demo_, 0), 0.25, *flow_);
  const ServoStep s = servo.step(live);
  EXPECT_EQ(s.status, ServoStatus::FitFailed);
  EXPECT_NE(s.reason.find("too few points"), std::string::npos) << s.reason;
  EXPECT_FALSE(s.loss);
}

TEST_F(ServoClosedLoop, WrongLiveImageSizeIsAnError) {
  world_.T_base_tcp = demo_pose_;
  Observation live = world_.observe();
  KeyframeServo servo(DemoKeyframe::fromDemo(demo_, 0), 0.25, *flow_);
  live.intrinsics = defaultIntrinsics(64, 64);
  EXPECT_THROW(servo.step(live), std::invalid_argument);
}

}  // namespace
}  // namespace servotree::servo
