// `servotree sim expert`: the scripted expert's success rate per block over a range of seeds (in
// the tower scene, unstacking every block in one episode); physics only, no rendering.
#include <iomanip>
#include <iostream>

#include "args.hpp"
#include "command.hpp"
#include "servotree/sim/expert_rates.hpp"
#include "servotree/sim/variations.hpp"
#include "sim_cli_util.hpp"

namespace servotree::cli {
namespace {

// "square     97/100 (97.0 %)" and the line's end.
void printRate(const sim::SuccessRate& rate, const char* end = "\n") {
  std::cout << std::left << std::setw(10) << rate.label << " " << rate.successes << "/" << rate.episodes << " ("
            << std::fixed << std::setprecision(1) << rate.percent() << " %)" << end;
}

int expert(const std::vector<std::string>& args) {
  const std::string command = "servotree sim expert";
  std::string scene_name = "shape_sorting", seeds_text = "100", first_text = "0";
  std::vector<std::string> objects;
  bool verbose = false, unstack = false, separate = false;
  ArgParser parser(command + " [options]",
                   "Runs the scripted expert (physics only, no rendering) over a range of seeds and prints\n"
                   "its success rate per block.\n"
                   "  separate (default for scattered scenes): each block in a fresh world per seed.\n"
                   "  unstack (default for tower scenes): all blocks in one world per seed, taken top-down\n"
                   "    by their true heights; also prints the rate per position in the stack and per\n"
                   "    episode (every block inserted).\n"
                   "Exit status 0 when every block (and, unstacking, the episode) reaches 95 %, 1 otherwise.");
  parser.option("--scene", &scene_name, "NAME|FILE", "scene (default shape_sorting)");
  parser.option("--seeds", &seeds_text, "N", "number of seeds (default 100)");
  parser.option("--first-seed", &first_text, "S", "first seed (default 0)");
  parser.repeated("--object", &objects, "NAME", "only these blocks (default all; separate mode only)");
  parser.flag("--unstack", &unstack, "all blocks in one episode, top-down (default for tower scenes)");
  parser.flag("--separate", &separate, "one block per episode (default for scattered scenes)");
  parser.flag("--verbose", &verbose, "print every failure");
  if (auto exit_code = parser.parseOrExit(args, command)) return *exit_code;
  std::uint64_t seeds = 0, first = 0;
  if (!sim_util::parseSeed(seeds_text, seeds) || seeds == 0 || !sim_util::parseSeed(first_text, first))
    return sim_util::complain(command, "--seeds must be a positive integer and --first-seed a non-negative one");
  if (unstack && separate) return sim_util::complain(command, "--unstack and --separate exclude each other");
  try {
    const sim::SceneSpec scene = sim::loadScene(sim::resolveScenePath(scene_name));
    if (!unstack && !separate) unstack = scene.placement.mode == sim::PlacementMode::kTower;
    // Leaving a block out of a stack would leave the ones below it covered.
    if (unstack && !objects.empty())
      return sim_util::complain(command, "--object needs --separate; unstacking takes every block");
    if (objects.empty())
      for (const auto& b : scene.blocks) objects.push_back(b.name);
    for (const auto& o : objects) scene.blockIndex(o);
    const std::size_t n = scene.blocks.size();
    const auto printFailures = [&](const std::vector<sim::ExpertFailure>& failures) {
      for (const sim::ExpertFailure& f : failures)
        if (verbose)
          std::cout << "  seed " << f.seed << " " << f.block
                    << (f.position < 0 ? "" : " (" + std::to_string(f.position + 1) + " of " + std::to_string(n) + ")")
                    << ": " << f.reason << "\n";
    };
    sim::ExpertRates rates;
    if (unstack) {
      rates = sim::expertUnstack(scene, first, seeds);
      printFailures(rates.failures);
      for (const sim::SuccessRate& r : rates.per_block) printRate(r);
      for (std::size_t k = 0; k < n; ++k)
        printRate(rates.per_position[k], k == 0 ? "  highest block at the start\n" : k == n - 1 ? "  lowest block\n" : "\n");
      printRate(*rates.per_episode, "  every block inserted\n");
    } else {
      rates = sim::expertSeparate(scene, objects, first, seeds, [&](const sim::SuccessRate& r, const auto& failures) {
        printFailures(failures);
        printRate(r);
      });
    }
    std::cout << "mean wall time per episode (physics only): " << std::setprecision(3) << rates.meanWallSeconds()
              << " s\n";
    return rates.good() ? kSuccess : kFailure;
  } catch (const std::exception& e) {
    return sim_util::complain(command, e.what(), dynamic_cast<const sim::SceneError*>(&e) ? kInvalidInput : kFailure);
  }
}

const bool registered =
    registerCommand({"sim expert", "the scripted expert's success rate per block over many seeds", &expert});

}  // namespace
}  // namespace servotree::cli
