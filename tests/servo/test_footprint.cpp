// Footprints on synthetic point sets: the same outline turned and shifted matches itself, and
// shapes of nearly one size (a 40 mm square, a 44 mm disc, a 48 mm triangle) do not.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "servotree/servo/footprint.hpp"

using namespace servotree::servo;

namespace {

// Points filling a polygon (corners in metres, counter-clockwise) or, with corners empty, a disc
// of `radius`, 1 mm apart, turned by `turn` and centred at (cx, cy), at the height of a block top.
std::vector<Eigen::Vector3d> filled(const std::vector<Eigen::Vector2d>& corners, double radius, double turn, double cx, double cy) {
  const auto inside = [&](const Eigen::Vector2d& p) {
    if (corners.empty()) return p.norm() <= radius;
    for (std::size_t i = 0; i < corners.size(); ++i) {
      const Eigen::Vector2d a = corners[i], b = corners[(i + 1) % corners.size()];
      const Eigen::Vector2d e = b - a, q = p - a;
      if (e.x() * q.y() - e.y() * q.x() < 0) return false;
    }
    return true;
  };
  std::vector<Eigen::Vector3d> out;
  const Eigen::Rotation2Dd r(turn);
  for (double x = -0.04; x <= 0.04; x += 0.001)
    for (double y = -0.04; y <= 0.04; y += 0.001)
      if (inside({x, y})) {
        const Eigen::Vector2d p = r * Eigen::Vector2d(x, y);
        out.emplace_back(p.x() + cx, p.y() + cy, 0.04);
      }
  return out;
}

std::vector<Eigen::Vector2d> square(double side) {
  const double h = side / 2;
  return {{-h, -h}, {h, -h}, {h, h}, {-h, h}};
}

std::vector<Eigen::Vector2d> triangle(double side) {
  const double r = side / std::sqrt(3.0);
  std::vector<Eigen::Vector2d> c;
  for (int k = 0; k < 3; ++k) c.emplace_back(r * std::cos(M_PI / 2 + k * 2 * M_PI / 3), r * std::sin(M_PI / 2 + k * 2 * M_PI / 3));
  return c;
}

Footprint footprint(const std::vector<Eigen::Vector3d>& points) {
  const std::optional<Footprint> f = footprintOfPoints(points);
  EXPECT_TRUE(f);
  return f ? *f : Footprint{};
}

}  // namespace

TEST(ServoFootprint, CentreAndAreaOfAFilledSquare) {
  const Footprint f = footprint(filled(square(0.04), 0, 0.3, 0.5, -0.2));
  EXPECT_NEAR(f.centre_base.x(), 0.5, 0.001);
  EXPECT_NEAR(f.centre_base.y(), -0.2, 0.001);
  EXPECT_NEAR(f.area_m2, 0.04 * 0.04, 0.15 * 0.04 * 0.04);
}

TEST(ServoFootprint, TooFewPointsGiveNone) {
  std::vector<Eigen::Vector3d> few(10, Eigen::Vector3d(0.5, 0, 0.04));
  EXPECT_FALSE(footprintOfPoints(few));
}

TEST(ServoFootprint, TheSameOutlineTurnedAndShiftedMatchesItselfAndFindsTheTurn) {
  const Footprint demo = footprint(filled(triangle(0.048), 0, 0.0, 0.45, 0.1));
  const Footprint live = footprint(filled(triangle(0.048), 0, 0.5, 0.6, -0.1));
  const FootprintMatch m = compareFootprints(demo, live);
  EXPECT_GT(m.iou, 0.9);
  EXPECT_GT(m.similarity(), 0.8);
  // A triangle is the same every 120 degrees: the turn is 0.5 rad up to that.
  const double step = 2 * M_PI / 3;
  const double off = std::remainder(m.turn_rad - 0.5, step);
  EXPECT_NEAR(off, 0.0, 0.06);
  EXPECT_EQ(m.equivalent_turns_rad.size(), 3u);
}

TEST(ServoFootprint, ShapesOfNearlyOneSizeAreToldApart) {
  const Footprint sq = footprint(filled(square(0.04), 0, 0.2, 0.5, 0.0));
  const Footprint disc = footprint(filled({}, 0.022, 0.0, 0.5, 0.1));
  const Footprint tri = footprint(filled(triangle(0.048), 0, 1.0, 0.4, 0.0));
  const Footprint sq2 = footprint(filled(square(0.04), 0, 1.1, 0.3, 0.0));
  const double same = compareFootprints(sq, sq2).similarity();
  EXPECT_GT(same, 0.8);
  // The disc overlaps the square almost as well as the square itself (IoU about 0.84), but its
  // outline misses the corners.
  EXPECT_GT(compareFootprints(sq, disc).iou, 0.75);
  EXPECT_LT(compareFootprints(sq, disc).similarity(), same - 0.3);
  EXPECT_LT(compareFootprints(sq, tri).similarity(), same - 0.5);
  EXPECT_LT(compareFootprints(disc, tri).similarity(), same - 0.5);
}

TEST(ServoFootprint, FootprintsOfVeryDifferentAreasAreNotCompared) {
  const Footprint small = footprint(filled(square(0.03), 0, 0.0, 0.5, 0.0));
  const Footprint large = footprint(filled(square(0.06), 0, 0.0, 0.5, 0.0));
  const FootprintMatch m = compareFootprints(small, large);
  EXPECT_EQ(m.iou, 0.0);
  EXPECT_EQ(m.similarity(), 0.0);
}

TEST(ServoFootprint, TheLiveObjectNearAPointIsTheNearestWithinTheDistance) {
  std::vector<LiveObject> objects(2);
  objects[0].footprint.centre_base = {0.5, 0.0, 0.02};
  objects[1].footprint.centre_base = {0.6, 0.0, 0.02};
  EXPECT_EQ(liveObjectNear(objects, {0.58, 0.01, 0.0}, 0.03), &objects[1]);
  EXPECT_EQ(liveObjectNear(objects, {0.55, 0.1, 0.0}, 0.03), nullptr);
}
