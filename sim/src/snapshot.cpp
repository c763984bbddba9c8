#include "servotree/sim/snapshot.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "servotree/robot/pose.hpp"
#include "servotree/sim/camera.hpp"
#include "servotree/sim/ik.hpp"
#include "servotree/sim/renderer.hpp"
#include "servotree/sim/variations.hpp"
#include "servotree/sim/world.hpp"

namespace servotree::sim {

namespace {

SnapshotOptions withSize(const SceneSpec& scene, SnapshotOptions options) {
  if (options.width_px <= 0 || options.height_px <= 0) {
    options.width_px = options.wrist ? scene.wrist_camera.width_px : 640;
    options.height_px = options.wrist ? scene.wrist_camera.height_px : 480;
  }
  return options;
}

cv::Mat depthPicture(const cv::Mat& depth_m) {
  cv::Mat gray, rgb;
  depth_m.convertTo(gray, CV_8U, -255.0 / 0.5, 255.0 * 0.6 / 0.5);
  cv::cvtColor(gray, rgb, cv::COLOR_GRAY2RGB);
  rgb.setTo(cv::Scalar(220, 30, 30), depth_m <= 0);
  return rgb;
}

cv::Mat maskPicture(const cv::Mat& mask) {
  cv::Mat scaled, rgb;
  mask.convertTo(scaled, CV_8U, 12.0);
  cv::applyColorMap(scaled, rgb, cv::COLORMAP_JET);
  cv::cvtColor(rgb, rgb, cv::COLOR_BGR2RGB);
  return rgb;
}

}  // namespace

Snapshot startPicture(const SceneSpec& scene, std::uint64_t seed, const SnapshotOptions& asked) {
  const SnapshotOptions options = withSize(scene, asked);
  World world(scene, seed);
  world.stepFor(0.25);  // let the blocks settle
  if (options.p_tcp_m) {
    const IkResult ik = solveIk(robot::gripperDownPose(*options.p_tcp_m, scene.home.yaw_rad), world.jointPositions());
    if (!ik.q) throw UnreachableTcpError(ik.message);
    world.resetArm(*ik.q);
  }
  Renderer renderer(world);
  Snapshot snapshot;
  snapshot.gl_renderer = renderer.glRenderer();
  const CameraView view =
      options.wrist ? wristView(world.scene().wrist_camera, world.T_base_tcp(), options.width_px, options.height_px)
                    : sceneView(world.scene(), options.width_px, options.height_px);
  const RenderedImages images = renderer.render(world, view);
  switch (options.image) {
    case SnapshotImage::kDepth: snapshot.rgb = depthPicture(images.depth_m); break;
    case SnapshotImage::kMask: snapshot.rgb = maskPicture(images.mask); break;
    case SnapshotImage::kColour: snapshot.rgb = images.rgb; break;
  }
  return snapshot;
}

Snapshot takeSnapshot(const SceneSpec& scene, std::uint64_t seed, const SnapshotOptions& asked) {
  const SnapshotOptions options = withSize(scene, asked);
  Snapshot snapshot = startPicture(scene, seed, options);
  if (!options.beside_nominal) return snapshot;
  const Snapshot nominal = startPicture(nominalScene(scene), seed, options);
  const int width = options.width_px, height = options.height_px;
  const int gap = std::max(2, width / 64);
  cv::Mat canvas(height, 2 * width + gap, CV_8UC3, cv::Scalar(255, 255, 255));
  nominal.rgb.copyTo(canvas(cv::Rect(0, 0, width, height)));
  snapshot.rgb.copyTo(canvas(cv::Rect(width + gap, 0, width, height)));
  snapshot.rgb = canvas;
  snapshot.gl_renderer = nominal.gl_renderer;
  return snapshot;
}

}  // namespace servotree::sim
