// Grey-world colour balance: the gains bring the live means to the demo's, the live image is not
// touched, and bad input is an error.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "servotree/servo/colour_balance.hpp"

namespace servotree::servo {
namespace {

cv::Mat gradientImage() {
  cv::Mat img(64, 64, CV_8UC3);
  for (int v = 0; v < img.rows; ++v)
    for (int u = 0; u < img.cols; ++u)
      img.at<cv::Vec3b>(v, u) = cv::Vec3b(static_cast<std::uint8_t>(60 + u), static_cast<std::uint8_t>(90 + v),
                                          static_cast<std::uint8_t>(120 + (u + v) / 2));
  return img;
}

TEST(ServoColourBalance, UndoesAPerChannelLightChange) {
  const cv::Mat demo = gradientImage();
  Observation live;
  cv::multiply(demo, cv::Scalar(0.5, 0.8, 1.25), live.rgb, 1.0, CV_8UC3);
  const cv::Mat before = live.rgb.clone();
  const cv::Vec3d g = greyWorldGains(live.rgb, demo);
  EXPECT_NEAR(g[0], 2.0, 0.02);
  EXPECT_NEAR(g[1], 1.25, 0.02);
  EXPECT_NEAR(g[2], 0.8, 0.02);
  const Observation balanced = balancedTo(live, demo);
  cv::Mat diff;
  cv::absdiff(balanced.rgb, demo, diff);
  double worst = 0;
  cv::minMaxLoc(diff.reshape(1), nullptr, &worst);
  EXPECT_LE(worst, 2.0);  // rounding of the darkened channel
  EXPECT_EQ(cv::norm(live.rgb, before, cv::NORM_INF), 0.0) << "the live image was changed in place";
}

TEST(ServoColourBalance, GainsAreClampedAndABlackChannelIsLeft) {
  const cv::Mat demo(8, 8, CV_8UC3, cv::Scalar(200, 200, 200));
  const cv::Mat live(8, 8, CV_8UC3, cv::Scalar(0, 10, 200));
  const cv::Vec3d g = greyWorldGains(live, demo);
  EXPECT_EQ(g[0], 1.0);
  EXPECT_EQ(g[1], 4.0);
  EXPECT_NEAR(g[2], 1.0, 1e-9);
}

TEST(ServoColourBalance, BadInputIsAnError) {
  const cv::Mat demo(8, 8, CV_8UC3, cv::Scalar::all(100));
  EXPECT_THROW(greyWorldGains(cv::Mat(8, 9, CV_8UC3, cv::Scalar::all(100)), demo), std::invalid_argument);
  EXPECT_THROW(greyWorldGains(cv::Mat(8, 8, CV_8UC1, cv::Scalar::all(100)), demo), std::invalid_argument);
  EXPECT_FALSE(parseColourBalance("off"));
  EXPECT_TRUE(parseColourBalance("grey_world"));
  try {
    parseColourBalance("gray");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'gray'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("grey_world"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace servotree::servo
