// Where a demonstration's foreground object is in the live image, found by masked colour
// template matching over in-image turns. Optical flow follows motions of a few pixels to a few
// tens and small turns; a block the live view shows 60 pixels from where the demo saw it and
// turned by 30 degrees (another scene, another demo of the pool) is found this way first, and
// the flow then only has to do the rest.
#pragma once

#include <optional>

#include <opencv2/core.hpp>

namespace servotree::servo {

struct LocatorParams {
  // The turn search runs on images scaled by this (at least 8 pixels of object box kept); the
  // best place is then refined at full resolution near where the coarse search put it.
  double search_scale = 0.25;
  double max_turn_deg = 180.0;   // turns searched: [-max, max); 0 searches shifts only
  double turn_step_deg = 10.0;
};

struct ObjectLocation {
  // Demo pixel -> live pixel: the turn about the centre of the mask's bounding box, then the
  // shift. Apply as x_live = demo_to_live * (x, y, 1).
  cv::Matx23d demo_to_live = cv::Matx23d(1, 0, 0, 0, 1, 0);
  cv::Point2f offset_px;           // where the box centre moved (live - demo, pixels)
  double turn_rad = 0.0;           // in-image turn, counter-clockwise as the image is shown
  double rms_colour_error = 0.0;   // of the best match, per masked pixel and channel (0..255)
  double rms_at_demo_position = 0.0;  // the same where the demo saw the object (no move)
};

// The best placement of the demo's masked object (demo_rgb where demo_mask is 255, both of the
// live image's size) in `live_rgb`. nullopt when the mask is empty or covers more than half the
// image (nothing to find: the object fills the view). Images CV_8UC3, mask CV_8UC1.
std::optional<ObjectLocation> locateObject(const cv::Mat& demo_rgb, const cv::Mat& demo_mask, const cv::Mat& live_rgb,
                                           const LocatorParams& params = {});

}  // namespace servotree::servo
