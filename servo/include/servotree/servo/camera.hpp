// The wrist camera's pinhole intrinsics in the servo library: the shared type of types/, so the
// demo store, the geometry and the controller take what the robot reports as it is.
#pragma once

#include "servotree/types/camera_intrinsics.hpp"

namespace servotree::servo {

using types::CameraIntrinsics;

}  // namespace servotree::servo
