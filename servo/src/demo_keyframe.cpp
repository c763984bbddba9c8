#include "servotree/servo/demo_keyframe.hpp"

#include <stdexcept>

#include "servotree/servo/flow_image.hpp"

namespace servotree::servo {

DemoKeyframe DemoKeyframe::fromDemo(const Demonstration& demo, std::size_t frame, const cv::Mat& gray) {
  const std::string label = "demo '" + demo.name + "' frame " + std::to_string(frame);
  if (frame >= demo.frames.size())
    throw std::invalid_argument(label + ": no such frame (the demo has " + std::to_string(demo.frames.size()) + ")");
  const DemoFrame& f = demo.frames[frame];
  if (f.rgb.empty() || f.depth_m.empty() || f.mask.empty())
    throw std::invalid_argument(label + ": images are not loaded");
  DemoKeyframe k;
  k.view = {f.rgb, f.depth_m, demo.intrinsics};
  checkRgbdView(k.view, label);
  if (f.mask.type() != CV_8UC1 || f.mask.size() != f.rgb.size())
    throw std::invalid_argument(label + ": mask must be 8-bit 1-channel of the image's size");
  k.mask = f.mask;
  k.gray = gray.empty() ? flowInputGray(f.rgb) : gray;
  if (k.gray.size() != f.rgb.size()) throw std::invalid_argument(label + ": cached grey image has the wrong size");
  k.T_base_tcp = f.T_base_tcp;
  k.T_tcp_cam = demo.T_tcp_cam;
  k.label = label;
  return k;
}

}  // namespace servotree::servo
