// Is the wrist camera mounted as when the demonstrations were recorded? The gripper's fingers
// are fixed to the TCP and in the wrist camera's view, so the pixels they cover (the depth
// readings nearer than any table or block can be) are the same in every frame taken with the
// fingers as open, whatever the scene. A camera moved or turned on the hand (a knock, a poor
// hand-eye calibration) shifts them. The servo moves the TCP by what the camera sees through
// T_tcp_cam: with a wrong one it converges where the demo's camera was, not where its TCP was,
// and misses an insertion by millimetres. This check refuses before that.
#pragma once

#include <cstddef>
#include <string>

#include <opencv2/core.hpp>

namespace servotree::servo {

struct MountingCheckParams {
  // Depth readings nearer than this are the fingers (at the home pose the table and the blocks
  // are 25-45 cm away, the fingers 5-15 cm).
  double max_finger_depth_m = 0.18;
  // Fewer finger pixels than this in either view: nothing to compare (fingers out of view).
  std::size_t min_pixels = 40;
  // The demo's finger pixels where the live depth reads something farther (the fingers are
  // not there any more): at most this fraction of those the live image has a reading for.
  // Only the demo's silhouette is looked at, so something else near the camera (a tall post
  // beside the hand) does not count, and live pixels without a reading (a depth camera's
  // dropouts at the fingers' edges) are left out. The camera 6 mm and 2 degrees off leaves
  // 4-41 % of them uncovered in the simulation (scenes 300-311; the shift's direction decides),
  // the camera as mounted none.
  double max_uncovered_fraction = 0.02;
};

struct MountingCheck {
  std::size_t demo_pixels = 0, live_pixels = 0;  // finger pixels in each view
  double uncovered_fraction = 0.0;  // of the demo's finger pixels (with a live reading), those the live fingers leave
  double shift_px = 0.0;   // how far the live fingers lie from the demo's (phase correlation of the silhouettes), for the message
  double iou = 0.0;        // of the two finger silhouettes as they are
  bool compared = false;   // both views show enough of the fingers
  std::string problem;     // empty: consistent (or not compared); else what differs, for a person
  bool consistent() const { return problem.empty(); }
};

// Compares the finger silhouettes of a demo frame's depth and the live depth (CV_32FC1 metres,
// one size), both taken with the fingers equally open. Throws std::invalid_argument for images
// of other types or sizes.
MountingCheck checkCameraMounting(const cv::Mat& demo_depth_m, const cv::Mat& live_depth_m, const MountingCheckParams& params = {});

}  // namespace servotree::servo
