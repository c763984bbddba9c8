#include "servotree/servo/fit_verification.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include "servotree/servo/rgbd_geometry.hpp"

namespace servotree::servo {

std::optional<ColourMapResult> fitColourMap(const Eigen::Matrix3Xf& demo, const Eigen::Matrix3Xf& live,
                                            const ColourMapParams& params) {
  const Eigen::Index count = demo.cols();
  if (count < 8 || live.cols() != count) return std::nullopt;
  const double n = static_cast<double>(count);
  ColourMapResult r;
  r.support = static_cast<std::size_t>(count);
  const Eigen::Vector3d mean_d = demo.cast<double>().rowwise().mean(), mean_l = live.cast<double>().rowwise().mean();
  const Eigen::Matrix3Xd d = demo.cast<double>().colwise() - mean_d, l = live.cast<double>().colwise() - mean_l;
  const Eigen::Vector3d var_d = d.cwiseProduct(d).rowwise().sum(), cov = d.cwiseProduct(l).rowwise().sum();
  for (int k = 0; k < 3; ++k) {
    // A flat channel has nothing to regress on: it maps by the ratio of its means.
    double g = std::sqrt(var_d[k] / n) < params.min_channel_std ? (mean_d[k] > 1.0 ? mean_l[k] / mean_d[k] : 1.0)
                                                                  : cov[k] / var_d[k];
    g = std::clamp(g, 1.0 / params.max_gain, params.max_gain);
    r.gain[k] = g;
    r.offset[k] = mean_l[k] - g * mean_d[k];
  }
  const Eigen::Matrix3Xd D = demo.cast<double>(), L = live.cast<double>();
  r.raw_error = (D - L).colwise().norm().mean();
  r.mapped_error = ((r.gain.asDiagonal() * D).colwise() + r.offset - L).colwise().norm().mean();
  return r;
}

std::optional<ColourMapResult> fitColourMap(const FrameMatch& match, bool use_inliers, const ColourMapParams& params) {
  const Correspondences& c = match.correspondences;
  const bool inliers = use_inliers && match.fit && match.fit.fit->inlier_count > 0;
  std::vector<Eigen::Index> used;
  for (std::size_t i = 0; i < c.size(); ++i)
    if (!inliers || match.fit.fit->inliers[i]) used.push_back(static_cast<Eigen::Index>(i));
  Eigen::Matrix3Xf demo(3, static_cast<Eigen::Index>(used.size())), live(3, static_cast<Eigen::Index>(used.size()));
  for (std::size_t k = 0; k < used.size(); ++k) {
    demo.col(static_cast<Eigen::Index>(k)) = c.colour_demo.col(used[k]);
    live.col(static_cast<Eigen::Index>(k)) = c.colour_live.col(used[k]);
  }
  return fitColourMap(demo, live, params);
}

namespace {

// Grey (CV_32F) of an RGB image.
cv::Mat greyOf(const cv::Mat& rgb) {
  cv::Mat grey;
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  grey.convertTo(grey, CV_32F);
  return grey;
}

// Gaussian blur of `image` over the pixels of `weight` (0/1, CV_32F) only, normalised by the
// blurred weight: what lies outside the object (the table, whose contrast against a recoloured
// block flips) does not leak into the object's band-pass.
cv::Mat maskedBlur(const cv::Mat& image, const cv::Mat& weight, double sigma) {
  cv::Mat num, den;
  cv::GaussianBlur(image.mul(weight), num, cv::Size(), sigma);
  cv::GaussianBlur(weight, den, cv::Size(), sigma);
  return num / cv::max(den, 1e-6);
}

}  // namespace

std::optional<double> textureCorrelation(const cv::Mat& demo_rgb, const cv::Mat& live_rgb, const cv::Mat& flow,
                                         const cv::Mat& where, const TextureParams& params) {
  if (demo_rgb.empty() || live_rgb.empty() || flow.empty() || where.empty()) return std::nullopt;
  // Eroded into an image of its own: `where` is often the keyframe's mask, which must not shrink.
  cv::Mat inside;
  if (params.erosion_px > 0) {
    const int k = 2 * params.erosion_px + 1;
    cv::erode(where, inside, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(k, k)));
  } else {
    inside = where;
  }
  // The live grey warped into the demo view first, so both band-passes see the same pixels.
  const cv::Mat demo_grey = greyOf(demo_rgb), live_grey = greyOf(live_rgb);
  cv::Mat map(flow.size(), CV_32FC2);
  for (int v = 0; v < flow.rows; ++v)
    for (int u = 0; u < flow.cols; ++u) {
      const cv::Vec2f f = flow.at<cv::Vec2f>(v, u);
      map.at<cv::Vec2f>(v, u) = cv::Vec2f(u + f[0], v + f[1]);
    }
  cv::Mat warped_grey;
  cv::remap(live_grey, warped_grey, map, cv::noArray(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(-1));
  cv::Mat weight;
  cv::Mat((where > 0) & (warped_grey >= 0)).convertTo(weight, CV_32F, 1.0 / 255.0);
  const cv::Mat demo_bp = maskedBlur(demo_grey, weight, params.sigma_fine_px) - maskedBlur(demo_grey, weight, params.sigma_coarse_px);
  const cv::Mat warped = maskedBlur(warped_grey, weight, params.sigma_fine_px) - maskedBlur(warped_grey, weight, params.sigma_coarse_px);
  double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
  std::size_t n = 0;
  for (int v = 0; v < inside.rows; ++v)
    for (int u = 0; u < inside.cols; ++u) {
      if (!inside.at<std::uint8_t>(v, u) || weight.at<float>(v, u) == 0.0f) continue;
      const double b = warped.at<float>(v, u);
      const double a = demo_bp.at<float>(v, u);
      sa += a, sb += b, saa += a * a, sbb += b * b, sab += a * b;
      ++n;
    }
  if (n < 16) return std::nullopt;
  const double N = static_cast<double>(n);
  const double va = saa - sa * sa / N, vb = sbb - sb * sb / N, cab = sab - sa * sb / N;
  // A band-passed standard deviation under a quarter of a grey level is no texture at all.
  if (va < N * 0.0625 || vb < N * 0.0625) return std::nullopt;
  return cab / std::sqrt(va * vb);
}

cv::Mat inlierPixelMask(const FrameMatch& match, cv::Size size) {
  if (!match.fit) return cv::Mat();
  cv::Mat m(size, CV_8UC1, cv::Scalar(0));
  const Correspondences& c = match.correspondences;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (!match.fit.fit->inliers[i]) continue;
    const int u = static_cast<int>(c.pixels_demo(0, static_cast<Eigen::Index>(i)));
    const int v = static_cast<int>(c.pixels_demo(1, static_cast<Eigen::Index>(i)));
    if (u >= 0 && v >= 0 && u < size.width && v < size.height) m.at<std::uint8_t>(v, u) = 255;
  }
  cv::dilate(m, m, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
  return m;
}

std::optional<ShapeAgreement> shapeAgreement(const DemoKeyframe& demo, const Observation& live,
                                             const Eigen::Isometry3d& A, const ShapeParams& params) {
  const cv::Mat& mask = demo.mask;
  if (mask.empty() || demo.view.depth_m.empty() || live.depth_m.empty()) return std::nullopt;
  const auto kernel = [](int r) { return cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * r + 1, 2 * r + 1)); };
  cv::Mat inside, near, far;
  cv::erode(mask, inside, kernel(params.ring_inner_px));
  cv::dilate(mask, near, kernel(params.ring_inner_px));
  cv::dilate(mask, far, kernel(params.ring_outer_px));
  const cv::Mat ring = far & ~near;

  // The object's nearest depth in the demo: ring pixels well in front of it are not its surroundings.
  double nearest = HUGE_VAL;
  for (int v = 0; v < mask.rows; ++v)
    for (int u = 0; u < mask.cols; ++u) {
      const float d = demo.view.depth_m.at<float>(v, u);
      if (mask.at<std::uint8_t>(v, u) && d > 0.0f && std::isfinite(d)) nearest = std::min(nearest, static_cast<double>(d));
    }
  if (!std::isfinite(nearest)) return std::nullopt;

  // Demo camera -> live camera: through the demo TCP, the fitted motion, the live TCP.
  const Eigen::Isometry3d T = live.T_tcp_cam.inverse() * A * demo.T_tcp_cam;
  const cv::Rect box = cv::boundingRect(far);
  const int stride = std::max(1, params.stride_px);
  struct Moved {
    int part;  // 0 inside, 1 ring
    int lu, lv;
    double z;
  };
  std::vector<Moved> moved;
  // The moved object's own depth in the live image (a z-buffer of its points, each splatted
  // over 3x3 pixels against holes): from another viewpoint the object hides some of its own
  // sides and some of the table around it, which is no disagreement.
  cv::Mat object_z(live.depth_m.size(), CV_32F, cv::Scalar(std::numeric_limits<float>::infinity()));
  for (int v = box.y; v < box.y + box.height; v += stride)
    for (int u = box.x; u < box.x + box.width; u += stride) {
      const int part = mask.at<std::uint8_t>(v, u) ? (inside.at<std::uint8_t>(v, u) ? 0 : -2)
                                                   : ring.at<std::uint8_t>(v, u) ? 1 : -1;
      if (part == -1) continue;
      const float d = demo.view.depth_m.at<float>(v, u);
      if (!(d > 0.0f) || !std::isfinite(d)) continue;
      if (part == 1 && d < nearest - params.in_front_margin_m) continue;
      const Eigen::Vector3d p = T * backProject(demo.view.intrinsics, u, v, d);
      const std::optional<Eigen::Vector2d> px = project(live.intrinsics, p);
      if (!px) continue;
      const int lu = static_cast<int>(std::lround((*px)[0])), lv = static_cast<int>(std::lround((*px)[1]));
      if (part != 1)  // the whole mask (its outline too) is the object's surface
        for (int dv = -1; dv <= 1; ++dv)
          for (int du = -1; du <= 1; ++du) {
            const int x = lu + du, y = lv + dv;
            if (x < 0 || y < 0 || x >= object_z.cols || y >= object_z.rows) continue;
            float& z = object_z.at<float>(y, x);
            z = std::min(z, static_cast<float>(p.z()));
          }
      if (part >= 0) moved.push_back({part, lu, lv, p.z()});
    }
  std::size_t agree[2] = {0, 0}, seen[2] = {0, 0}, closer[2] = {0, 0}, farther[2] = {0, 0};
  const int r = std::max(0, params.window_px);
  // The moved object's top: its nearest point to the live camera.
  double top_z = HUGE_VAL;
  for (const Moved& m : moved)
    if (m.part == 0) top_z = std::min(top_z, m.z);
  const auto fallsAway = [&](const Moved& m, double live_z) {
    return params.surroundings_drop_m > 0.0 && m.part == 1 && std::isfinite(top_z) &&
           m.z - top_z >= params.surroundings_drop_m && live_z - top_z >= params.surroundings_drop_m;
  };
  for (const Moved& m : moved) {
    if (m.lu < 0 || m.lv < 0 || m.lu >= live.depth_m.cols || m.lv >= live.depth_m.rows) continue;
    const double tol = std::max(params.tolerance_m, params.tolerance_rel * m.z);
    // The live depth nearest the moved point's within the window: a fit a pixel off at the
    // object's outline (where depth jumps) is no disagreement.
    float ld = 0.0f;
    for (int dv = -r; dv <= r; ++dv)
      for (int du = -r; du <= r; ++du) {
        const int x = m.lu + du, y = m.lv + dv;
        if (x < 0 || y < 0 || x >= live.depth_m.cols || y >= live.depth_m.rows) continue;
        const float d = live.depth_m.at<float>(y, x);
        if (d > 0.0f && std::isfinite(d) && (ld == 0.0f || std::abs(d - m.z) < std::abs(ld - m.z))) ld = d;
      }
    if (ld == 0.0f) continue;
    if (fallsAway(m, ld)) {
      ++seen[m.part];
      ++agree[m.part];
      continue;
    }
    if (ld < m.z - tol) {
      // Something in front of where the point should be: the object itself (it hides the point
      // from this viewpoint) is no disagreement; anything else (the table a block's height
      // higher than the fit says, another object where the demo saw table) is.
      const float oz = object_z.at<float>(m.lv, m.lu);
      if (std::isfinite(oz) && std::abs(ld - oz) <= tol) continue;
      ++seen[m.part];
      ++closer[m.part];
      continue;
    }
    ++seen[m.part];
    if (ld <= m.z + tol) ++agree[m.part];
    else ++farther[m.part];
  }
  if (seen[0] == 0 || seen[1] == 0) return std::nullopt;
  ShapeAgreement s;
  s.inside = static_cast<double>(agree[0]) / static_cast<double>(seen[0]);
  s.ring = static_cast<double>(agree[1]) / static_cast<double>(seen[1]);
  s.inside_support = seen[0];
  s.inside_closer = closer[0];
  s.inside_farther = farther[0];
  s.ring_closer = closer[1];
  s.ring_farther = farther[1];
  s.ring_support = seen[1];
  return s;
}

