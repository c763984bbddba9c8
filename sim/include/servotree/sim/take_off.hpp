// Taking a tower apart down to one block before recording it: in a tower scene the expert first
// takes the blocks above the recorded one off (top first, each into its own hole, unrecorded) and
// goes back to the home pose, so the demonstration shows its block at the level where it lies once
// they are gone. `servotree record` and its pools use it; a scattered scene has nothing to take off.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "servotree/robot/robot.hpp"
#include "servotree/sim/recorder.hpp"
#include "servotree/sim/scene.hpp"
#include "servotree/sim/sim_robot.hpp"

namespace servotree::sim {

/// The blocks an expert takes off before recording `object` at `seed`, top first: in a tower
/// scene the blocks stacked above it (from the seeded placement); none in a scattered scene.
/// Throws SceneError for an unknown block.
std::vector<std::string> blocksAbove(const SceneSpec& scene, std::uint64_t seed, const std::string& object);

/// The expert failed on a block it was taking off before the recording, or could not go back to
/// the home pose after it.
struct TakeOffFailed : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Takes `blocks` off, top first, each into its own hole, then goes back to the pose the episode
/// started at: every demo starts at the scene's home pose, where GoHome brings the live robot
/// before it selects, so first frames compare like with like. Throws TakeOffFailed naming the
/// block (or the way home) that failed.
void takeOff(SimRobot& robot, const std::vector<std::string>& blocks);

/// Makes a recording with `options` start by taking blocksAbove() off (options.before_recording,
/// takeOff()); when that fails, the recording throws TakeOffFailed. Returns the blocks, none when
/// there is nothing to take off (and `options` is left as it was).
std::vector<std::string> takeBlocksAboveOffFirst(RecordOptions& options, const SceneSpec& scene, std::uint64_t seed,
                                                 const std::string& object);

/// Advances until the last command is reached, blocked or faulted, or `max_periods` control
/// periods have passed; `periods` counts the advances.
robot::MotionReport advanceUntilSettled(SimRobot& robot, int max_periods, int& periods);

}  // namespace servotree::sim
