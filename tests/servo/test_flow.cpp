// Optical flow: backends by name and parameters, accuracy on a rendered pair with known motion,
// forward-backward consistency.
#include <cmath>

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "servotree/servo/flow.hpp"
#include "servotree/servo/flow_consistency.hpp"
#include "servotree/servo/flow_image.hpp"
#include "servotree/servo/object_locator.hpp"
#include "support/synthetic_scene.hpp"

namespace servotree::servo {
namespace {

using namespace testing;

std::string errorOf(const std::string& spec) {
  try {
    makeOpticalFlow(spec);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(ServoFlowSpec, ParsesNameAndParameters) {
  const FlowSpec spec = parseFlowSpec("dis: preset=medium, finest_scale=1");
  EXPECT_EQ(spec.backend, "dis");
  EXPECT_EQ(spec.params.at("preset"), "medium");
  EXPECT_EQ(spec.params.at("finest_scale"), "1");
  EXPECT_EQ(spec.toString(), "dis:finest_scale=1,preset=medium");
  EXPECT_EQ(parseFlowSpec("farneback").params.size(), 0u);
  EXPECT_THROW(parseFlowSpec(":preset=fast"), std::invalid_argument);
  EXPECT_THROW(parseFlowSpec("dis:preset"), std::invalid_argument);
  EXPECT_THROW(parseFlowSpec("dis:preset=fast,preset=medium"), std::invalid_argument);
}

TEST(ServoFlowSpec, BadBackendsAndParametersAreExplained) {
  EXPECT_EQ(errorOf("lucas"), "unknown optical flow backend 'lucas' (known: dis, farneback, deepflow, dualtvl1, rlof)");
  EXPECT_NE(errorOf("dis:speed=2").find("unknown parameter 'speed' (known: preset, finest_scale"), std::string::npos);
  EXPECT_EQ(errorOf("dis:preset=slow"), "flow backend 'dis': parameter 'preset': 'slow' is not one of ultrafast, fast, medium");
  EXPECT_EQ(errorOf("farneback:levels=x"), "flow backend 'farneback': parameter 'levels': 'x' is not an integer");
  EXPECT_EQ(errorOf("farneback:pyr_scale=2"), "flow backend 'farneback': parameter 'pyr_scale': 2 is out of range [0.1, 0.9]");
  EXPECT_EQ(errorOf("deepflow:alpha=1"), "flow backend 'deepflow': unknown parameter 'alpha' (known: none)");
  EXPECT_EQ(errorOf("dis:preset=ultrafast"), "no error");
}

TEST(ServoFlow, RejectsMismatchedInputs) {
  auto flow = makeOpticalFlow("dis");
  const cv::Mat a(32, 32, CV_8UC1, cv::Scalar(0)), b(16, 32, CV_8UC1, cv::Scalar(0));
  EXPECT_THROW(flow->compute(a, b), std::invalid_argument);
  EXPECT_THROW(flow->compute(a, cv::Mat(32, 32, CV_32FC1)), std::invalid_argument);
  EXPECT_THROW(flow->compute(cv::Mat(), a), std::invalid_argument);
}

// Median end-point error against the ground truth, over pixels with ground truth.
double medianEndpointError(const cv::Mat& flow, const cv::Mat& truth) {
  std::vector<double> errors;
  for (int v = 4; v < flow.rows - 4; ++v)
    for (int u = 4; u < flow.cols - 4; ++u) {
      const cv::Vec2f t = truth.at<cv::Vec2f>(v, u);
      if (std::isnan(t[0])) continue;
      const cv::Vec2f f = flow.at<cv::Vec2f>(v, u);
      errors.push_back(std::hypot(f[0] - t[0], f[1] - t[1]));
    }
  std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
  return errors[errors.size() / 2];
}

// The block scene seen from 25 cm, then with the camera moved by (dx, dy) and turned by yaw.
struct RenderedPair {
  RenderedView a, b;
  cv::Mat truth;  // ground-truth flow a -> b
};
RenderedPair renderPair(int size_px, double dx_m, double dy_m, double yaw_rad) {
  const CameraIntrinsics K = defaultIntrinsics(size_px, size_px);
  const Scene scene = blockScene(true, false);
  RenderedPair p{render(scene, K, cameraLookingDown(0.0, 0.0, 0.25)),
                 render(scene, K, cameraLookingDown(dx_m, dy_m, 0.25, yaw_rad)), cv::Mat()};
  p.truth = groundTruthFlow(p.a, p.b);
  return p;
}

TEST(ServoFlow, EveryBackendRecoversKnownMotionOnRenderedPair) {
  const auto [a, b, truth] = renderPair(96, 0.004, -0.003, 0.03);
  for (const std::string& name : flowBackendNames()) {
    SCOPED_TRACE(name);
    auto flow = makeOpticalFlow(name);
    const cv::Mat f = flow->compute(a.view.rgb, b.view.rgb);
    ASSERT_EQ(f.type(), CV_32FC2);
    ASSERT_EQ(f.size(), a.view.rgb.size());
    // The motion is 1-2 px; zero flow would be off by that much.
    EXPECT_LT(medianEndpointError(f, truth), 0.35);
  }
}

TEST(ServoFlow, FlowIsSubPixel) {
  const CameraIntrinsics K = defaultIntrinsics(96, 96);
  const Scene scene = blockScene(true, false);
  const RenderedView a = render(scene, K, cameraLookingDown(0.0, 0.0, 0.25));
  const RenderedView b = render(scene, K, cameraLookingDown(0.0007, 0.0, 0.25));  // about 0.23 px
  const cv::Mat f = makeOpticalFlow("dis:preset=medium")->compute(a.view.rgb, b.view.rgb);
  const cv::Scalar mean = cv::mean(f(cv::Rect(20, 20, 56, 56)));
  EXPECT_GT(std::abs(mean[0]), 0.1);
  EXPECT_LT(std::abs(mean[0]), 0.4);
}

// Median end-point error inside `region` only.
double medianEndpointErrorIn(const cv::Mat& flow, const cv::Mat& truth, const cv::Rect& region) {
  return medianEndpointError(flow(region), truth(region));
}

TEST(ServoFlowRegion, DisInARegionFollowsLargeMotionAsAccuratelyAsTheWholeImage) {
  // A large motion (about 12 px) at 256x256: the whole-image pass must find it for the region
  // pass, which then refines around the block only.
  const auto [a, b, truth] = renderPair(256, 0.012, -0.006, 0.05);
  const cv::Rect block = cv::boundingRect(a.mask(1));
  ASSERT_LT(block.area(), a.view.rgb.total() / 4) << "the region must be a small part of the image";
  auto flow = makeOpticalFlow("dis");
  const cv::Mat whole = flow->compute(a.view.rgb, b.view.rgb);
  const cv::Mat region = flow->computeInRegion(a.view.rgb, b.view.rgb, block);
  ASSERT_EQ(region.size(), a.view.rgb.size());
  const cv::Rect inner(block.x + 4, block.y + 4, block.width - 8, block.height - 8);
  EXPECT_LT(medianEndpointErrorIn(region, truth, inner), 0.3);
  EXPECT_LT(medianEndpointErrorIn(region, truth, inner), medianEndpointErrorIn(whole, truth, inner) + 0.1);
}

TEST(ServoFlowRegion, AlternatingRegionsAndWholeImagesOfOtherSizes) {
  // One flow object serves demos of different sizes and regions; each call stands alone.
  const auto [a, b, truth] = renderPair(128, 0.004, 0.0, 0.0);
  auto flow = makeOpticalFlow("dis");
  const cv::Rect regions[] = {cv::Rect(50, 50, 20, 20), cv::Rect(40, 45, 31, 17), cv::Rect(), cv::Rect(60, 60, 9, 9)};
  for (int round = 0; round < 2; ++round)
    for (const cv::Rect& r : regions) {
      const cv::Mat f = r.empty() ? flow->compute(a.view.rgb, b.view.rgb) : flow->computeInRegion(a.view.rgb, b.view.rgb, r);
      ASSERT_EQ(f.size(), a.view.rgb.size());
      if (!r.empty()) {
        EXPECT_LT(medianEndpointErrorIn(f, truth, r), 0.3);
      }
    }
  // A region outside the image means the whole image.
  EXPECT_EQ(flow->computeInRegion(a.view.rgb, b.view.rgb, cv::Rect(500, 500, 10, 10)).size(), a.view.rgb.size());
}

TEST(ServoFlowConsistency, MarksInconsistentAndLeavingPixels) {
  cv::Mat forward(20, 30, CV_32FC2, cv::Scalar(5.0f, 0.0f));
  cv::Mat backward(20, 30, CV_32FC2, cv::Scalar(-5.0f, 0.0f));
  backward(cv::Rect(15, 5, 5, 5)) = cv::Scalar(3.0f, 2.0f);  // an occluder in the live image
  const cv::Mat mask = flowConsistencyMask(forward, backward);
  EXPECT_EQ(mask.at<std::uint8_t>(2, 3), 255);
  EXPECT_EQ(mask.at<std::uint8_t>(7, 12), 0);    // lands at (17, 7), in the occluder
  EXPECT_EQ(mask.at<std::uint8_t>(7, 24), 255);  // lands at 29 = last column
  EXPECT_EQ(mask.at<std::uint8_t>(7, 25), 0);    // leaves the image
  EXPECT_THROW(flowConsistencyMask(forward, cv::Mat(20, 30, CV_32FC1)), std::invalid_argument);
}

TEST(ServoFlowConsistency, RenderedOcclusionIsFlagged) {
  // The block hides a strip of table in the second view; flow there cannot be consistent.
  const CameraIntrinsics K = defaultIntrinsics(96, 96);
  const Scene scene = blockScene(true, false);
  const RenderedView a = render(scene, K, cameraLookingDown(0.0, 0.0, 0.25));
  const RenderedView b = render(scene, K, cameraLookingDown(0.006, 0.0, 0.25));
  auto flow = makeOpticalFlow("dis:preset=medium");
  const cv::Mat forward = flow->compute(a.view.rgb, b.view.rgb);
  const cv::Mat backward = flow->compute(b.view.rgb, a.view.rgb);
  const cv::Mat mask = flowConsistencyMask(forward, backward);
  const cv::Mat truth = groundTruthFlow(a, b);
  int visible = 0, visible_ok = 0;
  for (int v = 8; v < 88; ++v)
    for (int u = 8; u < 80; ++u)
      if (!std::isnan(truth.at<cv::Vec2f>(v, u)[0])) {
        ++visible;
        visible_ok += mask.at<std::uint8_t>(v, u) == 255;
      }
  EXPECT_GT(visible_ok, 0.9 * visible);  // most visible pixels pass
  EXPECT_LT(cv::countNonZero(mask), mask.total());
}

}  // namespace
}  // namespace servotree::servo

namespace servotree::servo {
namespace {

TEST(ServoFlowImage, FlattenBackgroundKeepsTheObjectAndAMargin) {
  cv::Mat gray(20, 20, CV_8UC1);
  cv::randu(gray, 0, 100);
  cv::Mat mask(20, 20, CV_8UC1, cv::Scalar(0));
  mask(cv::Rect(8, 8, 4, 4)) = 255;
  const cv::Mat flat = flattenBackground(gray, mask, 2);
  const double level = cv::mean(gray, mask)[0];
  EXPECT_EQ(flat.at<std::uint8_t>(9, 9), gray.at<std::uint8_t>(9, 9));    // object
  EXPECT_EQ(flat.at<std::uint8_t>(6, 6), gray.at<std::uint8_t>(6, 6));    // within the margin
  EXPECT_NEAR(flat.at<std::uint8_t>(5, 5), level, 0.5);                   // beyond it
  EXPECT_NEAR(flat.at<std::uint8_t>(0, 19), level, 0.5);
  EXPECT_THROW(flattenBackground(gray, cv::Mat(10, 10, CV_8UC1), 2), std::invalid_argument);
}

TEST(ServoFlowImage, GeometryImageShowsStepsInDepthAndNothingElse) {
  // A table sloping away from the camera with a 4 cm block on it, and holes in the reading.
  cv::Mat depth(96, 96, CV_32FC1);
  for (int v = 0; v < 96; ++v)
    for (int u = 0; u < 96; ++u) depth.at<float>(v, u) = 0.30f + 0.001f * static_cast<float>(v);
  depth(cv::Rect(16, 16, 32, 32)) -= 0.04f;
  depth(cv::Rect(70, 60, 3, 3)) = 0.0f;
  depth.at<float>(80, 20) = std::nanf("");
  const cv::Mat g = geometryImage(depth);
  ASSERT_EQ(g.type(), CV_8UC1);
  ASSERT_EQ(g.size(), depth.size());
  const auto at = [&](int v, int u) { return static_cast<int>(g.at<std::uint8_t>(v, u)); };
  EXPECT_NEAR(at(75, 40), 128, 2);  // the evenly sloping table, far from the block
  EXPECT_NEAR(at(32, 32), 128, 2);  // the block's flat top, far from its outline
  EXPECT_NEAR(at(61, 71), 128, 8);  // missing readings are no step
  EXPECT_NEAR(at(80, 20), 128, 8);
  EXPECT_LT(at(32, 17), 100);       // just inside the outline: nearer than around it
  EXPECT_GT(at(32, 14), 156);       // just outside: farther
  // The same shape nearer the camera (every depth shorter) is the same image.
  const cv::Mat nearer = geometryImage(depth - 0.05f);
  EXPECT_LE(cv::norm(nearer, g, cv::NORM_INF), 2.0);
  EXPECT_THROW(geometryImage(cv::Mat(8, 8, CV_8UC1)), std::invalid_argument);
}

}  // namespace
}  // namespace servotree::servo

namespace servotree::servo {
namespace {

TEST(ServoObjectLocator, FindsTheDemoObjectWhereverItMovedAndOnlyThen) {
  cv::Mat demo(128, 128, CV_8UC3, cv::Scalar(180, 150, 110)), live = demo.clone();
  cv::Mat mask(128, 128, CV_8UC1, cv::Scalar(0));
  cv::rectangle(demo, cv::Rect(20, 30, 16, 12), cv::Scalar(230, 40, 30), cv::FILLED);
  cv::rectangle(mask, cv::Rect(20, 30, 16, 12), cv::Scalar(255), cv::FILLED);
  cv::rectangle(live, cv::Rect(80, 70, 16, 12), cv::Scalar(230, 40, 30), cv::FILLED);
  const std::optional<ObjectLocation> found = locateObject(demo, mask, live);
  ASSERT_TRUE(found);
  EXPECT_FLOAT_EQ(found->offset_px.x, 60.0f);
  EXPECT_FLOAT_EQ(found->offset_px.y, 40.0f);
  EXPECT_LT(found->rms_colour_error, 1.0);
  EXPECT_GT(found->rms_at_demo_position, 50.0);
  EXPECT_FALSE(locateObject(demo, cv::Mat(128, 128, CV_8UC1, cv::Scalar(0)), live));  // nothing to look for
  EXPECT_FALSE(locateObject(demo, cv::Mat(128, 128, CV_8UC1, cv::Scalar(255)), live));  // fills the view
}

TEST(ServoObjectLocator, FindsATurnedObjectAndLeavesTheDemoImageAlone) {
  // A two-coloured bar (so its turn is not ambiguous), turned by 40 degrees and moved.
  cv::Mat demo(160, 160, CV_8UC3, cv::Scalar(180, 150, 110));
  cv::Mat mask(160, 160, CV_8UC1, cv::Scalar(0));
  cv::rectangle(demo, cv::Rect(30, 40, 14, 12), cv::Scalar(230, 40, 30), cv::FILLED);
  cv::rectangle(demo, cv::Rect(44, 40, 14, 12), cv::Scalar(40, 60, 220), cv::FILLED);
  cv::rectangle(mask, cv::Rect(30, 40, 28, 12), cv::Scalar(255), cv::FILLED);
  const cv::Point2f centre(44.0f, 46.0f);
  cv::Mat R = cv::getRotationMatrix2D(centre, 40.0, 1.0);
  R.at<double>(0, 2) += 60;
  R.at<double>(1, 2) += 50;
  cv::Mat object, object_mask, live = cv::Mat(160, 160, CV_8UC3, cv::Scalar(180, 150, 110));
  cv::warpAffine(demo, object, R, demo.size(), cv::INTER_NEAREST);
  cv::warpAffine(mask, object_mask, R, mask.size(), cv::INTER_NEAREST);
  object.copyTo(live, object_mask);
  const cv::Mat demo_before = demo.clone();
  const std::optional<ObjectLocation> found = locateObject(demo, mask, live);
  ASSERT_TRUE(found);
  EXPECT_NEAR(found->turn_rad * 180.0 / M_PI, 40.0, 5.01);
  EXPECT_NEAR(found->offset_px.x, 60.0f, 2.0f);
  EXPECT_NEAR(found->offset_px.y, 50.0f, 2.0f);
  EXPECT_LT(found->rms_colour_error, 0.5 * found->rms_at_demo_position);
  EXPECT_EQ(cv::norm(demo, demo_before, cv::NORM_INF), 0.0);
  // Shifts only: the turned bar is found worse than with the turn search.
  LocatorParams shifts_only;
  shifts_only.max_turn_deg = 0;
  const std::optional<ObjectLocation> shifted = locateObject(demo, mask, live, shifts_only);
  ASSERT_TRUE(shifted);
  EXPECT_EQ(shifted->turn_rad, 0.0);
  EXPECT_GT(shifted->rms_colour_error, found->rms_colour_error);
}

}  // namespace
}  // namespace servotree::servo
