// Converts a simulated expert recording (sim::Recording) into a servo::Demonstration, the one
// on-disk demo format (docs/demo-format.md), for `servotree record`, pools and the tests.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "servotree/servo/demo.hpp"
#include "servotree/servo/demo_set.hpp"
#include "servotree/sim/scene.hpp"
#include "servotree/sim/recorder.hpp"

namespace servotree::sim_servo {

/// Frames, poses, gripper commands and widths, parts, masks and servo targets, camera model;
/// keyframes by the format's rule (servo::markKeyframes) and at the end of every expert phase.
servo::Demonstration toDemonstration(const sim::Recording& rec, const std::string& name);

/// The expert's demonstrations in one scene, each recorded on first use and then kept (a
/// recording renders every frame and takes seconds), named "<block>_<seed>": what tests and
/// benchmarks servo against.
class ExpertDemos {
 public:
  explicit ExpertDemos(sim::SceneSpec scene) : scene_(std::move(scene)) {}
  /// Throws std::runtime_error naming the demo when the expert fails.
  const servo::Demonstration& demo(const std::string& block, std::uint64_t seed = 0);
  /// A pool of the demos of `blocks` at `seed`.
  servo::DemoSet pool(const std::vector<std::string>& blocks, std::uint64_t seed = 0);

 private:
  sim::SceneSpec scene_;
  std::map<std::string, servo::Demonstration> demos_;
};

}  // namespace servotree::sim_servo
