// One picture of a world as it starts for a seed (`servotree sim snapshot`): the scene camera,
// or the wrist camera at the home pose (what demo selection compares) or with the arm put at a
// gripper-down TCP position; colour, the object-id mask or the depth. Optionally beside the
// same scene without its variations.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "servotree/sim/scene.hpp"

namespace servotree::sim {

/// The IK found no arm pose for the TCP position asked for; the message says why.
class UnreachableTcpError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

enum class SnapshotImage { kColour, kMask, kDepth };

struct SnapshotOptions {
  bool wrist = false;                      ///< the wrist camera instead of the scene camera
  SnapshotImage image = SnapshotImage::kColour;
  /// Picture size; 0 x 0: the scene's wrist camera size with `wrist`, 640 x 480 without.
  int width_px = 0, height_px = 0;
  std::optional<Eigen::Vector3d> p_tcp_m;  ///< with `wrist`: the arm put (by IK) at this gripper-down TCP position
  bool beside_nominal = false;             ///< the scene without its variations on the left, with them on the right
};

struct Snapshot {
  cv::Mat rgb;              ///< CV_8UC3, RGB order
  std::string gl_renderer;  ///< the GL renderer that drew it
};

/// The picture of `scene` as it starts for `seed`, the blocks settled for 0.25 s: colour as
/// rendered; the mask's ids scaled (x12) through the JET colour map; depth 0.1 m white to 0.6 m
/// black, no reading (0) red. Throws UnreachableTcpError when the IK cannot reach `p_tcp_m`,
/// RenderError when nothing can render.
Snapshot startPicture(const SceneSpec& scene, std::uint64_t seed, const SnapshotOptions& options);

/// startPicture(), and with `beside_nominal` the nominal scene's picture on the left of it with
/// a white gap of max(2, width / 64) pixels.
Snapshot takeSnapshot(const SceneSpec& scene, std::uint64_t seed, const SnapshotOptions& options);

}  // namespace servotree::sim
