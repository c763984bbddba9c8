#include "servotree/sim_servo/demo_recording.hpp"

#include <memory>

#include "servotree/sim/take_off.hpp"
#include "servotree/sim_servo/episode_video.hpp"

namespace servotree::sim_servo {
namespace {

// Makes `options` write every recorded frame into the video at `file`; the video is finished
// when `options` is gone.
void writeVideo(const std::string& file, const sim::SceneSpec& scene, sim::RecordOptions& options) {
  auto video = std::make_shared<EpisodeVideo>(file, scene.physics.control_rate_hz);
  options.on_frame = [video](sim::SimRobot& robot, const sim::RecordedFrame& frame) {
    video->addFrame(robot.world(), robot, frame.observation.rgb);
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
