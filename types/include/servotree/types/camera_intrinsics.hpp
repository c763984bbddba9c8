// Pinhole intrinsics of the wrist RGB-D camera, in pixels. The robot reports them with every
// observation; the demonstration store, the geometry and the controller use the same struct.
// Depth is registered to colour, so one set describes both images.
#pragma once

#include <string>

namespace servotree::types {

/// Pinhole model without distortion: the point (x, y, z) of the camera frame (z forward, metres)
/// is seen at u = fx * x / z + cx, v = fy * y / z + cy. Pixel centres are at integer coordinates.
struct CameraIntrinsics {
  double fx = 0.0;  ///< focal length along u, pixels
  double fy = 0.0;  ///< focal length along v, pixels
  double cx = 0.0;  ///< principal point, pixels
  double cy = 0.0;
  int width = 0;    ///< image size, pixels
  int height = 0;

  /// Empty when usable (positive focal lengths and image size, finite principal point), else a
  /// sentence naming the value that is wrong.
  std::string problem() const;
};

bool operator==(const CameraIntrinsics& a, const CameraIntrinsics& b);
inline bool operator!=(const CameraIntrinsics& a, const CameraIntrinsics& b) { return !(a == b); }

}  // namespace servotree::types
