#include <gtest/gtest.h>

#include <cmath>

#include "servotree/sim/shapes.hpp"

using namespace servotree::sim;

TEST(ShapeOutline, GrowsEachSideByTheClearance) {
  const Polygon2 square = shapeOutline(ShapeKind::kSquare, 0.040, 0.003);
  ASSERT_EQ(square.size(), 4u);
  EXPECT_NEAR(polygonArea(square), 0.046 * 0.046, 1e-12);
  const Polygon2 tri = shapeOutline(ShapeKind::kTriangle, 0.048, 0.0);
  EXPECT_NEAR(polygonArea(tri), std::sqrt(3.0) / 4 * 0.048 * 0.048, 1e-12);
  const Polygon2 circle = shapeOutline(ShapeKind::kCircle, 0.044, 0.003, 32);
  for (const auto& v : circle) EXPECT_GE(v.norm(), 0.025 - 1e-12);  // never smaller than asked
}

TEST(ConvexPiecesAroundHole, TileTheRectangleOutsideTheHole) {
  for (ShapeKind kind : {ShapeKind::kSquare, ShapeKind::kCircle, ShapeKind::kTriangle}) {
    Polygon2 hole = shapeOutline(kind, 0.04, 0.003);
    for (auto& v : hole) v += Eigen::Vector2d(0.005, -0.004);
    const auto pieces = convexPiecesAroundHole({-0.05, -0.05}, {0.05, 0.05}, hole);
    double area = 0;
    for (const auto& p : pieces) {
      EXPECT_GT(polygonArea(p), 0);  // counter-clockwise
      area += polygonArea(p);
      // convex: every vertex left of every edge
      for (std::size_t i = 0; i < p.size(); ++i)
        for (const auto& v : p) {
          const Eigen::Vector2d e = p[(i + 1) % p.size()] - p[i], d = v - p[i];
          EXPECT_GE(e.x() * d.y() - e.y() * d.x(), -1e-12);
        }
    }
    EXPECT_NEAR(area, 0.01 - polygonArea(hole), 1e-10) << toString(kind);
  }
}

TEST(ConvexPiecesAroundHole, RefusesAHoleOutsideTheCell) {
  const Polygon2 hole = shapeOutline(ShapeKind::kSquare, 0.2, 0.0);
  EXPECT_THROW(convexPiecesAroundHole({-0.05, -0.05}, {0.05, 0.05}, hole), std::invalid_argument);
}
