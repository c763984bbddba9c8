// `servotree eval`: a tree over many seeded scenes and variants on the simulated robot, scored by
// the simulator, with per-step rows, success intervals and plots (docs/eval.md); the work is
// the eval library's (eval/).
#include <filesystem>
#include <iostream>
#include <set>

#include "args.hpp"
#include "command.hpp"
#include "servotree/eval/config_options.hpp"
#include "servotree/eval/demo_origins.hpp"
#include "eval_printing.hpp"
#include "servotree/eval/results_folder.hpp"
#include "servotree/eval/runner.hpp"
#include "servotree/servo/demo.hpp"
#include "servotree/servo/demo_set.hpp"
#include "servotree/sim_servo/episode.hpp"
#include "tree_loading.hpp"

namespace servotree::cli {
namespace {

namespace fs = std::filesystem;
using eval::EvalConfig;

// Each demo of the pool folder (the folders DemoSet::load reads) and the scene seed it was
// recorded in (its manifest only; the images are not read). A damaged manifest throws
// servo::DemoFormatError naming it.
std::vector<eval::DemoOrigin> poolOrigins(const fs::path& pool) {
  std::vector<eval::DemoOrigin> origins;
  for (const fs::path& dir : servo::DemoSet::folders(pool)) {
    const servo::Demonstration demo = servo::loadDemonstrationManifest(dir);
    origins.push_back({demo.name.empty() ? dir.filename().string() : demo.name, demo.scene_seed});
  }
  return origins;
}

int runEval(const std::vector<std::string>& raw_args) {
  EvalConfig config;
  eval::EvalOptions texts;
  ArgParser parser("servotree eval --tree TREE.xml --scene SCENE --seeds A-B --demos POOL --out DIR [options]\n"
                   "       servotree eval merge DIR... --out DIR",
                   "Runs the tree once per seed and variant on the simulated robot (each episode in a worker\n"
                   "process), the simulator judging every step; writes DIR/steps.csv, steps.jsonl, summary.md,\n"
                   "summary.json and plots. Rerun the same command to go on after an interruption (docs/eval.md).\n"
                   "Exit status: 0 every episode done, 1 some episode failed to run, 2 invalid input.");
  parser.option("--tree", &texts.tree, "TREE.xml", "the tree file");
  parser.option("--tree-id", &config.tree_id, "ID", "the <BehaviorTree> to run (default: main_tree_to_execute)");
  parser.option("--scene", &config.scene, "SCENE", "scene name (shape_sorting, tower) or scene file");
  parser.option("--seeds", &texts.seeds, "A-B", "the scenes: A-B, A,B,C or a mix (quote results on 1000-1999)");
  parser.option("--demos", &texts.demos, "POOL", "the demonstration pool folder (servotree record --seeds ... --out POOL)");
  parser.option("--out", &texts.out, "DIR", "the results folder (new, empty, or this evaluation's to resume)");
  parser.repeated("--set", &config.sets, "KEY=VALUE", "a blackboard value for every variant");
  parser.repeated("--variant", &texts.variants, "NAME:K=V,...", "a named set of blackboard values (repeatable)");
  parser.option("--fault", &config.fault, "drop:p=P,...", "forced drops during the carry, seeded per episode");
  parser.option("--flow", &config.flow, "SPEC", "the optical flow (default dis)");
  parser.option("--depth-noise", &config.depth_noise, "off|d435", "exact depth (off, the default) or D435-like noise");
  parser.option("--colour-balance", &config.colour_balance, "off|grey_world",
                "balance the live colours to each demo view's before matching (default off)");
  parser.repeated("--vary", &config.vary, "NAME[:STRENGTH]",
                  "a variation of every live scene, strength 0..1 (docs/robustness.md); repeatable");
  parser.flag("--features", &config.features, "also write training.csv: the followed candidate's distances and the step's success");
  parser.option("--jobs", &texts.jobs, "N", "worker processes, also -j N (default 1; results do not depend on it)");
  bool allow_demo_scenes = false;
  parser.flag("--allow-demo-scenes", &allow_demo_scenes,
              "run even when demos of the pool come from evaluated scenes (refused otherwise; the summary says so)");
  std::string time_limit_text = "1800";
  parser.option("--episode-time-limit", &time_limit_text, "S",
                "wall seconds after which a running episode is stopped and counted as a failure (default 1800; 0: none)");
  parser.option("--shard", &texts.shard, "I/N", "run the I-th of N shards of the episodes (merge them with eval merge)");
  if (auto exit_code = parser.parseOrExit(withJobsSpelledOut(raw_args), "servotree eval")) return *exit_code;

  int jobs = 1;
  std::string error;
  if (!eval::readOptions(texts, config, jobs, error)) return invalidEvalInput(error);
  long time_limit_s = 0;
  if (!parseLong(time_limit_text, time_limit_s) || time_limit_s < 0)
    return invalidEvalInput("--episode-time-limit '" + time_limit_text + "': a whole number of seconds >= 0");
  try {
    const std::vector<std::string> clashes = eval::demosFromEvaluatedScenes(poolOrigins(config.demos), config.seeds);
    if (!clashes.empty() && !allow_demo_scenes) return invalidEvalInput(eval::evaluatedSceneRefusal(clashes));
    config.demos_from_evaluated_scenes = clashes;
  } catch (const std::exception& e) {
    return invalidEvalInput("--demos " + config.demos + ": " + e.what());
  }
  try {
    sim_servo::checkEpisodeSettings(config.scene, config.depth_noise, config.colour_balance, config.vary);
  } catch (const std::exception& e) {
    return invalidEvalInput(e.what());
  }
  if (!eval::parseVariants(texts.variants, config.variants, error)) return invalidEvalInput(error);
  try {
    // A --set or --variant key that no port of the tree reads would change nothing: refused.
    std::set<std::string> keys = treeBlackboardKeys(config.tree, config.tree_id);
    keys.insert("distance");  // `run --sim` always sets it; the shipped trees read it
    if (const std::string e = eval::unknownSetting(config, keys); !e.empty()) return invalidEvalInput(e);
  } catch (const std::exception& e) {
    reportError(e);
    return kInvalidInput;
  }

  const fs::path dir = fs::absolute(texts.out).lexically_normal();
  try {
    if (!eval::claimFolder(dir, config, error)) return invalidEvalInput(error);
  } catch (const std::exception& e) {
    return invalidEvalInput(e.what());
  }
  const int status = eval::runEpisodes(config, {dir, fs::read_symlink("/proc/self/exe"), jobs, double(time_limit_s)});
  const int reported = printReport(dir, config);
  return status != 0 ? status : reported;
}

const bool registered = registerCommand({"eval", "evaluate a tree over many seeded scenes and variants", &runEval});

}  // namespace
}  // namespace servotree::cli
