// Headless OpenGL 3.3 core renderer through EGL (Mesa llvmpipe on a CPU, the GPU where present):
// draws a World from a pinhole camera into RGB, metric depth and object-id mask images.
// One Renderer owns one GL context; use it from one thread.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <opencv2/core.hpp>
#include <stdexcept>
#include <vector>

#include "servotree/robot/observation.hpp"
#include "servotree/sim/visual.hpp"

namespace servotree::sim {

class World;

/// Thrown when no EGL display/context can be created or a GL resource fails, with the reason.
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Variations for robustness experiments; defaults render the scene file as written.
struct RenderOptions {
  double light_intensity_scale = 1.0;
  std::optional<Eigen::Vector3d> light_direction;  ///< replaces every scene light's direction
  double ambient_scale = 1.0;
  std::optional<Eigen::Vector3d> background;  ///< replaces the scene background colour
};

struct RenderedImages {
  cv::Mat rgb;      ///< CV_8UC3, RGB order, row 0 at the top
  cv::Mat depth_m;  ///< CV_32FC1, depth along the optical axis; 0 where nothing was hit
  cv::Mat mask;     ///< CV_16UC1, ObjectId of the surface seen at each pixel
};

/// Camera looking along +z of its optical frame (x right, y down), posed in the base frame.
struct CameraView {
  robot::CameraIntrinsics intrinsics;
  Eigen::Isometry3d T_base_cam = Eigen::Isometry3d::Identity();
  double near_m = 0.02;
  double far_m = 4.0;
  /// Camera noise put on the rendered images (the camera variations; none by default), drawn
  /// per frame from the world's seed and step count: the same episode gives the same noise.
  ImageNoiseSpec noise;
};

/// D435-like depth camera intrinsics at a resolution: fx = fy = fx_per_width * width,
/// principal point at the image centre.
robot::CameraIntrinsics d435Intrinsics(int width_px, int height_px, double fx_per_width = 0.961);

class Renderer {
 public:
  /// Creates the EGL context (device platform first, then Mesa surfaceless) and uploads the
  /// world's meshes. Throws RenderError naming what failed when no EGL device can be opened.
  explicit Renderer(const World& world, const RenderOptions& options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  RenderedImages render(const World& world, const CameraView& view);
  void setOptions(const RenderOptions& options);
  /// "llvmpipe (LLVM 15.0.6, 256 bits)" or the GPU's name.
  std::string glRenderer() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace servotree::sim
