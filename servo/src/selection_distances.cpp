#include "servotree/servo/selection_distances.hpp"

#include <stdexcept>

#include <opencv2/imgproc.hpp>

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

}  // namespace servotree::servo
