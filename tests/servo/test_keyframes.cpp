// Keyframe extraction and per-keyframe thresholds.
#include <gtest/gtest.h>

#include "servotree/servo/keyframes.hpp"
#include "support/grasp_demo.hpp"

namespace servotree::servo {
namespace {

using namespace testing;

class ServoKeyframes : public ::testing::Test {
 protected:
  ServoKeyframes() {
    world_.scene = blockScene(true, false);
    demo_ = makeGraspDemo(world_);
  }
  ServoWorld world_;
  Demonstration demo_;
};

TEST_F(ServoKeyframes, StartEndGripperChangesAndSlowestFrames) {
  // 0 and 8: ends; 4, 5: around the close; 3: slowest of the descent; 6: slowest of the lift.
  EXPECT_EQ(extractKeyframes(demo_), (std::vector<std::size_t>{0, 3, 4, 5, 6, 8}));
  markKeyframes(demo_);
  EXPECT_EQ(demo_.keyframeIndices(), (std::vector<std::size_t>{0, 3, 4, 5, 6, 8}));
}

TEST_F(ServoKeyframes, SingleFrameAndNoChangeDemos) {
  Demonstration one = demo_;
  one.frames.resize(1);
  EXPECT_EQ(extractKeyframes(one), (std::vector<std::size_t>{0}));
  Demonstration two = demo_;
  two.frames.resize(2);
  EXPECT_EQ(extractKeyframes(two), (std::vector<std::size_t>{0, 1}));
}

TEST_F(ServoKeyframes, ThresholdIsTightAtGraspAndLooseFarFromIt) {
  EXPECT_TRUE(isBeforeGripperChange(demo_, 4));
  EXPECT_FALSE(isBeforeGripperChange(demo_, 5));
  EXPECT_DOUBLE_EQ(keyframeThreshold(demo_, 4), 0.15);
  EXPECT_DOUBLE_EQ(keyframeThreshold(demo_, 3), 0.15);  // 1 mm from the grasp
  // Frame 0 is 5 cm of path before the grasp: 3/8 of the way from tight to loose.
  EXPECT_NEAR(keyframeThreshold(demo_, 0), 0.15 + 0.375 * 0.85, 1e-9);
  EXPECT_DOUBLE_EQ(keyframeThreshold(demo_, 8), 1.0);   // no gripper change follows
}

TEST_F(ServoKeyframes, PartFramesAndUnknownPart) {
  EXPECT_EQ(partFrames(demo_, "lift"), (std::vector<std::size_t>{6, 7, 8}));
  try {
    partFrames(demo_, "insert");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "demo 'grasp_yellow' has no part 'insert' (parts: grasp, lift)");
  }
}

}  // namespace
}  // namespace servotree::servo
