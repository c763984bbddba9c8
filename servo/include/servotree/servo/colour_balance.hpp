// Grey-world colour balance of a live view against a demonstration view. The servo's colour
// checks (a fit's inlier colours, whether a flow still follows the object, the reprojection
// distance) compare RGB values directly, so a scene-wide change of the light's intensity or tint
// reads as "another surface" and every fit is refused (docs/robustness.md). Scaling each live
// channel so that its mean over the whole image is the demo's undoes such a change; it does not
// undo a change of one object's colour, and a new table colour shifts the balance of the rest.
#pragma once

#include <string>

#include <opencv2/core.hpp>

#include "servotree/servo/observation.hpp"

namespace servotree::servo {

/// Per-channel gains (R, G, B) that bring the mean of `live_rgb` to the mean of `demo_rgb`,
/// each clamped to [1/4, 4] so that an almost black channel cannot blow up. Both CV_8UC3 of
/// the same size, else std::invalid_argument naming what is wrong.
cv::Vec3d greyWorldGains(const cv::Mat& live_rgb, const cv::Mat& demo_rgb);

/// `live` with its colour image scaled by greyWorldGains(live.rgb, demo_rgb) (saturating at
/// 255); depth, pose and the rest are shared with `live`, not copied.
Observation balancedTo(const Observation& live, const cv::Mat& demo_rgb);

/// The `--colour-balance` setting: "off" gives false, "grey_world" true (MatchParams::
/// balance_colours); anything else is std::invalid_argument naming the text and both choices.
bool parseColourBalance(const std::string& text);

}  // namespace servotree::servo
