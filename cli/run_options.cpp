#include "run_options.hpp"

#include <iostream>

#include "args.hpp"
#include "command.hpp"
#include "servotree/bt/convert.hpp"
#include "servotree/bt/loggers/groot2_publisher.hpp"

namespace servotree::cli {
namespace {

/// `--groot2` takes an optional port: alone (or before another option or the tree file) it
/// means the default port, so the parser is given that port explicitly.
std::vector<std::string> withGroot2Port(std::vector<std::string> args) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] != "--groot2") continue;
    const bool port_follows = i + 1 < args.size() && !args[i + 1].empty() &&
                              args[i + 1].find_first_not_of("0123456789") == std::string::npos;
    if (!port_follows) args.insert(args.begin() + long(i) + 1, std::to_string(bt::Groot2Publisher::kDefaultPort));
  }
  return args;
}

}  // namespace

bool applySetting(bt::Blackboard& blackboard, const std::string& setting, std::string& error) {
  const auto eq = setting.find('=');
  if (eq == std::string::npos || eq == 0) {
    error = "--set " + setting + ": expected key=value";
    return false;
  }
  const std::string key = setting.substr(0, eq);
  const std::string text = setting.substr(eq + 1);
  bt::Any value;
  if (text == "true" || text == "false") value = bt::Any(text == "true");
  else if (bt::isIntegerLiteral(text)) value = bt::Any(bt::convertFromString<long long>(text));
  else if (bt::isRealLiteral(text)) value = bt::Any(bt::convertFromString<double>(text));
  else value = bt::Any(text);
  blackboard.setAny(key, std::move(value), bt::TypeInfo());
  return true;
}

std::optional<int> parseRunOptions(const std::vector<std::string>& args, RunOptions& o) {

  std::string period_text = "10", max_ticks_text = "0", groot2_port_text, seed_text;
  SimRunOptions& sim = o.sim;
  ArgParser parser("servotree run TREE.xml [options]",
                   "Runs a behaviour tree until it is no longer RUNNING and prints its final status.\n"
                   "With --sim the task nodes drive the simulated Panda: one line per step, then the\n"
                   "simulator's verdict per block.\n"
                   "Exit status: 0 SUCCESS, 1 FAILURE (or --max-ticks reached), 2 invalid input.");
  parser.positional("TREE.xml", &o.file, "the tree file (BehaviorTree.CPP v4 XML)");
  parser.option("--tree", &o.tree_id, "ID", "the <BehaviorTree> to run (default: main_tree_to_execute)");
  parser.repeated("--plugin", &o.plugins, "LIB.so", "load node types from a plugin");
  parser.repeated("--set", &o.settings, "KEY=VALUE", "write the root blackboard before the first tick");
  parser.flag("--print-blackboard", &o.print_blackboard, "print the root blackboard as JSON on the last line");
  parser.option("--trace", &o.trace_file, "FILE.jsonl", "write every status change as JSON lines");
  parser.option("--groot2", &groot2_port_text, "[PORT]",
                "let Groot2 watch the tree live on PORT and PORT+1 (default 1667; see docs/groot2.md)");
  parser.option("--tick-period", &period_text, "MS", "longest wait between ticks (default 10; a wake-up ends it)");
  parser.option("--max-ticks", &max_ticks_text, "N", "stop (halting the tree) after N ticks (default: no limit)");
  parser.option("--sim", &sim.scene, "SCENE", "drive the simulated robot in this scene (e.g. shape_sorting)");
  parser.option("--seed", &seed_text, "N", "with --sim: the scene's seed and every random choice (default 0)");
  parser.option("--demos", &sim.demos, "POOL", "with --sim: the demonstration pool (default: record one once into the cache)");
  parser.option("--fault", &sim.fault, "drop:p=P,...", "with --sim: open the fingers during a carry, seeded");
  parser.option("--video", &sim.video, "FILE.mp4", "with --sim: scene and wrist camera side by side");
  parser.option("--result", &sim.result, "FILE.json", "with --sim: write the verdict per block and the tree's status");
  parser.option("--flow", &sim.flow, "SPEC", "with --sim: the optical flow (default dis)");
  parser.option("--depth-noise", &sim.depth_noise, "off|d435", "with --sim: exact depth (off, the default) or D435-like noise");
  parser.option("--colour-balance", &sim.colour_balance, "off|grey_world",
                "with --sim: balance the live colours to each demo view's before matching (default off)");
  parser.repeated("--vary", &sim.vary, "NAME[:STRENGTH]",
                  "with --sim: a variation of the live scene, strength 0..1 (docs/robustness.md); repeatable");
  parser.flag("--quiet", &sim.quiet, "with --sim: no line per step");
  parser.flag("--features", &sim.features, "with --result: every step's candidates with all three distances (training data)");
  parser.flag("--log", &o.log, "print every status change to stderr");
  parser.flag("--stats", &o.stats, "print per-node statistics to stderr at the end");
  if (auto exit_code = parser.parseOrExit(withGroot2Port(args), "servotree run")) return *exit_code;
  if (!parseLong(period_text, o.period_ms) || o.period_ms < 0) {
    std::cerr << "servotree run: --tick-period must be a whole number of milliseconds >= 0, got '" << period_text << "'\n";
    return kInvalidInput;
  }
  if (!groot2_port_text.empty() &&
      (!parseLong(groot2_port_text, o.groot2_port) || o.groot2_port < 1 || o.groot2_port > 65534)) {
    std::cerr << "servotree run: --groot2 needs a TCP port from 1 to 65534, got '" << groot2_port_text << "'\n";
    return kInvalidInput;
  }
  if (!parseLong(max_ticks_text, o.max_ticks) || o.max_ticks < 0) {
    std::cerr << "servotree run: --max-ticks must be a whole number >= 0, got '" << max_ticks_text << "'\n";
    return kInvalidInput;
  }

  if (sim.scene.empty() && (!seed_text.empty() || !sim.demos.empty() || !sim.fault.empty() || !sim.video.empty() ||
                            !sim.result.empty() || !sim.vary.empty())) {
    std::cerr << "servotree run: --seed, --demos, --fault, --video, --result and --vary need --sim SCENE\n";
    return kInvalidInput;
  }
  if (!seed_text.empty()) {
    long seed = 0;
    if (!parseLong(seed_text, seed) || seed < 0) {
      std::cerr << "servotree run: --seed must be a whole number >= 0, got '" << seed_text << "'\n";
      return kInvalidInput;
    }
    sim.seed = static_cast<std::uint64_t>(seed);
  }
  return std::nullopt;
}

}  // namespace servotree::cli
