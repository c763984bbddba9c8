// Conversion of an RGB frame into the single-channel 8-bit image the dense optical-flow
// backends work on, so that demo frames can be converted once and cached (see demo_set.hpp).
#pragma once

#include <opencv2/core.hpp>

namespace servotree::servo {

// Grey-level image (CV_8UC1) of an RGB image (CV_8UC3, R, G, B order); a CV_8UC1 input is
// returned as is (shared data). Throws std::invalid_argument for other types.
cv::Mat flowInputGray(const cv::Mat& rgb);

// The shape of the scene as a grey image (CV_8UC1) from metric depth (CV_32FC1, 0 or NaN: no
// reading): the depth against the mean and spread of its neighbourhood, as flowInputGray does
// with grey levels. Steps in depth (an object's outline on the table, a hole's rim) stand out;
// flat and evenly sloping surfaces are mid-grey. Light, colour and print play no part, so
// the flow on it follows the geometry alone. Throws std::invalid_argument for another type.
cv::Mat geometryImage(const cv::Mat& depth_m);

// `gray` with every pixel farther than margin_px from the mask's foreground (255) set to the
// foreground's mean grey level. Flow from such a demo image is driven by the object alone
// instead of being pulled towards the background's motion. Throws std::invalid_argument for
// types or sizes that do not match (CV_8UC1 both).
cv::Mat flattenBackground(const cv::Mat& gray, const cv::Mat& mask, int margin_px);

}  // namespace servotree::servo
