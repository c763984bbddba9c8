#include <gtest/gtest.h>

#include "servotree/robot/pose.hpp"
#include "servotree/sim/ik.hpp"
#include "servotree/sim/rng.hpp"
#include "servotree/sim/world.hpp"
#include "sim_test_util.hpp"

using namespace servotree::sim;

TEST(PandaModel, BulletLinkFramesMatchTheDhChain) {
  World world(test::shippedScene("shape_sorting"), 1);
  Rng rng(5);
  for (int trial = 0; trial < 5; ++trial) {
    JointVector q;
    for (int i = 0; i < 7; ++i) q[i] = rng.uniform(PandaModel::kQMin_rad[i], PandaModel::kQMax_rad[i]);
    world.resetArm(q);
    const auto frames = PandaModel::linkFrames(q);
    for (int i = 0; i < 7; ++i)
      EXPECT_TRUE(world.linkPoseFromPhysics(i).isApprox(frames[i], 1e-9)) << "link " << i + 1;
  }
}

TEST(PandaModel, ZeroPoseTcpIsWhereFrankaPutsIt) {
  // At q = 0 Franka's flange sits at x = 0.088, z = 0.333 + 0.316 + 0.384 - 0.107.
  const Eigen::Isometry3d T = PandaModel::forwardTcp(JointVector::Zero());
  EXPECT_NEAR(T.translation().x(), 0.088, 1e-12);
  EXPECT_NEAR(T.translation().z(), 0.333 + 0.316 + 0.384 - 0.107 - 0.1034, 1e-12);
}

TEST(Ik, ReachesRandomReachablePosesWithinTolerance) {
  Rng rng(11);
  int solved = 0;
  for (int trial = 0; trial < 40; ++trial) {
    JointVector q;
    for (int i = 0; i < 7; ++i)
      q[i] = rng.uniform(PandaModel::kQMin_rad[i] + 0.2, PandaModel::kQMax_rad[i] - 0.2);
    const Eigen::Isometry3d target = PandaModel::forwardTcp(q);
    IkOptions options;
    options.seed = trial;
    const IkResult r = solveIk(target, PandaModel::readyPose(), options);
    ASSERT_TRUE(r.q.has_value()) << "trial " << trial << ": " << r.message;
    const Eigen::Isometry3d reached = PandaModel::forwardTcp(*r.q);
    EXPECT_LT((reached.translation() - target.translation()).norm(), 1e-3);
    EXPECT_LT(servotree::robot::rotationDistance(reached, target), 0.5 * M_PI / 180);
    EXPECT_TRUE(PandaModel::withinLimits(*r.q));
    ++solved;
  }
  EXPECT_EQ(solved, 40);
}

TEST(Ik, RefusesUnreachablePoses) {
  const JointVector seed = PandaModel::readyPose();
  const IkResult far = solveIk(servotree::robot::gripperDownPose({1.2, 0.0, 0.2}, 0.0), seed);
  EXPECT_FALSE(far.q.has_value());
  EXPECT_NE(far.message.find("no joint solution"), std::string::npos);
  EXPECT_GT(far.position_error_m, 0.1);
  // Right at the base: inside the robot's own column.
  const IkResult close = solveIk(servotree::robot::gripperDownPose({0.0, 0.0, -0.1}, 0.0), seed);
  EXPECT_FALSE(close.q.has_value());
}
