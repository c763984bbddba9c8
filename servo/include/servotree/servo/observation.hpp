// The robot's present state as the servo code reads it (wrist RGB-D frame and intrinsics, TCP
// pose, camera mounting, finger opening, whether the arm is at rest): the shared type of types/,
// filled by whatever robot API the caller has (servo/ depends on none).
#pragma once

#include "servotree/servo/rgbd_geometry.hpp"
#include "servotree/types/observation.hpp"

namespace servotree::servo {

using types::Observation;

/// The observation's registered RGB-D image with its intrinsics.
inline RgbdView rgbdView(const Observation& o) { return {o.rgb, o.depth_m, o.intrinsics}; }

}  // namespace servotree::servo
