#include "servotree/servo/frame_match.hpp"

#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "servotree/servo/flow_image.hpp"

namespace servotree::servo {

cv::Mat demoToLiveFlow(const cv::Mat& demo_gray, const cv::Mat& demo_mask, const cv::Mat& live_gray,
                       OpticalFlow& flow, const MatchParams& params) {
  if (!params.flow_in_region) return flow.compute(demo_gray, live_gray);
  return flow.computeInRegion(demo_gray, live_gray, cv::boundingRect(demo_mask));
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
  m.flow = demoToLiveFlow(demo_gray, demo.mask, live_gray, flow, params);
  if (params.check_consistency)
    m.flow_valid = flowConsistencyMask(m.flow, flow.compute(live_gray, demo_gray), params.consistency);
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
