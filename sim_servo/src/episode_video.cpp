#include "servotree/sim_servo/episode_video.hpp"

#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "servotree/sim/camera.hpp"

namespace servotree::sim_servo {

namespace {
constexpr int kSceneWidthPx = 480;
constexpr int kSidePx = 360;  // the frame's height, and the wrist view's width
}  // namespace

EpisodeVideo::EpisodeVideo(const std::string& file, double frames_per_s) {
  writer_.open(file, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), frames_per_s,
               cv::Size(kSceneWidthPx + kSidePx, kSidePx));
  if (!writer_.isOpened()) throw std::invalid_argument("--video " + file + ": cannot open for writing");
}

void EpisodeVideo::addFrame(const sim::World& world, sim::SimRobot& robot, const cv::Mat& wrist_rgb) {
  const sim::RenderedImages view = robot.renderer().render(world, sim::sceneView(world.scene(), kSceneWidthPx, kSidePx));
  cv::Mat wrist, canvas(kSidePx, kSceneWidthPx + kSidePx, CV_8UC3);
  cv::resize(wrist_rgb, wrist, cv::Size(kSidePx, kSidePx), 0, 0, cv::INTER_NEAREST);
  view.rgb.copyTo(canvas(cv::Rect(0, 0, kSceneWidthPx, kSidePx)));
  wrist.copyTo(canvas(cv::Rect(kSceneWidthPx, 0, kSidePx, kSidePx)));
  cv::cvtColor(canvas, canvas, cv::COLOR_RGB2BGR);
  writer_.write(canvas);
}

EpisodeRecorder::EpisodeRecorder(const std::string& file, double control_rate_hz)
    : video_(file, control_rate_hz), control_rate_hz_(control_rate_hz) {}

void EpisodeRecorder::afterTick(const sim::World& world, sim::SimRobot& robot) {
  if (world.time() <= last_frame_s_ + 0.5 / control_rate_hz_) return;
  last_frame_s_ = world.time();
  video_.addFrame(world, robot, robot.renderWrist().rgb);
}

}  // namespace servotree::sim_servo
