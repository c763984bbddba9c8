// The camera mounting check on the simulated wrist camera: the fingers' silhouette at the home
// pose is the same in every scene with the camera as mounted (also with a tall post beside the
// hand, nearer the camera than the table), and moves when the mounting variation puts the
// camera 6 mm and 2 degrees off.
#include <gtest/gtest.h>

#include "home_view.hpp"
#include "servotree/servo/camera_mounting.hpp"
#include "servotree/sim/variations.hpp"
#include "sim_test_util.hpp"

using namespace servotree;

TEST(CameraMounting, TheFingersStayPutAcrossScenesAndMoveWithTheMounting) {
  const sim::SceneSpec nominal = sim::test::shippedScene("shape_sorting");
  sim::SceneSpec moved = nominal;
  sim::overlayVariations(moved, {sim::parseVariationOverlay("mounting")});
  sim::SceneSpec post = nominal;
  sim::VariationSpec within_reach = sim::parseVariationOverlay("occluder");
  within_reach.within_reach = true;
  sim::overlayVariations(post, {within_reach});
  const cv::Mat demo = sim::test::homeView(nominal, 0).live.depth_m;
  for (std::uint64_t seed = 300; seed < 312; ++seed) {
    const servo::MountingCheck same = servo::checkCameraMounting(demo, sim::test::homeView(nominal, seed).live.depth_m);
    EXPECT_TRUE(same.compared) << "seed " << seed;
    EXPECT_TRUE(same.consistent()) << "seed " << seed << ": " << same.problem;
    const servo::MountingCheck beside_post = servo::checkCameraMounting(demo, sim::test::homeView(post, seed).live.depth_m);
    EXPECT_TRUE(beside_post.consistent()) << "seed " << seed << ": " << beside_post.problem;
    const servo::MountingCheck off = servo::checkCameraMounting(demo, sim::test::homeView(moved, seed).live.depth_m);
    EXPECT_TRUE(off.compared) << "seed " << seed;
    EXPECT_FALSE(off.consistent()) << "seed " << seed << ": " << 100 * off.uncovered_fraction << " % uncovered";
    EXPECT_NE(off.problem.find("T_tcp_cam"), std::string::npos) << off.problem;
  }
}
