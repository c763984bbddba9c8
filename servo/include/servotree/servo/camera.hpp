// Pinhole camera intrinsics of the wrist RGB-D camera (pixels), shared by the demo store, the
// geometry and the controller. Depth images are registered to the colour image, so one set of
// intrinsics describes both.
#pragma once

#include <string>

namespace servotree::servo {

// Pinhole model: pixel (u, v) of a point (x, y, z) in the camera frame (z forward, metres) is
// u = fx * x / z + cx, v = fy * y / z + cy. Pixel centres are at integer coordinates.
struct CameraIntrinsics {
  double fx = 0.0;
  double fy = 0.0;
  double cx = 0.0;
  double cy = 0.0;
  int width = 0;
  int height = 0;

  // Empty when the intrinsics are usable (positive focal lengths and image size, finite
  // principal point), else a sentence saying which value is wrong.
  std::string problem() const;
};

bool operator==(const CameraIntrinsics& a, const CameraIntrinsics& b);
inline bool operator!=(const CameraIntrinsics& a, const CameraIntrinsics& b) { return !(a == b); }

}  // namespace servotree::servo
