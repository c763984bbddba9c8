// The camera variations' image noise (internal to sim/): what a real wrist camera adds to the
// exact rendering. Applied by the renderer to views that ask for it (CameraView::noise).
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>

#include "servotree/robot/observation.hpp"
#include "servotree/sim/scene.hpp"

namespace servotree::sim::detail {

/// Blurs and then adds Gaussian noise to `rgb` (CV_8UC3), and puts the D435-like depth noise
/// on `depth_m`, as `noise` asks; drawn from the world's seed and step count, so each frame
/// of an episode has its own noise and a rerun the same.
void applyImageNoise(cv::Mat& rgb, cv::Mat& depth_m, const robot::CameraIntrinsics& intrinsics,
                     const ImageNoiseSpec& noise, std::uint64_t world_seed, std::uint64_t step);

}  // namespace servotree::sim::detail
