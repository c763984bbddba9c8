// `servotree run TREE.xml`: instantiate a tree and tick it until it is no longer RUNNING.
#include <iostream>
#include <memory>

#include "command.hpp"
#include "run_options.hpp"
#include "servotree/bt/loggers/console_logger.hpp"
#include "servotree/bt/loggers/groot2_publisher.hpp"
#include "servotree/bt/loggers/statistics_observer.hpp"
#include "servotree/bt/loggers/trace_file_logger.hpp"
#include "sim_host.hpp"
#include "stop_signal.hpp"
#include "tree_loading.hpp"

namespace servotree::cli {
namespace {

int runTree(const std::vector<std::string>& args) {
  RunOptions o;
  if (auto exit_code = parseRunOptions(args, o)) return *exit_code;
  const bool simulated = !o.sim.scene.empty();
  std::unique_ptr<SimEpisode> episode;
  std::unique_ptr<bt::BehaviorTreeFactory> factory;
  bt::Tree tree;
  auto blackboard = bt::Blackboard::create();
  try {
    if (simulated) {
      // A broken tree is reported before any pool is recorded or any world built.
      auto checking = makeFactory(o.plugins);
      checking->createTree(loadTreeFile(*checking, o.file, o.tree_id));
      episode = makeSimEpisode(o.sim);
    }
    factory = makeFactory(o.plugins, episode ? episode->context() : nullptr);
    const std::string id = loadTreeFile(*factory, o.file, o.tree_id);
    // The shipped task trees read their selection distance and the learned distance's weight
    // file (empty: the shipped one) from here; --set overrides them. The default distance is
    // the robust one (servo::robustDistance), which a new light or new colours do not mislead.
    if (episode) {
      blackboard->setAny("distance", bt::Any(std::string("robust")), bt::TypeInfo());
      blackboard->setAny("weights", bt::Any(std::string()), bt::TypeInfo());
    }
    for (const auto& setting : o.settings) {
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
    if (o.groot2_port) groot2 = std::make_unique<bt::Groot2Publisher>(tree, static_cast<unsigned>(o.groot2_port));
    if (!o.trace_file.empty()) trace = std::make_unique<bt::TraceFileLogger>(tree, o.trace_file);
    if (trace && episode) {
      // The task nodes' steps (a selection's every candidate and score, servo results) go into
      // the trace beside the status changes.
      nodes::TaskContext& context = *episode->context();
      context.report = [print = context.report, logger = trace.get()](const nodes::StepEvent& e) {
        if (print) print(e);
        if (!e.json.empty()) logger->writeEvent(e.json);
      };
    }
    if (o.log) console = std::make_unique<bt::ConsoleLogger>(tree, std::cerr);
    if (o.stats) statistics = std::make_unique<bt::StatisticsObserver>(tree);
    // Only from here: before, nothing moves, and a pool being recorded stops on Ctrl-C as before.
    installStopHandlers();
    // The simulation is synchronous (each task node lets one control period pass), so the tree
    // ticks as fast as the CPU allows and the episode watches every tick; otherwise the tree
    // sleeps up to the tick period between ticks (a wake-up ends the sleep).
    long ticks = 0;
    while (!stopSignal()) {
      status = tree.tickOnce();
      if (episode) episode->afterTick();
      if (status != bt::NodeStatus::RUNNING || (o.max_ticks > 0 && ++ticks >= o.max_ticks)) break;
      if (!episode && o.period_ms > 0) tree.sleep(std::chrono::milliseconds(o.period_ms));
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
      std::cerr << "servotree run: stopped after --max-ticks " << o.max_ticks << " ticks; the tree was halted\n";
    }
  } catch (const std::exception& e) {
    tree.haltTree();
    reportError(e);
    return kInvalidInput;
  }
  if (statistics) statistics->print(std::cerr);
  if (episode && !episode->finish(status)) return kFailure;
  std::cout << "status: " << status << "\n";
  if (o.print_blackboard) std::cout << blackboard->toJson() << "\n";
  return status == bt::NodeStatus::SUCCESS ? kSuccess : kFailure;
}

const bool registered = registerCommand({"run", "run a behaviour tree to completion", &runTree});

}  // namespace
}  // namespace servotree::cli
