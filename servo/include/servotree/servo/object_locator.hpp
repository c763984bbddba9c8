// Where a demonstration's foreground object is in the live image, found by masked colour
// template matching. Optical flow follows motions of a few pixels to a few tens; a block the
// live view shows 100 pixels from where the demo saw it (another scene, another demo of the
// pool) is found this way first, and the flow then only has to do the rest.
#pragma once

#include <optional>

#include <opencv2/core.hpp>

namespace servotree::servo {

struct ObjectLocation {
  cv::Point2f offset_px;           // live position - demo position of the object (pixels)
  double rms_colour_error = 0.0;   // of the best match, per masked pixel and channel (0..255)
  double rms_at_demo_position = 0.0;  // the same where the demo saw the object (offset 0)
};

// The best placement of the demo's masked object (demo_rgb where demo_mask is 255, both of the
// live image's size) in `live_rgb`. nullopt when the mask is empty or covers more than half the
// image (nothing to find: the object fills the view). Images CV_8UC3, mask CV_8UC1.
std::optional<ObjectLocation> locateObject(const cv::Mat& demo_rgb, const cv::Mat& demo_mask, const cv::Mat& live_rgb);

}  // namespace servotree::servo
