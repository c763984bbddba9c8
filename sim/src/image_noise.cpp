#include "image_noise.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "servotree/sim/camera.hpp"
#include "servotree/sim/rng.hpp"
#include "servotree/util/seed_mix.hpp"

namespace servotree::sim::detail {

void applyImageNoise(cv::Mat& rgb, cv::Mat& depth_m, const robot::CameraIntrinsics& intrinsics,
                     const ImageNoiseSpec& noise, std::uint64_t world_seed, std::uint64_t step) {
  // Streams of their own, apart from SimRobot's --depth-noise stream (seed * 1000003 + step).
  const std::uint64_t frame = util::spreadSeed(world_seed) ^ (step * 0xD1B54A32D192ED03ull);
  if (noise.blur_sigma_px > 0) cv::GaussianBlur(rgb, rgb, cv::Size(0, 0), noise.blur_sigma_px);
  if (noise.rgb_sigma > 0) {
    Rng rng(frame ^ 0x5bd1e995ull);
    for (int v = 0; v < rgb.rows; ++v) {
      auto* row = rgb.ptr<std::uint8_t>(v);
      for (int u = 0; u < rgb.cols * 3; ++u) {
        const double x = row[u] + noise.rgb_sigma * rng.normal();
        row[u] = static_cast<std::uint8_t>(std::clamp(std::lround(x), 0L, 255L));
      }
    }
  }
  if (noise.depth_d435) {
    DepthNoiseSpec d435;
    d435.enabled = true;
    applyDepthNoise(depth_m, intrinsics, d435, frame ^ 0x27d4eb2full);
  }
}

}  // namespace servotree::sim::detail
