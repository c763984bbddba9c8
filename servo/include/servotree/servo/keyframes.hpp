// Keyframes of a demonstration (FlowControl's rule): the start and end, the frames on both
// sides of every gripper command change, and the slowest frame of each motion segment. Only
// some are servoed to (the start of a part and the frames just before a grasp or release); the
// others are reached by replaying the recorded TCP motion. Also the per-keyframe threshold.
#pragma once

#include <string>
#include <vector>

#include "servotree/servo/demo.hpp"

namespace servotree::servo {

// Indices of the keyframes of demo.frames by the rule above, ascending. A segment's slowest
// frame (lowest TCP speed, central differences) is added when the segment has interior frames.
std::vector<std::size_t> extractKeyframes(const Demonstration& demo);

// Sets DemoFrame::keyframe from extractKeyframes (all other flags cleared).
void markKeyframes(Demonstration& demo);

// Frames of the part, ascending. Throws std::invalid_argument if the part has no frame.
std::vector<std::size_t> partFrames(const Demonstration& demo, const std::string& part);

// True for the frame just before a gripper command change (the next frame's command differs).
bool isBeforeGripperChange(const Demonstration& demo, std::size_t frame);

// The loss threshold at a grasp or a release (about 1.5 mm): the tightest tolerance a keyframe
// has, and the one that is never relaxed.
inline constexpr double kTightKeyframeLoss = 0.15;

struct ThresholdParams {
  double tight = kTightKeyframeLoss;  // loss threshold at a grasp/release
  double loose = 1.0;      // far from one
  double near_m = 0.02;    // TCP path length to the next gripper change counted as "at" it
  double far_m = 0.10;     // path length from which the loose threshold applies
};

// Threshold for servoing to `frame`: tight within near_m (TCP path length) of the next gripper
// change, loose beyond far_m or when no change follows, linear in between.
double keyframeThreshold(const Demonstration& demo, std::size_t frame, const ThresholdParams& params = {});

}  // namespace servotree::servo
