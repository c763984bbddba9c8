// One demonstration as `servotree record --object NAME --seed N` records it: the scripted
// expert's episode (after taking the blocks above off, in a tower scene), optionally with a video
// for a person to watch. Saving it is toDemonstration() and servo::saveDemonstration().
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "servotree/sim/recorder.hpp"
#include "servotree/sim/scene.hpp"

namespace servotree::sim_servo {

struct DemoRecordingOptions {
  sim::RecordOptions record;  ///< resolution, depth noise, expert
  /// When not empty, an MP4 written as it records: the scene camera and the recorded wrist view
  /// side by side, one frame per control period.
  std::string video;
};

/// Records the expert on `object` at `seed`. `taking_off`, when set, is told the blocks taken off
/// first (sim::blocksAbove(), none in a scattered scene) before the expert starts. Throws
/// std::invalid_argument naming the video when it cannot be opened, and what
/// sim::recordExpertEpisode() throws (sim::TakeOffFailed among them).
sim::Recording recordDemo(const sim::SceneSpec& scene, std::uint64_t seed, const std::string& object,
                          const DemoRecordingOptions& options,
                          const std::function<void(const std::vector<std::string>&)>& taking_off = {});

}  // namespace servotree::sim_servo
