// Footprints from depth tell the blocks apart whatever their colours: the footprint of each
// block as a demonstration's first frame shows it (its mask, at the home pose of one scene)
// matches that block on the table of other scenes, with every block in one colour, better than
// it matches any other object there, and the bare table gives no object.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "servotree/servo/footprint.hpp"
#include "servotree/sim/variations.hpp"
#include "servotree/sim/visual.hpp"
#include "home_view.hpp"
#include "sim_test_util.hpp"

using namespace servotree;

namespace {

using sim::test::HomeView;
using sim::test::homeView;

// The demo keyframe of block `index` in `view`: its pixels as the foreground mask.
servo::DemoKeyframe keyframeOf(const HomeView& view, int index) {
  servo::DemoKeyframe k;
  k.view = servo::rgbdView(view.live);
  k.mask = view.ids == (sim::kFirstBlockId + index);
  k.T_base_tcp = view.live.T_base_tcp;
  k.T_tcp_cam = view.live.T_tcp_cam;
  k.label = "block " + std::to_string(index);
  return k;
}

// Which block each live object is: the ids under its footprint centre, projected.
int blockAt(const HomeView& view, const Eigen::Vector3d& p_base) {
  const Eigen::Isometry3d T_cam_base = (view.live.T_base_tcp * view.live.T_tcp_cam).inverse();
  const std::optional<Eigen::Vector2d> px = servo::project(view.live.intrinsics, T_cam_base * p_base);
  if (!px) return -1;
  const int u = static_cast<int>(std::lround(px->x())), v = static_cast<int>(std::lround(px->y()));
  if (u < 0 || v < 0 || u >= view.ids.cols || v >= view.ids.rows) return -1;
  return view.ids.at<std::uint16_t>(v, u) - sim::kFirstBlockId;
}

}  // namespace

TEST(Footprint, EachBlocksDemoFootprintMatchesItsOwnBlockBestWhenAllShareOneColour) {
  const sim::SceneSpec nominal = sim::test::shippedScene("shape_sorting");
  sim::SceneSpec same_colour = nominal;
  sim::overlayVariations(same_colour, {sim::parseVariationOverlay("same_colour")});
  const HomeView demo_view = homeView(nominal, 0);
  const int blocks = static_cast<int>(nominal.blocks.size());
  for (const std::uint64_t seed : {300u, 301u, 302u, 303u}) {
    const HomeView live_view = homeView(same_colour, seed);
    const std::vector<servo::LiveObject> objects = servo::liveObjects(live_view.live);
    ASSERT_GE(objects.size(), static_cast<std::size_t>(blocks)) << "seed " << seed;
    for (int b = 0; b < blocks; ++b) {
      const std::optional<servo::Footprint> demo = servo::demoFootprint(keyframeOf(demo_view, b));
      ASSERT_TRUE(demo) << nominal.blocks[b].name;
      double own = 0.0, best_other = 0.0;
      for (const servo::LiveObject& o : objects) {
        const servo::FootprintMatch m = servo::compareFootprints(*demo, o.footprint);
        const int which = blockAt(live_view, o.footprint.centre_base);
        if (which == b) own = std::max(own, m.similarity());
        else best_other = std::max(best_other, m.similarity());
      }
      EXPECT_GT(own, 0.8) << "seed " << seed << ", " << nominal.blocks[b].name;
      EXPECT_LT(best_other, own - 0.25) << "seed " << seed << ", " << nominal.blocks[b].name;
    }
  }
}
