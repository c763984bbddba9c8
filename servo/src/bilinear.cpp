#include "servotree/servo/bilinear.hpp"

#include <algorithm>
#include <cmath>

namespace servotree::servo {

namespace {

// Integer corner and fractional weights; at the last row/column the corner is moved one back
// with weight 1 on the far side, so exact border positions are still sampled.
struct Corner {
  int u0, v0;
  double a, b;  // weights of the +1 neighbour in u and v
};

Corner corner(const cv::Mat& image, double u, double v) {
  int u0 = static_cast<int>(std::floor(u));
  int v0 = static_cast<int>(std::floor(v));
  if (u0 >= image.cols - 1) u0 = std::max(0, image.cols - 2);
  if (v0 >= image.rows - 1) v0 = std::max(0, image.rows - 2);
  return {u0, v0, u - u0, v - v0};
}

}  // namespace

bool insideForBilinear(const cv::Mat& image, double u, double v) {
  return image.cols >= 2 && image.rows >= 2 && u >= 0.0 && v >= 0.0 && u <= image.cols - 1 &&
         v <= image.rows - 1;
}

std::optional<double> sampleDepthBilinear(const cv::Mat& depth_m, double u, double v,
                                          const DepthLimits& limits) {
  if (!insideForBilinear(depth_m, u, v)) return std::nullopt;
  const Corner c = corner(depth_m, u, v);
  const double w[4] = {(1 - c.a) * (1 - c.b), c.a * (1 - c.b), (1 - c.a) * c.b, c.a * c.b};
  const double d[4] = {depth_m.at<float>(c.v0, c.u0), depth_m.at<float>(c.v0, c.u0 + 1),
                       depth_m.at<float>(c.v0 + 1, c.u0), depth_m.at<float>(c.v0 + 1, c.u0 + 1)};
  double sum = 0.0, lo = HUGE_VAL, hi = -HUGE_VAL;
  for (int i = 0; i < 4; ++i) {
    if (w[i] <= 1e-12) continue;  // a neighbour that does not contribute may be missing
    if (!limits.valid(d[i])) return std::nullopt;
    sum += w[i] * d[i];
    lo = std::min(lo, d[i]);
    hi = std::max(hi, d[i]);
  }
  if (hi - lo > limits.max_spread_m) return std::nullopt;
  return sum;
}

namespace {
/// Bilinear interpolation of an N-channel pixel of type Pixel (colour or flow) at (u, v).
template <typename Pixel, int N>
std::optional<Eigen::Matrix<float, N, 1>> sampleChannelsBilinear(const cv::Mat& image, double u, double v) {
  if (!insideForBilinear(image, u, v)) return std::nullopt;
  const Corner c = corner(image, u, v);
  const float a = static_cast<float>(c.a), b = static_cast<float>(c.b);
  const Pixel& p00 = image.at<Pixel>(c.v0, c.u0);
  const Pixel& p10 = image.at<Pixel>(c.v0, c.u0 + 1);
  const Pixel& p01 = image.at<Pixel>(c.v0 + 1, c.u0);
  const Pixel& p11 = image.at<Pixel>(c.v0 + 1, c.u0 + 1);
  Eigen::Matrix<float, N, 1> out;
  for (int k = 0; k < N; ++k)
    out[k] = (1 - a) * (1 - b) * p00[k] + a * (1 - b) * p10[k] + (1 - a) * b * p01[k] + a * b * p11[k];
  return out;
}
}  // namespace

std::optional<Eigen::Vector3f> sampleColourBilinear(const cv::Mat& rgb, double u, double v) {
  return sampleChannelsBilinear<cv::Vec3b, 3>(rgb, u, v);
}

std::optional<Eigen::Vector2f> sampleFlowBilinear(const cv::Mat& flow, double u, double v) {
  return sampleChannelsBilinear<cv::Vec2f, 2>(flow, u, v);
}

}  // namespace servotree::servo
