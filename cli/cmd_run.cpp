// `servotree run TREE.xml`: instantiate a tree and tick it until it is no longer RUNNING.
#include <iostream>
#include <memory>

#include "args.hpp"
#include "command.hpp"
#include "servotree/bt/loggers/console_logger.hpp"
#include "servotree/bt/loggers/groot2_publisher.hpp"
#include "servotree/bt/loggers/statistics_observer.hpp"
#include "servotree/bt/loggers/trace_file_logger.hpp"
#include "sim_host.hpp"
#include "stop_signal.hpp"
#include "tree_loading.hpp"

namespace servotree::cli {
namespace {

/// `--set key=value`: the value typed by its text (bool, integer, real, else string), untyped
/// entry as if a script had written `key := value`.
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

int runTree(const std::vector<std::string>& raw_args) {
  const std::vector<std::string> args = withGroot2Port(raw_args);
  std::string file, tree_id, trace_file, period_text = "10", max_ticks_text = "0", groot2_port_text;
  std::vector<std::string> plugins, settings;
  bool print_blackboard = false, log = false, stats = false;
  SimRunOptions sim;
  std::string seed_text;
  ArgParser parser("servotree run TREE.xml [options]",
                   "Runs a behaviour tree until it is no longer RUNNING and prints its final status.\n"
                   "With --sim the task nodes drive the simulated Panda: one line per step, then the\n"
                   "simulator's verdict per block.\n"
                   "Exit status: 0 SUCCESS, 1 FAILURE (or --max-ticks reached), 2 invalid input.");
  parser.positional("TREE.xml", &file, "the tree file (BehaviorTree.CPP v4 XML)");
  parser.option("--tree", &tree_id, "ID", "the <BehaviorTree> to run (default: main_tree_to_execute)");
  parser.repeated("--plugin", &plugins, "LIB.so", "load node types from a plugin");
  parser.repeated("--set", &settings, "KEY=VALUE", "write the root blackboard before the first tick");
  parser.flag("--print-blackboard", &print_blackboard, "print the root blackboard as JSON on the last line");
  parser.option("--trace", &trace_file, "FILE.jsonl", "write every status change as JSON lines");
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
  parser.flag("--log", &log, "print every status change to stderr");
  parser.flag("--stats", &stats, "print per-node statistics to stderr at the end");
  if (auto exit_code = parser.parseOrExit(args, "servotree run")) return *exit_code;
  long period_ms = 0, max_ticks = 0;
  if (!parseLong(period_text, period_ms) || period_ms < 0) {
    std::cerr << "servotree run: --tick-period must be a whole number of milliseconds >= 0, got '" << period_text << "'\n";
    return kInvalidInput;
  }
  long groot2_port = 0;
  if (!groot2_port_text.empty() && (!parseLong(groot2_port_text, groot2_port) || groot2_port < 1 || groot2_port > 65534)) {
    std::cerr << "servotree run: --groot2 needs a TCP port from 1 to 65534, got '" << groot2_port_text << "'\n";
    return kInvalidInput;
  }
  if (!parseLong(max_ticks_text, max_ticks) || max_ticks < 0) {
    std::cerr << "servotree run: --max-ticks must be a whole number >= 0, got '" << max_ticks_text << "'\n";
    return kInvalidInput;
  }

  const bool simulated = !sim.scene.empty();
  if (!simulated && (!seed_text.empty() || !sim.demos.empty() || !sim.fault.empty() || !sim.video.empty() ||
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

  std::unique_ptr<SimEpisode> episode;
  std::unique_ptr<bt::BehaviorTreeFactory> factory;
  bt::Tree tree;
  auto blackboard = bt::Blackboard::create();
  try {
    if (simulated) {
      // A broken tree is reported before any pool is recorded or any world built.
      auto checking = makeFactory(plugins);
      checking->createTree(loadTreeFile(*checking, file, tree_id));
      episode = makeSimEpisode(sim);
    }
    factory = makeFactory(plugins, episode ? episode->context() : nullptr);
    const std::string id = loadTreeFile(*factory, file, tree_id);
    // The shipped task trees read their selection distance and the learned distance's weight
    // file (empty: the shipped one) from here; --set overrides them.
    if (episode) {
      blackboard->setAny("distance", bt::Any(std::string("reprojection")), bt::TypeInfo());
      blackboard->setAny("weights", bt::Any(std::string()), bt::TypeInfo());
    }
    for (const auto& setting : settings) {
      std::string error;
      if (!applySetting(*blackboard, setting, error)) {
        std::cerr << "servotree run: " << error << "\n";
        return kInvalidInput;
      }
    }
    tree = factory->createTree(id, blackboard);
  } catch (const std::exception& e) {
    reportError(e);
    return kInvalidInput;
  }

  // Declared after the tree, so it stops serving before the tree is destroyed.
  std::unique_ptr<bt::Groot2Publisher> groot2;
  std::unique_ptr<bt::TraceFileLogger> trace;
  std::unique_ptr<bt::ConsoleLogger> console;
  std::unique_ptr<bt::StatisticsObserver> statistics;
  bt::NodeStatus status = bt::NodeStatus::IDLE;
  try {
    if (groot2_port) groot2 = std::make_unique<bt::Groot2Publisher>(tree, static_cast<unsigned>(groot2_port));
    if (!trace_file.empty()) trace = std::make_unique<bt::TraceFileLogger>(tree, trace_file);
    if (trace && episode) {
      // The task nodes' steps (a selection's every candidate and score, servo results) go into
      // the trace beside the status changes.
      nodes::TaskContext& context = *episode->context();
      context.report = [print = context.report, logger = trace.get()](const nodes::StepEvent& e) {
        if (print) print(e);
        if (!e.json.empty()) logger->writeEvent(e.json);
      };
    }
    if (log) console = std::make_unique<bt::ConsoleLogger>(tree, std::cerr);
    if (stats) statistics = std::make_unique<bt::StatisticsObserver>(tree);
    // Only from here: before, nothing moves, and a pool being recorded stops on Ctrl-C as before.
    installStopHandlers();
    // The simulation is synchronous (each task node lets one control period pass), so the tree
    // ticks as fast as the CPU allows and the episode watches every tick; otherwise the tree
    // sleeps up to the tick period between ticks (a wake-up ends the sleep).
    long ticks = 0;
    while (!stopSignal()) {
      status = tree.tickOnce();
      if (episode) episode->afterTick();
      if (status != bt::NodeStatus::RUNNING || (max_ticks > 0 && ++ticks >= max_ticks)) break;
      if (!episode && period_ms > 0) tree.sleep(std::chrono::milliseconds(period_ms));
    }
    if (stopSignal() && (status == bt::NodeStatus::RUNNING || status == bt::NodeStatus::IDLE)) {
      tree.haltTree();
      // An interrupted episode is no result: nothing is judged or written to --result.
      std::cerr << "servotree run: interrupted by " << stopSignalName(stopSignal())
                << "; the tree was halted and the arm stopped\n";
      return kFailure;
    }
    if (status == bt::NodeStatus::RUNNING) {
      tree.haltTree();
      std::cerr << "servotree run: stopped after --max-ticks " << max_ticks << " ticks; the tree was halted\n";
    }
  } catch (const std::exception& e) {
    tree.haltTree();
    reportError(e);
    return kInvalidInput;
  }
  if (statistics) statistics->print(std::cerr);
  if (episode && !episode->finish(status)) return kFailure;
  std::cout << "status: " << status << "\n";
  if (print_blackboard) std::cout << blackboard->toJson() << "\n";
  return status == bt::NodeStatus::SUCCESS ? kSuccess : kFailure;
}

const bool registered = registerCommand({"run", "run a behaviour tree to completion", &runTree});

}  // namespace
}  // namespace servotree::cli
