#include "servotree/servo/frame_match.hpp"

#include <algorithm>
#include <cmath>
#include <vector>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "servotree/servo/colour_balance.hpp"
#include "servotree/servo/fit_verification.hpp"
#include "servotree/servo/flow_image.hpp"

namespace servotree::servo {

namespace {

cv::Mat regionFlow(const cv::Mat& demo_gray, const cv::Mat& demo_mask, const cv::Mat& live_gray, OpticalFlow& flow,
                   const MatchParams& params) {
  if (!params.flow_in_region) return flow.compute(demo_gray, live_gray);
  return flow.computeInRegion(demo_gray, live_gray, cv::boundingRect(demo_mask));
}

// The forward-backward consistency mask of `forward` (demo -> live_input). In region mode the
// backward flow only matters where the object's pixels land in the live image: the mask's box
// moved by the forward flow's median there, in region mode like the forward pass.
cv::Mat consistencyMask(const DemoKeyframe& demo, const cv::Mat& demo_gray, const cv::Mat& live_input,
                        const cv::Mat& forward, OpticalFlow& flow, const MatchParams& params) {
  cv::Mat backward;
  if (params.flow_in_region) {
    const cv::Rect box = cv::boundingRect(demo.mask);
    std::vector<float> du, dv;
    for (int v = box.y; v < box.y + box.height; ++v)
      for (int u = box.x; u < box.x + box.width; ++u)
        if (demo.mask.at<std::uint8_t>(v, u)) {
          const cv::Vec2f f = forward.at<cv::Vec2f>(v, u);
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
  return flowConsistencyMask(forward, backward, params.consistency);
}

// Flow and consistency from the demo to `live_input` (the live grey image, maybe moved back by
// an object location); the check dropped when it confirms too little.
DemoLiveFlow flowTo(const DemoKeyframe& demo, const cv::Mat& demo_gray, const cv::Mat& live_input, OpticalFlow& flow,
                    const MatchParams& params) {
  DemoLiveFlow out;
  out.flow = regionFlow(demo_gray, demo.mask, live_input, flow, params);
  if (!params.check_consistency) return out;
  out.valid = consistencyMask(demo, demo_gray, live_input, out.flow, flow, params);
  if (cv::countNonZero(out.valid & demo.mask) < params.consistency_min_fraction * cv::countNonZero(demo.mask)) {
    out.valid.release();
    out.consistency_dropped = true;
  }
  return out;
}

// The flow to the live image moved back by `where` (so the object sits about where the demo saw
// it), turned into demo -> live flow: live pixel = where.demo_to_live * (p + flow(p)).
DemoLiveFlow flowFromLocation(const DemoKeyframe& demo, const cv::Mat& demo_gray, const cv::Mat& live_gray,
                              OpticalFlow& flow, const MatchParams& params, const ObjectLocation& where) {
  cv::Mat moved_back;
  cv::warpAffine(live_gray, moved_back, cv::Mat(where.demo_to_live), live_gray.size(),
                 cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_REPLICATE);
  DemoLiveFlow out = flowTo(demo, demo_gray, moved_back, flow, params);
  const cv::Matx23d& A = where.demo_to_live;
  for (int v = 0; v < out.flow.rows; ++v) {
    cv::Vec2f* f = out.flow.ptr<cv::Vec2f>(v);
    for (int u = 0; u < out.flow.cols; ++u) {
      const double x = u + f[u][0], y = v + f[u][1];
      f[u] = cv::Vec2f(static_cast<float>(A(0, 0) * x + A(0, 1) * y + A(0, 2) - u),
                       static_cast<float>(A(1, 0) * x + A(1, 1) * y + A(1, 2) - v));
    }
  }
  out.located = where;
  return out;
}

// `plain_lost`: the plain flow is already known to be lost, so any good match is worth a try
// (the followed colours then decide between the two flows). Otherwise only a clearly better
// place counts: where the object still roughly lies where the demo saw it (an occluding finger,
// a small turn), the flow does better on its own.
std::optional<ObjectLocation> usableLocation(const DemoKeyframe& demo, const cv::Mat& live_rgb,
                                             const MatchParams& params, bool plain_lost) {
  if (demo.view.rgb.empty()) return std::nullopt;
  std::optional<ObjectLocation> found = locateObject(demo.view.rgb, demo.mask, live_rgb, params.locator);
  if (!found || found->rms_colour_error >= params.locate_max_rms_error) return std::nullopt;
  if (plain_lost) return found;
  if (found->rms_colour_error >= 0.5 * found->rms_at_demo_position) return std::nullopt;
  const bool moved = std::hypot(found->offset_px.x, found->offset_px.y) > params.locate_min_shift_px ||
                     std::abs(found->turn_rad) * 180.0 / M_PI > params.locate_min_turn_deg;
  return moved ? found : std::nullopt;
}

}  // namespace

double followedColourError(const DemoKeyframe& demo, const cv::Mat& live_rgb, const cv::Mat& flow, const cv::Mat& valid) {
  if (demo.view.rgb.empty()) return 0.0;
  double sum = 0.0;
  int n = 0;
  const cv::Rect box = cv::boundingRect(demo.mask);
  for (int v = box.y; v < box.y + box.height; ++v)
    for (int u = box.x; u < box.x + box.width; ++u) {
      if (!demo.mask.at<std::uint8_t>(v, u) || (!valid.empty() && !valid.at<std::uint8_t>(v, u))) continue;
      const cv::Vec2f d = flow.at<cv::Vec2f>(v, u);
      const int x = static_cast<int>(std::lround(u + d[0])), y = static_cast<int>(std::lround(v + d[1]));
      if (x < 0 || y < 0 || x >= live_rgb.cols || y >= live_rgb.rows) continue;
      const cv::Vec3b a = demo.view.rgb.at<cv::Vec3b>(v, u), b = live_rgb.at<cv::Vec3b>(y, x);
      sum += std::sqrt(static_cast<double>((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                                           (a[2] - b[2]) * (a[2] - b[2])));
      ++n;
    }
  return n > 0 ? sum / n : HUGE_VAL;
}

DemoLiveFlow demoToLiveFlow(const DemoKeyframe& demo, const cv::Mat& demo_gray, const cv::Mat& live_rgb,
                            const cv::Mat& live_gray, OpticalFlow& flow, const MatchParams& params) {
  if (params.locate_object)
    if (const std::optional<ObjectLocation> where = usableLocation(demo, live_rgb, params, false))
      return flowFromLocation(demo, demo_gray, live_gray, flow, params, *where);
  DemoLiveFlow plain = flowTo(demo, demo_gray, live_gray, flow, params);
  if (!params.locate_when_lost || params.locate_object) return plain;
  // Lost: the check confirms too little, or what it confirms is another surface (the table
  // where the demo saw the block: consistent flow, wrong colours or texture).
  const FollowedVerdict plain_verdict =
      followedVerdict(demo, live_rgb, plain.flow, plain.valid, plain.consistency_dropped, params);
  plain.followed_colour_error = plain_verdict.raw_colour_error;
  plain.followed_lost = plain_verdict.lost;
  // Raw colours that disagree are worth a look elsewhere even when the invariant test passes:
  // the flow onto the bare table where the demo's block lay is consistent, its colours map onto
  // a uniform surface and the bent flow can make the prints correlate a little. The located
  // flow is then kept only when it is not lost and its print correlates better (lower badness),
  // so a recoloured block the plain flow follows keeps its flow.
  const bool raw_lost = plain_verdict.raw_colour_error > params.lost_colour_error;
  if (!plain_verdict.lost && !raw_lost) return plain;
  const std::optional<ObjectLocation> where = usableLocation(demo, live_rgb, params, true);
  if (!where) return plain;
  DemoLiveFlow located = flowFromLocation(demo, demo_gray, live_gray, flow, params, *where);
  const FollowedVerdict located_verdict =
      followedVerdict(demo, live_rgb, located.flow, located.valid, located.consistency_dropped, params);
  located.followed_colour_error = located_verdict.raw_colour_error;
  located.followed_lost = located_verdict.lost;
  if (!plain_verdict.lost) return !located_verdict.lost && located_verdict.badness < plain_verdict.badness ? located : plain;
  return !located_verdict.lost || located_verdict.badness < plain_verdict.badness ? located : plain;
}

FollowedVerdict followedVerdict(const DemoKeyframe& demo, const cv::Mat& live_rgb, const cv::Mat& flow, const cv::Mat& valid,
                                bool consistency_dropped, const MatchParams& params) {
  FollowedVerdict out;
  out.raw_colour_error = followedColourError(demo, live_rgb, flow, valid);
  if (!params.lost_test_invariant || demo.view.rgb.empty()) {
    out.lost = consistency_dropped || out.raw_colour_error > params.lost_colour_error;
    out.badness = out.raw_colour_error;
    return out;
  }
  // The demo's object pixels (those the check confirms) and the live colours the flow carries them to.
  const cv::Mat where = valid.empty() ? demo.mask : (demo.mask & valid);
  std::vector<Eigen::Vector3f> a, b;
  const cv::Rect box = cv::boundingRect(where);
  for (int v = box.y; v < box.y + box.height; ++v)
    for (int u = box.x; u < box.x + box.width; ++u) {
      if (!where.at<std::uint8_t>(v, u)) continue;
      const cv::Vec2f d = flow.at<cv::Vec2f>(v, u);
      const int x = static_cast<int>(std::lround(u + d[0])), y = static_cast<int>(std::lround(v + d[1]));
      if (x < 0 || y < 0 || x >= live_rgb.cols || y >= live_rgb.rows) continue;
      const cv::Vec3b p = demo.view.rgb.at<cv::Vec3b>(v, u), q = live_rgb.at<cv::Vec3b>(y, x);
      a.emplace_back(p[0], p[1], p[2]);
      b.emplace_back(q[0], q[1], q[2]);
    }
  Eigen::Matrix3Xf A(3, static_cast<Eigen::Index>(a.size())), B(3, static_cast<Eigen::Index>(b.size()));
  for (std::size_t i = 0; i < a.size(); ++i) {
    A.col(static_cast<Eigen::Index>(i)) = a[i];
    B.col(static_cast<Eigen::Index>(i)) = b[i];
  }
  const std::optional<ColourMapResult> map = fitColourMap(A, B);
  const std::optional<double> zncc = textureCorrelation(demo.view.rgb, live_rgb, flow, where);
  const double mapped = map ? map->mapped_error : HUGE_VAL;
  out.lost = consistency_dropped || mapped > params.lost_mapped_colour_error || (zncc && *zncc < params.lost_min_zncc);
  // Texture first (a correlation of 1 is the demo's print), colours after the map second.
  out.badness = 100.0 * (1.0 - zncc.value_or(0.0)) + mapped;
  return out;
}

namespace {

// The live observation checked against the demo and balanced to it when params say so.
Observation preparedLive(const DemoKeyframe& demo, const Observation& observed, const MatchParams& params) {
  checkRgbdView(rgbdView(observed), "live observation");
  if (observed.rgb.size() != demo.view.rgb.size())
    throw std::invalid_argument("live observation is " + std::to_string(observed.rgb.cols) + "x" +
                                std::to_string(observed.rgb.rows) + " but " + demo.label + " is " +
                                std::to_string(demo.view.rgb.cols) + "x" + std::to_string(demo.view.rgb.rows));
  const bool balance = params.balance_colours && !demo.view.rgb.empty();
  return balance ? balancedTo(observed, demo.view.rgb) : observed;
}

cv::Mat demoFlowInput(const DemoKeyframe& demo, const MatchParams& params) {
  return params.flatten_background_px >= 0 ? flattenBackground(demo.gray, demo.mask, params.flatten_background_px) : demo.gray;
}

// The second half of a match: correspondences along the flow and the RANSAC fit.
FrameMatch matchAlong(const DemoKeyframe& demo, const Observation& live, DemoLiveFlow f, const MatchParams& params) {
  FrameMatch m;
  m.flow = std::move(f.flow);
  m.flow_valid = std::move(f.valid);
  m.consistency_dropped = f.consistency_dropped;
  m.located = f.located;
  m.followed_colour_error = f.followed_colour_error;
  m.followed_lost = f.followed_lost;
  m.correspondences = findCorrespondences(demo.view, demo.mask, rgbdView(live), m.flow, m.flow_valid, params.correspondences);
  m.points_demo_tcp = (demo.T_tcp_cam.linear() * m.correspondences.points_demo_cam).colwise() + demo.T_tcp_cam.translation();
  m.points_live_tcp = (live.T_tcp_cam.linear() * m.correspondences.points_live_cam).colwise() + live.T_tcp_cam.translation();
  m.fit = fitRigidRansac(m.points_demo_tcp, m.points_live_tcp, params.ransac);
  return m;
}

}  // namespace

FrameMatch matchFrame(const DemoKeyframe& demo, const Observation& observed, OpticalFlow& flow,
                      const MatchParams& params) {
  const Observation live = preparedLive(demo, observed, params);
  DemoLiveFlow f = demoToLiveFlow(demo, demoFlowInput(demo, params), live.rgb, flowInputGray(live.rgb), flow, params);
  return matchAlong(demo, live, std::move(f), params);
}

FrameMatch matchFrameFrom(const DemoKeyframe& demo, const Observation& observed, OpticalFlow& flow,
                          const ObjectLocation& start, const MatchParams& params) {
  const Observation live = preparedLive(demo, observed, params);
  DemoLiveFlow f = flowFromLocation(demo, demoFlowInput(demo, params), flowInputGray(live.rgb), flow, params, start);
  const FollowedVerdict verdict = followedVerdict(demo, live.rgb, f.flow, f.valid, f.consistency_dropped, params);
  f.followed_colour_error = verdict.raw_colour_error;
  f.followed_lost = verdict.lost;
  return matchAlong(demo, live, std::move(f), params);
}

FrameMatch matchFrameByGeometry(const DemoKeyframe& demo, const Observation& observed, OpticalFlow& flow,
                                const MatchParams& params) {
  checkRgbdView(rgbdView(observed), "live observation");
  MatchParams p = params;
  // Locating the object first and the lost test compare colours: nothing here does.
  p.locate_object = p.locate_when_lost = false;
  const cv::Mat demo_shape = geometryImage(demo.view.depth_m);
  DemoLiveFlow f = demoToLiveFlow(demo, demo_shape, observed.rgb, geometryImage(observed.depth_m), flow, p);
  // Correspondences only where the shape has structure (near steps in depth): on a flat face
  // the flow is only what the smoothing carried in from the outline, and it biases the fit.
  cv::Mat gx, gy, magnitude;
  cv::Sobel(demo_shape, gx, CV_32F, 1, 0);
  cv::Sobel(demo_shape, gy, CV_32F, 0, 1);
  cv::magnitude(gx, gy, magnitude);
  cv::Mat structure = magnitude > 40.0f;
  cv::dilate(structure, structure, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(5, 5)));
  DemoKeyframe edges = demo;
  edges.mask = cv::Mat();  // a new image: assigning the expression would write into the demo's mask
  cv::bitwise_and(demo.mask, structure, edges.mask);
  // The outline is what this match follows: no erosion of the mask towards it.
  p.correspondences.mask_erosion_px = 0;
  return matchAlong(edges, observed, std::move(f), p);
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
