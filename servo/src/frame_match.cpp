#include "servotree/servo/frame_match.hpp"

#include <algorithm>
#include <cmath>
#include <vector>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "servotree/servo/flow_image.hpp"
#include "servotree/servo/object_locator.hpp"

namespace servotree::servo {

namespace {

cv::Mat regionFlow(const cv::Mat& demo_gray, const cv::Mat& demo_mask, const cv::Mat& live_gray, OpticalFlow& flow,
                   const MatchParams& params) {
  if (!params.flow_in_region) return flow.compute(demo_gray, live_gray);
  return flow.computeInRegion(demo_gray, live_gray, cv::boundingRect(demo_mask));
}

}  // namespace

DemoLiveFlow demoToLiveFlow(const DemoKeyframe& demo, const cv::Mat& demo_gray, const cv::Mat& live_rgb,
                            const cv::Mat& live_gray, OpticalFlow& flow, const MatchParams& params) {
  DemoLiveFlow out;
  cv::Mat live_input = live_gray;
  if (params.locate_object && !demo.view.rgb.empty()) {
    const std::optional<ObjectLocation> found = locateObject(demo.view.rgb, demo.mask, live_rgb);
    // Only a clearly better place counts: where the object still roughly lies where the demo
    // saw it (an occluding finger, a turn), the flow does better on its own.
    if (found && found->rms_colour_error < params.locate_max_rms_error &&
        found->rms_colour_error < 0.5 * found->rms_at_demo_position &&
        std::hypot(found->offset_px.x, found->offset_px.y) > params.locate_min_shift_px) {
      out.located_shift_px = found->offset_px;
      // The live image moved back by the offset: the object sits about where the demo saw it.
      const cv::Mat back = (cv::Mat_<double>(2, 3) << 1, 0, found->offset_px.x, 0, 1, found->offset_px.y);
      cv::warpAffine(live_gray, live_input, back, live_gray.size(), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
                     cv::BORDER_REPLICATE);
    }
  }
  out.flow = regionFlow(demo_gray, demo.mask, live_input, flow, params);
  if (params.check_consistency) {
    // The backward flow only matters where the object's pixels land in the live image: the
    // mask's box moved by the forward flow's median there, in region mode like the forward pass.
    cv::Mat backward;
    if (params.flow_in_region) {
      const cv::Rect box = cv::boundingRect(demo.mask);
      std::vector<float> du, dv;
      for (int v = box.y; v < box.y + box.height; ++v)
        for (int u = box.x; u < box.x + box.width; ++u)
          if (demo.mask.at<std::uint8_t>(v, u)) {
            const cv::Vec2f f = out.flow.at<cv::Vec2f>(v, u);
            du.push_back(f[0]);
            dv.push_back(f[1]);
          }
      const auto median = [](std::vector<float>& x) {
        if (x.empty()) return 0.0f;
        std::nth_element(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(x.size() / 2), x.end());
        return x[x.size() / 2];
      };
      const cv::Rect live_box = (box + cv::Point(static_cast<int>(std::lround(median(du))),
                                                 static_cast<int>(std::lround(median(dv))))) &
                                cv::Rect(0, 0, live_input.cols, live_input.rows);
      backward = live_box.area() > 0 ? flow.computeInRegion(live_input, demo_gray, live_box)
                                     : flow.compute(live_input, demo_gray);
    } else {
      backward = flow.compute(live_input, demo_gray);
    }
    out.valid = flowConsistencyMask(out.flow, backward, params.consistency);
  }
  if (out.located_shift_px != cv::Point2f(0, 0)) out.flow += cv::Scalar(out.located_shift_px.x, out.located_shift_px.y);
  return out;
}

FrameMatch matchFrame(const DemoKeyframe& demo, const Observation& live, OpticalFlow& flow,
                      const MatchParams& params) {
  const RgbdView live_view = live.view();
  checkRgbdView(live_view, "live observation");
  if (live.rgb.size() != demo.view.rgb.size())
    throw std::invalid_argument("live observation is " + std::to_string(live.rgb.cols) + "x" +
                                std::to_string(live.rgb.rows) + " but " + demo.label + " is " +
                                std::to_string(demo.view.rgb.cols) + "x" + std::to_string(demo.view.rgb.rows));
  FrameMatch m;
  const cv::Mat live_gray = flowInputGray(live.rgb);
  const cv::Mat demo_gray =
      params.flatten_background_px >= 0 ? flattenBackground(demo.gray, demo.mask, params.flatten_background_px) : demo.gray;
  DemoLiveFlow f = demoToLiveFlow(demo, demo_gray, live.rgb, live_gray, flow, params);
  m.flow = std::move(f.flow);
  m.flow_valid = std::move(f.valid);
  m.correspondences = findCorrespondences(demo.view, demo.mask, live_view, m.flow, m.flow_valid, params.correspondences);
  m.points_demo_tcp = (demo.T_tcp_cam.linear() * m.correspondences.points_demo_cam).colwise() + demo.T_tcp_cam.translation();
  m.points_live_tcp = (live.T_tcp_cam.linear() * m.correspondences.points_live_cam).colwise() + live.T_tcp_cam.translation();
  m.fit = fitRigidRansac(m.points_demo_tcp, m.points_live_tcp, params.ransac);
  return m;
}

std::optional<double> meanInlierColourError(const FrameMatch& match) {
  if (!match.fit || match.fit.fit->inlier_count == 0) return std::nullopt;
  const Correspondences& c = match.correspondences;
  double sum = 0.0;
  for (std::size_t i = 0; i < c.size(); ++i)
    if (match.fit.fit->inliers[i])
      sum += (c.colour_demo.col(static_cast<Eigen::Index>(i)) - c.colour_live.col(static_cast<Eigen::Index>(i))).norm();
  return sum / static_cast<double>(match.fit.fit->inlier_count);
}

}  // namespace servotree::servo
