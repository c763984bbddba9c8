// What a robot reports with every observe(): the shared observation and camera model of types/,
// which the servo library reads as it is.
#pragma once

#include "servotree/types/observation.hpp"

namespace servotree::robot {

using types::CameraIntrinsics;
using types::Observation;

}  // namespace servotree::robot
