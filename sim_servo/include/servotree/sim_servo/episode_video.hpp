// The video of a simulated episode or recording, for a person to watch: the scene camera and the
// wrist camera side by side, as MP4.
#pragma once

#include <string>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include "servotree/sim/sim_robot.hpp"
#include "servotree/sim/world.hpp"

namespace servotree::sim_servo {

class EpisodeVideo {
 public:
  /// Throws std::invalid_argument naming `file` when it cannot be opened for writing.
  EpisodeVideo(const std::string& file, double frames_per_s);
  /// One frame: the scene camera rendered now beside `wrist_rgb` (RGB, any size).
  void addFrame(const sim::World& world, sim::SimRobot& robot, const cv::Mat& wrist_rgb);

 private:
  cv::VideoWriter writer_;
};

/// An episode's video: a frame every other control period, the wrist view rendered for it.
class EpisodeRecorder {
 public:
  EpisodeRecorder(const std::string& file, double control_rate_hz);
  /// Adds a frame when half a control period has passed since the last one.
  void afterTick(const sim::World& world, sim::SimRobot& robot);

 private:
  EpisodeVideo video_;
  double control_rate_hz_;
  double last_frame_s_ = -1;
};

}  // namespace servotree::sim_servo
