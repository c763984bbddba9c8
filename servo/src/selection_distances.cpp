#include "servotree/servo/selection_distances.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "servotree/servo/bilinear.hpp"

namespace servotree::servo {

namespace {

// Indices of the pairs within outlier_m after the fit; empty without a fit.
std::vector<Eigen::Index> keptPairs(const FrameMatch& match, double outlier_m) {
  std::vector<Eigen::Index> kept;
  if (!match.fit) return kept;
  const Eigen::Isometry3d& T = match.fit.fit->T_dst_src;
  const Eigen::ArrayXd residual =
      ((T.linear() * match.points_demo_tcp).colwise() + T.translation() - match.points_live_tcp).colwise().norm().transpose().array();
  for (Eigen::Index i = 0; i < residual.size(); ++i)
    if (residual[i] <= outlier_m) kept.push_back(i);
  return kept;
}

DistanceValue noFit(const FrameMatch& match) {
  DistanceValue d;
  d.note = std::string("no fit (") + toString(match.fit.reason) + "): " + match.fit.message;
  return d;
}

// Mean of `per_pair(i)` over the pairs within `outlier_m` after the fit (D_PQ and D_CQ differ only
// in what they measure per pair).
template <typename PerPair>
DistanceValue meanOverKeptPairs(const FrameMatch& match, double outlier_m, PerPair per_pair) {
  if (!match.fit) return noFit(match);
  const std::vector<Eigen::Index> kept = keptPairs(match, outlier_m);
  DistanceValue d;
  if (kept.empty()) {
    d.note = "no pair within the outlier distance after the fit";
    return d;
  }
  double sum = 0.0;
  for (Eigen::Index i : kept) sum += per_pair(i);
  d.value = sum / static_cast<double>(kept.size());
  d.support = kept.size();
  return d;
}

}  // namespace

DistanceValue pointQualityDistance(const FrameMatch& match, double outlier_m) {
  return meanOverKeptPairs(match, outlier_m, [&](Eigen::Index i) {
    const Eigen::Isometry3d& T = match.fit.fit->T_dst_src;
    return (T * Eigen::Vector3d(match.points_demo_tcp.col(i)) - match.points_live_tcp.col(i)).norm();
  });
}

DistanceValue colourQualityDistance(const FrameMatch& match, double outlier_m) {
  const Correspondences& c = match.correspondences;
  return meanOverKeptPairs(match, outlier_m, [&](Eigen::Index i) {
    return static_cast<double>((c.colour_demo.col(i) - c.colour_live.col(i)).cast<double>().norm());
  });
}

DistanceValue reprojectionDistance(const DemoKeyframe& demo, const Observation& live, const cv::Mat& flow,
                                   cv::Mat* warped_out) {
  const cv::Size size = demo.view.rgb.size();
  if (flow.type() != CV_32FC2 || flow.size() != size)
    throw std::invalid_argument("reprojectionDistance: flow must be CV_32FC2 of " + demo.label + "'s size");
  if (live.rgb.type() != CV_8UC3 || live.rgb.size() != size)
    throw std::invalid_argument("reprojectionDistance: live rgb must be 8-bit RGB of " + demo.label + "'s size");
  cv::Mat map(size, CV_32FC2);
  for (int v = 0; v < size.height; ++v) {
    const cv::Vec2f* f = flow.ptr<cv::Vec2f>(v);
    cv::Vec2f* m = map.ptr<cv::Vec2f>(v);
    for (int u = 0; u < size.width; ++u) m[u] = cv::Vec2f(u + f[u][0], v + f[u][1]);
  }
  cv::Mat warped;
  cv::remap(live.rgb, warped, map, cv::noArray(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(0, 0, 0));
  DistanceValue d;
  double sum = 0.0;
  for (int v = 0; v < size.height; ++v) {
    const std::uint8_t* mask = demo.mask.ptr<std::uint8_t>(v);
    const cv::Vec3b* a = warped.ptr<cv::Vec3b>(v);
    const cv::Vec3b* b = demo.view.rgb.ptr<cv::Vec3b>(v);
    for (int u = 0; u < size.width; ++u) {
      if (mask[u] != 255) continue;
      const double dr = a[u][0] - b[u][0], dg = a[u][1] - b[u][1], db = a[u][2] - b[u][2];
      sum += std::sqrt(dr * dr + dg * dg + db * db);
      ++d.support;
    }
  }
  if (warped_out) *warped_out = warped;
  if (d.support == 0) {
    d.note = demo.label + " has an empty foreground mask";
    return d;
  }
  d.value = sum / static_cast<double>(d.support);
  return d;
}

std::string RobustDistance::summary() const {
  char buf[200];
  std::snprintf(buf, sizeof buf, "raw %.1f, mapped %.1f, zncc %.2f, shape %.2f/%.2f, footprint %.2f%s",
                colour ? colour->raw_error : -1.0, colour ? colour->mapped_error : -1.0, zncc.value_or(-9.0),
                shape ? shape->inside : -1.0, shape ? shape->ring : -1.0, footprint_similarity.value_or(-1.0),
                relocated ? " (found by shape)" : "");
  return buf;
}

RobustDistance robustDistance(const DemoKeyframe& demo, const Observation& live, const FrameMatch& match,
                              const RobustDistanceParams& params, const std::vector<LiveObject>* live_objects) {
  RobustDistance out;
  if (!match.fit) {
    out.value = noFit(match);
    return out;
  }
  // Foreground pixels whose flow lands in the live image, and the colours it lands on.
  const cv::Mat& flow = match.flow;
  std::vector<Eigen::Vector3f> a, b;
  for (int v = 0; v < demo.mask.rows; ++v)
    for (int u = 0; u < demo.mask.cols; ++u) {
      if (demo.mask.at<std::uint8_t>(v, u) != 255) continue;
      const cv::Vec2f f = flow.at<cv::Vec2f>(v, u);
      const std::optional<Eigen::Vector3f> q = sampleColourBilinear(live.rgb, u + f[0], v + f[1]);
      if (!q) continue;
      const cv::Vec3b p = demo.view.rgb.at<cv::Vec3b>(v, u);
      a.emplace_back(p[0], p[1], p[2]);
      b.push_back(*q);
    }
  Eigen::Matrix3Xf A(3, static_cast<Eigen::Index>(a.size())), B(3, static_cast<Eigen::Index>(b.size()));
  for (std::size_t i = 0; i < a.size(); ++i) {
    A.col(static_cast<Eigen::Index>(i)) = a[i];
    B.col(static_cast<Eigen::Index>(i)) = b[i];
  }
  out.colour = fitColourMap(A, B, params.colour_map);
  out.zncc = textureCorrelation(demo.view.rgb, live.rgb, flow, demo.mask, params.texture);
  out.shape = shapeAgreement(demo, live, match.fit.fit->T_dst_src, params.shape);
  if (!out.colour) {
    out.value.note = "fewer than 8 foreground pixels land in the live image";
    return out;
  }
  out.value.value = params.w_raw * std::min(out.colour->raw_error, params.raw_cap) +
                    params.w_mapped * out.colour->mapped_error + params.w_texture * (1.0 - std::max(0.0, out.zncc.value_or(0.0))) +
                    params.w_shape * (1.0 - (out.shape ? out.shape->score() : 0.0));
  // No object seen at all (no table plane found, an empty table): the footprints cannot judge.
  if (live_objects && !live_objects->empty()) {
    if (const std::optional<Footprint> demo_footprint = demoFootprint(demo, params.footprint)) {
      const Eigen::Vector3d there = fittedObjectCentre(demo, live, *demo_footprint, match.fit.fit->T_dst_src);
      const LiveObject* object = liveObjectNear(*live_objects, there, params.footprint_near_m);
      out.footprint_similarity = object ? compareFootprints(*demo_footprint, object->footprint, params.footprint).similarity() : 0.0;
      if (object) out.live_footprint = object->footprint;
      // Servoing there cannot end in a grasp of the demo's object: the bare table where a block
      // lay, or something that would not pass where the demo's object went (a distractor).
      if (!object) {
        out.value.value = std::numeric_limits<double>::infinity();
        out.value.note = "no object stands where the fit puts the demo's object (the bare table)";
      } else if (!fitsWhereTheDemosWent(object->footprint, *demo_footprint, params.footprint)) {
        out.value.value = std::numeric_limits<double>::infinity();
        out.value.note = "the object where the fit puts the demo's is larger than it: it would not pass where the demo's went";
      } else {
        out.value.value += params.w_footprint * (1.0 - *out.footprint_similarity);
      }
    }
  }
  out.value.support = out.colour->support;
  return out;
}

}  // namespace servotree::servo
