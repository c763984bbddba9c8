// CameraIntrinsics: problem() accepts a usable pinhole model and names the first wrong value of
// one that is not; equality compares every field.
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "servotree/types/camera_intrinsics.hpp"

namespace servotree::types {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// The simulated wrist camera at 256 x 256.
CameraIntrinsics wrist() { return {246.0, 246.0, 127.5, 127.5, 256, 256}; }

TEST(CameraIntrinsics, AUsableModelHasNoProblem) {
  EXPECT_EQ(wrist().problem(), "");
  // Non-square pixels, a principal point off the image centre (even outside it) and an image
  // of one pixel are still a pinhole model.
  EXPECT_EQ((CameraIntrinsics{600.0, 590.5, -3.0, 700.0, 640, 480}).problem(), "");
  EXPECT_EQ((CameraIntrinsics{1e-9, 1e-9, 0.0, 0.0, 1, 1}).problem(), "");
}

TEST(CameraIntrinsics, TheDefaultIsNotUsable) {
  EXPECT_EQ(CameraIntrinsics{}.problem(), "fx must be a positive number, got 0");
}

TEST(CameraIntrinsics, AFocalLengthMustBeAPositiveNumber) {
  CameraIntrinsics k = wrist();
  k.fx = -246.0;
  EXPECT_EQ(k.problem(), "fx must be a positive number, got -246");
  k.fx = kNaN;
  EXPECT_EQ(k.problem(), "fx must be a positive number, got nan");
  k.fx = kInf;
  EXPECT_EQ(k.problem(), "fx must be a positive number, got inf");

  k = wrist();
  k.fy = 0.0;
  EXPECT_EQ(k.problem(), "fy must be a positive number, got 0");
  k.fy = -kInf;
  EXPECT_EQ(k.problem(), "fy must be a positive number, got -inf");
}

TEST(CameraIntrinsics, ThePrincipalPointMustBeFinite) {
  CameraIntrinsics k = wrist();
  k.cx = kNaN;
  EXPECT_EQ(k.problem(), "cx must be finite, got nan");
  k = wrist();
  k.cy = -kInf;
  EXPECT_EQ(k.problem(), "cy must be finite, got -inf");
}

TEST(CameraIntrinsics, TheImageSizeMustBePositive) {
  CameraIntrinsics k = wrist();
  k.width = 0;
  EXPECT_EQ(k.problem(), "width must be positive, got 0");
  k = wrist();
  k.height = -480;
  EXPECT_EQ(k.problem(), "height must be positive, got -480");
}

// One sentence about one value: the first wrong one in the order fx, fy, cx, cy, width, height.
TEST(CameraIntrinsics, TheFirstWrongValueIsNamed) {
  const CameraIntrinsics all_wrong{-1.0, -2.0, kNaN, kNaN, 0, 0};
  EXPECT_EQ(all_wrong.problem(), "fx must be a positive number, got -1");
  CameraIntrinsics k = all_wrong;
  k.fx = 1.0;
  EXPECT_EQ(k.problem(), "fy must be a positive number, got -2");
  k.fy = 1.0;
  EXPECT_EQ(k.problem(), "cx must be finite, got nan");
  k.cx = 0.0;
  EXPECT_EQ(k.problem(), "cy must be finite, got nan");
  k.cy = 0.0;
  EXPECT_EQ(k.problem(), "width must be positive, got 0");
  k.width = 1;
  EXPECT_EQ(k.problem(), "height must be positive, got 0");
  k.height = 1;
  EXPECT_EQ(k.problem(), "");
}

TEST(CameraIntrinsics, EqualityComparesEveryField) {
  EXPECT_TRUE(wrist() == wrist());
  EXPECT_FALSE(wrist() != wrist());
  const auto differs = [](void (*change)(CameraIntrinsics&)) {
    CameraIntrinsics k = wrist();
    change(k);
    return k != wrist() && !(k == wrist()) && wrist() != k;
  };
  EXPECT_TRUE(differs([](CameraIntrinsics& k) { k.fx += 1e-9; }));
  EXPECT_TRUE(differs([](CameraIntrinsics& k) { k.fy += 1.0; }));
  EXPECT_TRUE(differs([](CameraIntrinsics& k) { k.cx += 0.5; }));
  EXPECT_TRUE(differs([](CameraIntrinsics& k) { k.cy -= 0.5; }));
  EXPECT_TRUE(differs([](CameraIntrinsics& k) { k.width = 320; }));
  EXPECT_TRUE(differs([](CameraIntrinsics& k) { k.height = 240; }));
}

// Exact comparison: a model with a NaN is not equal even to itself (a stored model read back
// must be the same numbers, not nearly).
TEST(CameraIntrinsics, EqualityIsExact) {
  CameraIntrinsics k = wrist();
  k.cx = kNaN;
  EXPECT_FALSE(k == k);
  EXPECT_TRUE((CameraIntrinsics{246.0, 246.0, 127.5, 127.5, 256, 256}) == wrist());
  EXPECT_TRUE((CameraIntrinsics{0.0, 0.0, 0.0, 0.0, 0, 0}) == CameraIntrinsics{});
  EXPECT_TRUE((CameraIntrinsics{-0.0, 0.0, 0.0, 0.0, 0, 0}) == CameraIntrinsics{});  // -0 == 0
}

}  // namespace
}  // namespace servotree::types
