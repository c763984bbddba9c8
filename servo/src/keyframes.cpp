#include "servotree/servo/keyframes.hpp"

#include <algorithm>
#include <limits>
#include <set>
#include <stdexcept>

namespace servotree::servo {

namespace {

double distance_m(const DemoFrame& a, const DemoFrame& b) {
  return (a.T_base_tcp.translation() - b.T_base_tcp.translation()).norm();
}

}  // namespace

bool isBeforeGripperChange(const Demonstration& demo, std::size_t frame) {
  return frame + 1 < demo.frames.size() &&
         demo.frames[frame + 1].gripper_command != demo.frames[frame].gripper_command;
}

std::vector<std::size_t> extractKeyframes(const Demonstration& demo) {
  const std::size_t n = demo.frames.size();
  if (n == 0) return {};
  std::set<std::size_t> keys{0, n - 1};
  std::vector<std::size_t> boundaries{0};
  for (std::size_t i = 1; i < n; ++i)
    if (demo.frames[i].gripper_command != demo.frames[i - 1].gripper_command) {
      keys.insert(i - 1);
      keys.insert(i);
      boundaries.push_back(i - 1);
      boundaries.push_back(i);
    }
  boundaries.push_back(n - 1);
  // Segments run between consecutive boundaries; a pause in a segment (the slowest frame) is
  // where the demonstrator aligned something, so it is kept.
  for (std::size_t b = 0; b + 1 < boundaries.size(); ++b) {
    const std::size_t first = boundaries[b], last = boundaries[b + 1];
    if (last <= first + 1) continue;
    std::size_t slowest = first + 1;
    double slowest_speed = std::numeric_limits<double>::infinity();
    for (std::size_t i = first + 1; i < last; ++i) {
      const double speed = distance_m(demo.frames[i - 1], demo.frames[i + 1]);
      if (speed < slowest_speed) {
        slowest_speed = speed;
        slowest = i;
      }
    }
    keys.insert(slowest);
  }
  return {keys.begin(), keys.end()};
}

void markKeyframes(Demonstration& demo) {
  for (DemoFrame& f : demo.frames) f.keyframe = false;
  for (std::size_t i : extractKeyframes(demo)) demo.frames[i].keyframe = true;
}

std::vector<std::size_t> partFrames(const Demonstration& demo, const std::string& part) {
  std::vector<std::size_t> frames;
  for (std::size_t i = 0; i < demo.frames.size(); ++i)
    if (demo.frames[i].part == part) frames.push_back(i);
  if (frames.empty()) {
    std::set<std::string> parts;
    for (const DemoFrame& f : demo.frames) parts.insert(f.part);
    std::string list;
    for (const std::string& p : parts) list += (list.empty() ? "" : ", ") + p;
    throw std::invalid_argument("demo '" + demo.name + "' has no part '" + part + "' (parts: " + list + ")");
  }
  return frames;
}

double keyframeThreshold(const Demonstration& demo, std::size_t frame, const ThresholdParams& params) {
  if (frame >= demo.frames.size())
    throw std::invalid_argument("keyframeThreshold: frame " + std::to_string(frame) + " out of range");
  double path_m = 0.0;
  for (std::size_t i = frame; i < demo.frames.size(); ++i) {
    if (i > frame) path_m += distance_m(demo.frames[i - 1], demo.frames[i]);
    if (isBeforeGripperChange(demo, i)) {
      if (path_m <= params.near_m) return params.tight;
      if (path_m >= params.far_m) return params.loose;
      const double t = (path_m - params.near_m) / (params.far_m - params.near_m);
      return params.tight + t * (params.loose - params.tight);
    }
  }
  return params.loose;
}

}  // namespace servotree::servo
