// The video of a simulated episode: the scene camera and the wrist camera side by side, one
// frame every other control period, as MP4.
#pragma once

#include <string>

#include <opencv2/videoio.hpp>

#include "servotree/sim/sim_robot.hpp"
#include "servotree/sim/world.hpp"

namespace servotree::sim_servo {

class EpisodeVideo {
 public:
  /// Throws std::invalid_argument naming `file` when it cannot be opened for writing.
  EpisodeVideo(const std::string& file, double control_rate_hz);
  /// Adds a frame when half a control period has passed since the last one.
  void afterTick(const sim::World& world, sim::SimRobot& robot);

 private:
  cv::VideoWriter writer_;
  double control_rate_hz_;
  double last_frame_s_ = -1;
};

}  // namespace servotree::sim_servo
