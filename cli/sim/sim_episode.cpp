// `servotree run --sim`: the simulated episode the run command drives (sim_servo's
// SimulatedEpisode), on the pool the user named or on the default one (recorded once), with one
// line per task-node step, the verdict per block at the end and the --result file.
#include <filesystem>
#include <iomanip>
#include <iostream>

#include "default_pool.hpp"
#include "servotree/servo/demo.hpp"
#include "servotree/sim/variations.hpp"
#include "servotree/sim_servo/episode.hpp"
#include "servotree/util/atomic_write.hpp"
#include "sim_host.hpp"

namespace servotree::cli {
namespace {

void printStep(const nodes::StepEvent& e, double sim_time_s) {
  std::cout << "[" << std::fixed << std::setprecision(1) << std::setw(5) << sim_time_s << " s] " << std::defaultfloat
            << e.node << ": " << e.message << std::endl;
}

void printResult(const sim_servo::EpisodeResult& result) {
  std::cout << "result:";
  for (const sim_servo::BlockOutcome& b : result.blocks) std::cout << " " << b.block << " " << sim::toString(b.verdict);
  std::cout << " (" << result.inserted << "/" << result.blocks.size() << " inserted, " << std::fixed
            << std::setprecision(1) << result.sim_time_s << " s simulated)" << std::defaultfloat << "\n";
}

sim_servo::EpisodeOptions episodeOptions(const SimRunOptions& options) {
  sim_servo::EpisodeOptions o;
  o.seed = options.seed;
  o.fault = options.fault;
  o.flow = options.flow;
  o.depth_noise = options.depth_noise;
  o.colour_balance = options.colour_balance;
  o.video = options.video;
  o.features = options.features;
  return o;
}

class Episode : public SimEpisode {
 public:
  explicit Episode(const SimRunOptions& options) : options_(options) {
    const sim::SceneSpec scene = sim::loadVariedScene(options.scene, options.vary);  // a bad --vary: exit 2
    // Demonstrations show the nominal scene: the default pool is recorded without variations.
    const std::filesystem::path pool =
        options.demos.empty() ? ensureDefaultPool(sim::nominalScene(scene)) : std::filesystem::path(options.demos);
    episode_ = std::make_unique<sim_servo::SimulatedEpisode>(scene, pool, episodeOptions(options),
                                                             options.quiet ? nullptr : printStep);
  }

  nodes::TaskContextPtr context() override { return episode_->context(); }
  void afterTick() override { episode_->afterTick(); }

  bool finish(bt::NodeStatus status) override {
    const sim_servo::EpisodeResult result = episode_->finish(status);
    printResult(result);
    if (options_.result.empty()) return true;
    try {
      util::writeFileAtomically(options_.result, result.toJson());
    } catch (const std::exception& e) {
      std::cerr << "servotree run: --result " << options_.result << ": cannot write (" << e.what() << ")\n";
      return false;
    }
    return true;
  }

 private:
  SimRunOptions options_;
  std::unique_ptr<sim_servo::SimulatedEpisode> episode_;
};

// Bad scenes and pools are the user's input: std::invalid_argument, exit status 2.
const bool registered = registerSimEpisodeFactory([](const SimRunOptions& options) -> std::unique_ptr<SimEpisode> {
  try {
    return std::make_unique<Episode>(options);
  } catch (const sim::SceneError& e) {
    throw std::invalid_argument(std::string("--sim: ") + e.what());
  } catch (const servo::DemoFormatError& e) {
    throw std::invalid_argument(std::string("--demos: ") + e.what());
  }
});

}  // namespace
}  // namespace servotree::cli
