#include "servotree/sim_servo/recording_to_demo.hpp"

#include <stdexcept>

#include "servotree/servo/keyframes.hpp"

namespace servotree::sim_servo {

servo::Demonstration toDemonstration(const sim::Recording& rec, const std::string& name) {
  servo::Demonstration demo;
  demo.name = name;
  demo.task = rec.scene;
  demo.scene_seed = rec.seed;
  demo.target_object = rec.object;
  demo.intrinsics = rec.intrinsics;
  demo.T_tcp_cam = rec.T_tcp_cam;
  for (const sim::RecordedFrame& f : rec.frames) {
    servo::DemoFrame d;
    d.T_base_tcp = f.observation.T_base_tcp;
    d.gripper_command = f.gripper_close_command ? servo::GripperCommand::kClose : servo::GripperCommand::kOpen;
    d.gripper_width_m = f.observation.gripper_width_m;
    d.part = f.part;
    d.rgb = f.observation.rgb;
    d.depth_m = f.observation.depth_m;
    d.mask = f.foreground_mask;
    d.mask_anchor = f.mask_shows_place ? servo::MaskAnchor::Place : servo::MaskAnchor::Object;
    d.servo_target = f.servo_target;
    demo.frames.push_back(std::move(d));
  }
  servo::markKeyframes(demo);  // the format's one keyframe rule (servo/keyframes.hpp)
  // And the expert's own waypoints (where a phase ends): a replay that skipped the end of the
  // lift would carry the block in a straight line from the table to above the hole, through
  // the box's wall when the block lay near it.
  for (std::size_t i = 0; i + 1 < rec.frames.size(); ++i)
    if (rec.frames[i].phase != rec.frames[i + 1].phase) demo.frames[i].keyframe = true;
  return demo;
}

const servo::Demonstration& ExpertDemos::demo(const std::string& block, std::uint64_t seed) {
  const std::string name = block + "_" + std::to_string(seed);
  if (auto it = demos_.find(name); it != demos_.end()) return it->second;
  const sim::Recording rec = sim::recordExpertEpisode(scene_, seed, block);
  if (!rec.result.success) throw std::runtime_error("the expert failed to record " + name + ": " + rec.result.failure);
  return demos_.emplace(name, toDemonstration(rec, name)).first->second;
}

servo::DemoSet ExpertDemos::pool(const std::vector<std::string>& blocks, std::uint64_t seed) {
  std::vector<servo::Demonstration> demos;
  for (const std::string& b : blocks) demos.push_back(demo(b, seed));
  return servo::DemoSet::fromDemonstrations(std::move(demos));
}

}  // namespace servotree::sim_servo