FitVerification verifyFit(const DemoKeyframe& demo, const Observation& live, const FrameMatch& match,
                          const FitVerificationParams& params) {
  FitVerification out;
  if (!match.fit) {
    out.problem = "no fit";
    return out;
  }
  std::ostringstream why;
  out.colour = fitColourMap(match, true, params.colour_map);
  if (out.colour) {
    if (params.max_mapped_colour_error > 0.0 && out.colour->mapped_error > params.max_mapped_colour_error)
      why << "inliers' colour error after the colour map " << out.colour->mapped_error << " above "
          << params.max_mapped_colour_error;
  }
  if (why.str().empty() && params.min_zncc > -1.0) {
    const cv::Mat where = inlierPixelMask(match, demo.view.rgb.size());
    out.zncc = textureCorrelation(demo.view.rgb, live.rgb, match.flow, where, params.texture);
    // No texture on either side (a plain object, a fully blurred view) decides nothing.
    if (out.zncc && *out.zncc < params.min_zncc)
      why << "inliers' texture correlation (ZNCC) " << *out.zncc << " below " << params.min_zncc;
  }
  if (why.str().empty() && params.min_shape_agreement > 0.0) {
    out.shape = shapeAgreement(demo, live, match.fit.fit->T_dst_src, params.shape);
    if (out.shape && out.shape->score() < params.min_shape_agreement)
      why << "shape disagrees with the live depth (inside " << out.shape->inside << ", ring " << out.shape->ring
          << ", below " << params.min_shape_agreement << "; of " << out.shape->inside_support << " inside "
          << out.shape->inside_closer << " nearer, " << out.shape->inside_farther << " farther; of "
          << out.shape->ring_support << " around " << out.shape->ring_closer << " nearer, " << out.shape->ring_farther
          << " farther)";
  }
  out.problem = why.str();
  return out;
}

}  // namespace servotree::servo
