#include "servotree/types/camera_intrinsics.hpp"

#include <cmath>
#include <sstream>

namespace servotree::types {

std::string CameraIntrinsics::problem() const {
  std::ostringstream out;
  if (!(std::isfinite(fx) && fx > 0.0)) out << "fx must be a positive number, got " << fx;
  else if (!(std::isfinite(fy) && fy > 0.0)) out << "fy must be a positive number, got " << fy;
  else if (!std::isfinite(cx)) out << "cx must be finite, got " << cx;
  else if (!std::isfinite(cy)) out << "cy must be finite, got " << cy;
  else if (width <= 0) out << "width must be positive, got " << width;
  else if (height <= 0) out << "height must be positive, got " << height;
  return out.str();
}

bool operator==(const CameraIntrinsics& a, const CameraIntrinsics& b) {
  return a.fx == b.fx && a.fy == b.fy && a.cx == b.cx && a.cy == b.cy && a.width == b.width &&
         a.height == b.height;
}

}  // namespace servotree::types
