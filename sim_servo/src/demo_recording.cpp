#include "servotree/sim_servo/demo_recording.hpp"

#include <memory>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>

#include "servotree/sim/camera.hpp"
#include "servotree/sim/take_off.hpp"

namespace servotree::sim_servo {
namespace {

constexpr int kSceneWidthPx = 480;
constexpr int kSidePx = 360;  // the video's height, and the wrist view's width

// Opens `file` and makes `options` write every recorded frame into it; the video is finished
// when `options` is gone.
void writeVideo(const std::string& file, const sim::SceneSpec& scene, sim::RecordOptions& options) {
  auto writer = std::make_shared<cv::VideoWriter>(file, cv::VideoWriter::fourcc('m', 'p', '4', 'v'),
                                                  scene.physics.control_rate_hz,
                                                  cv::Size(kSceneWidthPx + kSidePx, kSidePx));
  if (!writer->isOpened()) throw std::invalid_argument(file + ": cannot open the video for writing");
  options.on_frame = [writer, &scene](sim::SimRobot& robot, const sim::RecordedFrame& frame) {
    const sim::RenderedImages view = robot.renderer().render(robot.world(), sim::sceneView(scene, kSceneWidthPx, kSidePx));
    cv::Mat wrist, canvas(kSidePx, kSceneWidthPx + kSidePx, CV_8UC3);
    cv::resize(frame.observation.rgb, wrist, cv::Size(kSidePx, kSidePx), 0, 0, cv::INTER_NEAREST);
    view.rgb.copyTo(canvas(cv::Rect(0, 0, kSceneWidthPx, kSidePx)));
    wrist.copyTo(canvas(cv::Rect(kSceneWidthPx, 0, kSidePx, kSidePx)));
    cv::cvtColor(canvas, canvas, cv::COLOR_RGB2BGR);
    writer->write(canvas);
  };
}

}  // namespace

sim::Recording recordDemo(const sim::SceneSpec& scene, std::uint64_t seed, const std::string& object,
                          const DemoRecordingOptions& options,
                          const std::function<void(const std::vector<std::string>&)>& taking_off) {
  sim::RecordOptions record = options.record;
  if (!options.video.empty()) writeVideo(options.video, scene, record);
  const std::vector<std::string> above = sim::takeBlocksAboveOffFirst(record, scene, seed, object);
  if (taking_off) taking_off(above);
  return sim::recordExpertEpisode(scene, seed, object, record);
}

}  // namespace servotree::sim_servo
