#include "servotree/servo/correspondences.hpp"

#include <algorithm>
#include <numeric>
#include <random>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace servotree::servo {

Correspondences findCorrespondences(const RgbdView& demo, const cv::Mat& demo_mask, const RgbdView& live,
                                    const cv::Mat& flow, const cv::Mat& valid_flow,
                                    const CorrespondenceParams& params) {
  checkRgbdView(demo, "findCorrespondences: demo view");
  checkRgbdView(live, "findCorrespondences: live view");
  const cv::Size demo_size = demo.rgb.size();
  if (demo_mask.type() != CV_8UC1 || demo_mask.size() != demo_size)
    throw std::invalid_argument("findCorrespondences: demo mask must be 8-bit 1-channel of the demo's size");
  if (flow.type() != CV_32FC2 || flow.size() != demo_size)
    throw std::invalid_argument("findCorrespondences: flow must be CV_32FC2 of the demo's size");
  if (!valid_flow.empty() && (valid_flow.type() != CV_8UC1 || valid_flow.size() != demo_size))
    throw std::invalid_argument("findCorrespondences: flow validity mask must be 8-bit 1-channel of the demo's size");

  cv::Mat mask = demo_mask;
  if (params.mask_erosion_px > 0) {
    // Into a new image: `mask` shares demo_mask's pixels, and eroding in place would shrink the
    // caller's mask a little more on every call.
    cv::Mat eroded;
    const int k = 2 * params.mask_erosion_px + 1;
    cv::erode(demo_mask, eroded, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(k, k)));
    mask = eroded;
  }

  struct Candidate {
    Eigen::Vector3d p_demo, p_live;
    Eigen::Vector3f c_demo, c_live;
    Eigen::Vector2f px_demo, px_live;
  };
  std::vector<Candidate> found;
  Correspondences out;
  for (int v = 0; v < demo_size.height; ++v) {
    const std::uint8_t* m = mask.ptr<std::uint8_t>(v);
    const std::uint8_t* ok = valid_flow.empty() ? nullptr : valid_flow.ptr<std::uint8_t>(v);
    const float* d = demo.depth_m.ptr<float>(v);
    const cv::Vec2f* f = flow.ptr<cv::Vec2f>(v);
    const cv::Vec3b* rgb = demo.rgb.ptr<cv::Vec3b>(v);
    for (int u = 0; u < demo_size.width; ++u) {
      if (m[u] != 255) continue;
      ++out.mask_pixels;
      if (ok && ok[u] == 0) continue;
      if (!params.depth.valid(d[u])) continue;
      const double lu = u + f[u][0], lv = v + f[u][1];
      const auto live_depth = sampleDepthBilinear(live.depth_m, lu, lv, params.depth);
      if (!live_depth) continue;
      const auto live_colour = sampleColourBilinear(live.rgb, lu, lv);
      Candidate c;
      c.p_demo = backProject(demo.intrinsics, u, v, d[u]);
      c.p_live = backProject(live.intrinsics, lu, lv, *live_depth);
      c.c_demo = Eigen::Vector3f(rgb[u][0], rgb[u][1], rgb[u][2]);
      c.c_live = *live_colour;
      c.px_demo = Eigen::Vector2f(u, v);
      c.px_live = Eigen::Vector2f(static_cast<float>(lu), static_cast<float>(lv));
      found.push_back(c);
    }
  }
  out.valid_before_thinning = found.size();

  std::vector<std::size_t> keep(found.size());
  std::iota(keep.begin(), keep.end(), 0);
  if (params.max_count > 0 && found.size() > params.max_count) {
    // Partial Fisher-Yates: a uniform seeded subset, then back in image order.
    std::mt19937_64 rng(params.seed);
    for (std::size_t i = 0; i < params.max_count; ++i) {
      std::uniform_int_distribution<std::size_t> pick(i, keep.size() - 1);
      std::swap(keep[i], keep[pick(rng)]);
    }
    keep.resize(params.max_count);
    std::sort(keep.begin(), keep.end());
  }
  const Eigen::Index n = static_cast<Eigen::Index>(keep.size());
  out.points_demo_cam.resize(3, n);
  out.points_live_cam.resize(3, n);
  out.colour_demo.resize(3, n);
  out.colour_live.resize(3, n);
  out.pixels_demo.resize(2, n);
  out.pixels_live.resize(2, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Candidate& c = found[keep[static_cast<std::size_t>(i)]];
    out.points_demo_cam.col(i) = c.p_demo;
    out.points_live_cam.col(i) = c.p_live;
    out.colour_demo.col(i) = c.c_demo;
    out.colour_live.col(i) = c.c_live;
    out.pixels_demo.col(i) = c.px_demo;
    out.pixels_live.col(i) = c.px_live;
  }
  return out;
}

}  // namespace servotree::servo
