// The scripted expert's success rates over a range of seeds (`servotree sim expert`), physics
// only (no rendering), each episode in a fresh world: one block per episode (scattered scenes),
// or every block in one episode taken top-down (the tower scene).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "servotree/sim/scene.hpp"

namespace servotree::sim {

/// How often something succeeded over a number of episodes.
struct SuccessRate {
  std::string label;  ///< the block's name, or what was counted
  int successes = 0;
  std::uint64_t episodes = 0;
  double percent() const { return episodes ? 100.0 * successes / static_cast<double>(episodes) : 0.0; }
  /// The bar every rate of `sim expert` has to reach: 95 %.
  bool good() const { return percent() >= 95.0; }
};

/// One block the expert did not insert.
struct ExpertFailure {
  std::uint64_t seed = 0;
  std::string block;
  int position = -1;  ///< unstacking: the block's place in the order taken (0: the first); -1 otherwise
  std::string reason;
};

struct ExpertRates {
  std::vector<SuccessRate> per_block;      ///< one per block, in the scene's (or the given) order
  std::vector<SuccessRate> per_position;   ///< unstacking: the k-th block taken; empty otherwise
  std::optional<SuccessRate> per_episode;  ///< unstacking: every block inserted
  std::vector<ExpertFailure> failures;     ///< in the order they happened
  double wall_s = 0;                       ///< the episodes' wall time, worlds included
  int episodes = 0;

  double meanWallSeconds() const { return wall_s / episodes; }
  /// Every block's rate, and unstacking the episode's, reach 95 %.
  bool good() const;
};

/// One block per episode in a fresh world for each of `seeds` seeds from `first`: the success
/// rate per block of `objects`. `on_block`, when given, is called as each block's rate is
/// complete, with the failures of that block (so a long run can be reported as it goes).
ExpertRates expertSeparate(const SceneSpec& scene, const std::vector<std::string>& objects, std::uint64_t first,
                           std::uint64_t seeds,
                           const std::function<void(const SuccessRate&, const std::vector<ExpertFailure>&)>&
                               on_block = {});

/// Every block in one episode per seed, taken top-down by their true heights: the success rate
/// per block, per position in the stack and per episode (every block inserted).
ExpertRates expertUnstack(const SceneSpec& scene, std::uint64_t first, std::uint64_t seeds);

}  // namespace servotree::sim
