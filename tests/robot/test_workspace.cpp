#include <gtest/gtest.h>

#include "servotree/robot/workspace.hpp"

using servotree::robot::Workspace;

TEST(Workspace, AcceptsInsideAndOnTheBounds) {
  Workspace ws;
  EXPECT_FALSE(ws.violation({0.5, 0.0, 0.2}).has_value());
  EXPECT_FALSE(ws.violation(ws.min_m).has_value());
  EXPECT_FALSE(ws.violation(ws.max_m).has_value());
}

TEST(Workspace, RefusesOutsideNamingAxisValueAndBound) {
  Workspace ws;
  ws.min_m = {0.3, -0.4, 0.0};
  ws.max_m = {0.8, 0.4, 0.6};
  auto below = ws.violation({0.5, 0.0, -0.05});
  ASSERT_TRUE(below.has_value());
  EXPECT_EQ(*below, "target z = -0.050 m is below the workspace minimum 0.000 m");
  auto above = ws.violation({0.9, 0.0, 0.1});
  ASSERT_TRUE(above.has_value());
  EXPECT_EQ(*above, "target x = 0.900 m is above the workspace maximum 0.800 m");
}

TEST(Workspace, RefusesNonFiniteTargets) {
  Workspace ws;
  auto v = ws.violation({0.5, std::nan(""), 0.1});
  ASSERT_TRUE(v.has_value());
  EXPECT_NE(v->find("y"), std::string::npos);
}

TEST(Workspace, ValidateRejectsInvertedBounds) {
  Workspace ws;
  ws.min_m.y() = 0.5;
  ws.max_m.y() = 0.1;
  EXPECT_THROW(ws.validate(), std::invalid_argument);
  Workspace ok;
  EXPECT_NO_THROW(ok.validate());
}
