#include "servotree/sim/expert_rates.hpp"

#include <chrono>

#include "servotree/sim/expert.hpp"
#include "servotree/sim/sim_robot.hpp"
#include "servotree/sim/world.hpp"

namespace servotree::sim {

namespace {

// One physics-only episode (a fresh world for `seed`, no rendering): returns what `run` returns
// for the world and its robot and adds the episode's wall time to `rates`.
template <typename Run>
auto timedEpisode(const SceneSpec& scene, std::uint64_t seed, ExpertRates& rates, Run run) {
  const auto t0 = std::chrono::steady_clock::now();
  World world(scene, seed);
  SimRobotOptions options;
  options.render = false;
  SimRobot robot(world, options);
  auto result = run(world, robot);
  rates.wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ++rates.episodes;
  return result;
}

}  // namespace

bool ExpertRates::good() const {
  for (const SuccessRate& r : per_block)
    if (!r.good()) return false;
  return !per_episode || per_episode->good();
}

ExpertRates expertSeparate(const SceneSpec& scene, const std::vector<std::string>& objects, std::uint64_t first,
                           std::uint64_t seeds,
                           const std::function<void(const SuccessRate&, const std::vector<ExpertFailure>&)>& on_block) {
  ExpertRates rates;
  for (const std::string& o : objects) {
    SuccessRate rate{o, 0, seeds};
    std::vector<ExpertFailure> failures;
    for (std::uint64_t s = first; s < first + seeds; ++s) {
      const EpisodeResult r =
          timedEpisode(scene, s, rates, [&](World&, SimRobot& robot) { return Expert(robot, o).run(); });
      rate.successes += r.success;
      if (!r.success) failures.push_back({s, o, -1, r.failure});
    }
    if (on_block) on_block(rate, failures);
    rates.per_block.push_back(rate);
    rates.failures.insert(rates.failures.end(), failures.begin(), failures.end());
  }
  return rates;
}

ExpertRates expertUnstack(const SceneSpec& scene, std::uint64_t first, std::uint64_t seeds) {
  const int n = static_cast<int>(scene.blocks.size());
  ExpertRates rates;
  for (int b = 0; b < n; ++b) rates.per_block.push_back({scene.blocks[b].name, 0, seeds});
  for (int k = 0; k < n; ++k) rates.per_position.push_back({"taken " + std::to_string(k + 1), 0, seeds});
  rates.per_episode = SuccessRate{"episode", 0, seeds};
  for (std::uint64_t s = first; s < first + seeds; ++s) {
    const SequenceResult r = timedEpisode(scene, s, rates, [](World& world, SimRobot& robot) {
      return runSequence(robot, topDownOrder(world));
    });
    rates.per_episode->successes += r.success;
    for (int k = 0; k < n; ++k) {
      rates.per_block[scene.blockIndex(r.blocks[k])].successes += r.results[k].success;
      rates.per_position[k].successes += r.results[k].success;
      if (!r.results[k].success) rates.failures.push_back({s, r.blocks[k], k, r.results[k].failure});
    }
  }
  return rates;
}

}  // namespace servotree::sim
