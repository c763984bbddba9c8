#include "servotree/servo/flow_consistency.hpp"

#include <stdexcept>

#include "servotree/servo/bilinear.hpp"

namespace servotree::servo {

cv::Mat flowConsistencyMask(const cv::Mat& forward, const cv::Mat& backward,
                            const FlowConsistencyParams& params) {
  if (forward.type() != CV_32FC2 || backward.type() != CV_32FC2)
    throw std::invalid_argument("flowConsistencyMask: forward and backward flow must be CV_32FC2");
  if (forward.size() != backward.size())
    throw std::invalid_argument("flowConsistencyMask: forward flow is " + std::to_string(forward.cols) + "x" +
                                std::to_string(forward.rows) + " but backward flow is " +
                                std::to_string(backward.cols) + "x" + std::to_string(backward.rows));
  cv::Mat mask(forward.size(), CV_8UC1, cv::Scalar(0));
  for (int v = 0; v < forward.rows; ++v) {
    const cv::Vec2f* f = forward.ptr<cv::Vec2f>(v);
    std::uint8_t* out = mask.ptr<std::uint8_t>(v);
    for (int u = 0; u < forward.cols; ++u) {
      const auto b = sampleFlowBilinear(backward, u + f[u][0], v + f[u][1]);
      if (!b) continue;  // leaves the live image
      const Eigen::Vector2f fv(f[u][0], f[u][1]);
      const double error = (fv + *b).norm();
      if (error <= params.max_error_px + params.relative * (fv.norm() + b->norm())) out[u] = 255;
    }
  }
  return mask;
}

}  // namespace servotree::servo
