#include <gtest/gtest.h>

#include <filesystem>

#include "servotree/sim_servo/recording_to_demo.hpp"
#include "servotree/sim/recorder.hpp"
#include "sim_test_util.hpp"

using namespace servotree;
using namespace servotree::sim;
namespace fs = std::filesystem;

namespace {

fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::path(SERVOTREE_BINARY_DIR) / "test_record_tmp" / name;
  fs::remove_all(dir);
  fs::create_directories(dir.parent_path());
  return dir;
}

const Recording& smallRecording() {
  static const Recording rec = [] {
    RecordOptions o;
    o.width_px = 64;
    o.height_px = 48;
    return recordExpertEpisode(test::shippedScene("shape_sorting"), 3, "triangle", o);
  }();
  return rec;
}

}  // namespace

TEST(Recorder, RecordsEveryFrameWithPartsGripperAndForeground) {
  const Recording& rec = smallRecording();
  ASSERT_TRUE(rec.result.success) << rec.result.failure;
  ASSERT_GT(rec.frames.size(), 50u);
  EXPECT_EQ(rec.frames.front().part, "grasp");
  EXPECT_EQ(rec.frames.back().part, "retreat");
  bool closed_seen = false, fg_seen = false;
  std::string last_part = "grasp";
  int insert_frames = 0;
  bool released = false;
  for (const RecordedFrame& f : rec.frames) {
    ASSERT_EQ(f.observation.rgb.cols, 64);
    ASSERT_EQ(f.observation.depth_m.rows, 48);
    closed_seen = closed_seen || f.gripper_close_command;
    fg_seen = fg_seen || cv::countNonZero(f.foreground_mask) > 0;
    // Parts come in order grasp -> insert -> retreat.
    if (f.part != last_part) {
      EXPECT_TRUE((last_part == "grasp" && f.part == "insert") || (last_part == "insert" && f.part == "retreat"));
      last_part = f.part;
    }
    if (f.part == "insert") {
      if (insert_frames++ == 0) {
        EXPECT_TRUE(f.gripper_close_command);  // carried from the lift on
      }
      if (!f.gripper_close_command) released = true;
      if (released) {
        EXPECT_FALSE(f.gripper_close_command);  // one release, no re-grasp
      }
    }
  }
  EXPECT_TRUE(released);
  EXPECT_TRUE(closed_seen);
  EXPECT_TRUE(fg_seen);
}

TEST(Recorder, EachPartMasksItsOwnAnchorAndTheServoTargetsAreWherePrecisionMatters) {
  const Recording& rec = smallRecording();
  std::vector<std::size_t> targets;
  for (std::size_t i = 0; i < rec.frames.size(); ++i) {
    const RecordedFrame& f = rec.frames[i];
    EXPECT_EQ(f.mask_shows_place, f.part != "grasp") << i;
    if (f.servo_target) targets.push_back(i);
  }
  // Start, above the block, before the close, above the hole, before the release.
  ASSERT_EQ(targets.size(), 5u);
  EXPECT_EQ(targets[0], 0u);
  EXPECT_EQ(rec.frames[targets[1]].phase, ExpertPhase::kPreGrasp);
  EXPECT_FALSE(rec.frames[targets[2]].gripper_close_command);
  EXPECT_TRUE(rec.frames[targets[2] + 1].gripper_close_command);
  EXPECT_EQ(rec.frames[targets[3]].phase, ExpertPhase::kOverHole);
  EXPECT_TRUE(rec.frames[targets[4]].gripper_close_command);
  EXPECT_FALSE(rec.frames[targets[4] + 1].gripper_close_command);
  for (std::size_t k : targets) EXPECT_GT(cv::countNonZero(rec.frames[k].foreground_mask), 0) << "frame " << k;
  // Above the hole the mask is the lid: it lies where the box is, not where the held block is.
  const cv::Mat& lid = rec.frames[targets[3]].foreground_mask;
  const cv::Mat& grasp = rec.frames[targets[2]].foreground_mask;
  // (The block settles in the fingers as they close, so its outline at the grasp and in the hand
  // may differ by a pixel's edge.)
  ASSERT_GT(cv::countNonZero(grasp), 100);
  EXPECT_LT(cv::countNonZero(lid & grasp), cv::countNonZero(grasp) / 100)
      << "the held block (seen as at the grasp) is not in the lid's mask";
}

TEST(Recorder, RecordedDemonstrationLoadsBackIdentical) {
  const servo::Demonstration demo = sim_servo::toDemonstration(smallRecording(), "tri_3");
  const fs::path dir = freshDir("tri_3");
  servo::saveDemonstration(demo, dir);
  const servo::Demonstration back = servo::loadDemonstration(dir);
  EXPECT_EQ(back.task, "shape_sorting");
  EXPECT_EQ(back.scene_seed, 3u);
  EXPECT_EQ(back.target_object, "triangle");
  EXPECT_TRUE(back.intrinsics == demo.intrinsics);
  EXPECT_TRUE(back.T_tcp_cam.isApprox(demo.T_tcp_cam, 1e-12));
  ASSERT_EQ(back.frames.size(), demo.frames.size());
  EXPECT_EQ(back.keyframeIndices(), demo.keyframeIndices());
  EXPECT_GE(demo.keyframeIndices().size(), 4u);
  for (std::size_t i = 0; i < demo.frames.size(); ++i) {
    const auto& a = demo.frames[i];
    const auto& b = back.frames[i];
    EXPECT_LT((a.T_base_tcp.matrix() - b.T_base_tcp.matrix()).cwiseAbs().maxCoeff(), 1e-9) << i;
    EXPECT_EQ(a.gripper_command, b.gripper_command);
    EXPECT_NEAR(a.gripper_width_m, b.gripper_width_m, 1e-9);
    EXPECT_EQ(a.part, b.part);
    EXPECT_EQ(cv::countNonZero(a.mask != b.mask), 0) << i;
    cv::Mat diff;
    cv::absdiff(a.rgb, b.rgb, diff);
    EXPECT_EQ(cv::countNonZero(diff.reshape(1)), 0) << i;
    double worst = 0;
    cv::minMaxLoc(cv::abs(a.depth_m - b.depth_m), nullptr, &worst);
    EXPECT_LE(worst, back.depth_unit_m / 2 + 1e-7) << i;
  }
  EXPECT_THROW(servo::saveDemonstration(demo, dir, false), std::runtime_error);  // never overwrites silently
}

TEST(Recorder, CorruptDemoFolderGivesTheDocumentedError) {
  const servo::Demonstration demo = sim_servo::toDemonstration(smallRecording(), "tri_3_bad");
  const fs::path dir = freshDir("tri_3_bad");
  servo::saveDemonstration(demo, dir);
  fs::remove(dir / "rgb" / "000005.png");
  try {
    servo::loadDemonstration(dir);
    FAIL() << "a demo with a missing frame loaded";
  } catch (const servo::DemoFormatError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("frame 5"), std::string::npos) << what;
    EXPECT_NE(what.find("rgb/000005.png"), std::string::npos) << what;
  }
}
