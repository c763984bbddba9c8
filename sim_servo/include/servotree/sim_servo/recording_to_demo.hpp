// Converts a simulated expert recording (sim::Recording) into a servo::Demonstration, the one
// on-disk demo format (docs/demo-format.md), for `servotree record`, pools and the tests.
#pragma once

#include <string>

#include "servotree/servo/demo.hpp"
#include "servotree/sim/recorder.hpp"

namespace servotree::sim_servo {

/// Frames, poses, gripper commands and widths, parts, masks and servo targets, camera model;
/// keyframes by the format's rule (servo::markKeyframes) and at the end of every expert phase.
servo::Demonstration toDemonstration(const sim::Recording& rec, const std::string& name);

}  // namespace servotree::sim_servo
