#include "servotree/sim/take_off.hpp"

#include <algorithm>

#include "servotree/sim/expert.hpp"
#include "servotree/sim/placement.hpp"

namespace servotree::sim {
namespace {

// Far more than the way back from the box to the home pose takes at the default speed (about
// 3 s, 60 control periods).
constexpr int kMaxPeriodsToHome = 400;

}  // namespace

std::vector<std::string> blocksAbove(const SceneSpec& scene, std::uint64_t seed, const std::string& object) {
  const int target = scene.blockIndex(object);
  if (scene.placement.mode != PlacementMode::kTower) return {};
  // One stack: every block whose centre lies higher is on top of this one.
  const std::vector<Eigen::Isometry3d> poses = drawBlockPoses(scene, seed);
  std::vector<int> above;
  for (int b = 0; b < static_cast<int>(poses.size()); ++b)
    if (poses[b].translation().z() > poses[target].translation().z()) above.push_back(b);
  std::sort(above.begin(), above.end(),
            [&poses](int a, int b) { return poses[a].translation().z() > poses[b].translation().z(); });
  std::vector<std::string> names;
  for (const int b : above) names.push_back(scene.blocks[b].name);
  return names;
}

void takeOff(SimRobot& robot, const std::vector<std::string>& blocks) {
  const Eigen::Isometry3d T_base_home = robot.world().T_base_tcp();
  const SequenceResult taken = runSequence(robot, blocks);
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    const EpisodeResult& r = taken.results[k];
    if (!r.success)
      throw TakeOffFailed("taking " + blocks[k] + " off first: " +
                          (r.failure.empty() ? std::string("it did not end in its hole") : r.failure));
  }
  const robot::CommandResult home = robot.commandTcp(robot::TcpTarget::fullPose(T_base_home));
  if (!home) throw TakeOffFailed("back to the home pose after the take-off: " + home.error);
  int periods = 0;
  const robot::MotionReport report = advanceUntilSettled(robot, kMaxPeriodsToHome, periods);
  if (report.state != robot::MotionState::kReached)
    throw TakeOffFailed("back to the home pose after the take-off: robot " + std::string(robot::toString(report.state)) +
                        (report.message.empty() ? "" : ": " + report.message));
}

std::vector<std::string> takeBlocksAboveOffFirst(RecordOptions& options, const SceneSpec& scene, std::uint64_t seed,
                                                 const std::string& object) {
  std::vector<std::string> above = blocksAbove(scene, seed, object);
  if (!above.empty()) options.before_recording = [above](SimRobot& robot) { takeOff(robot, above); };
  return above;
}

robot::MotionReport advanceUntilSettled(SimRobot& robot, int max_periods, int& periods) {
  robot::MotionReport report;
  for (int i = 0; i < max_periods; ++i) {
    report = robot.advance();
    ++periods;
    if (report.state != robot::MotionState::kMoving) break;
  }
  return report;
}

}  // namespace servotree::sim
