// `servotree eval`: a tree over many seeded scenes and variants on the simulated robot, scored by
// the simulator, with per-step rows, success intervals and plots; `servotree eval merge` joins
// the shards of one evaluation. docs/eval.md.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>

#include "args.hpp"
#include "command.hpp"
#include "eval_config.hpp"
#include "eval_report.hpp"
#include "eval_runner.hpp"
#include "servotree/servo/colour_balance.hpp"
#include "servotree/sim/camera.hpp"
#include "servotree/sim/scene.hpp"
#include "servotree/sim/variations.hpp"
#include "tree_loading.hpp"

namespace servotree::cli {
namespace {

namespace fs = std::filesystem;
using eval::EvalConfig;

int invalid(const std::string& message) {
  std::cerr << "servotree eval: " << message << "\n";
  return kInvalidInput;
}

std::string joined(const std::vector<std::string>& words) {
  std::string text;
  for (const std::string& w : words) text += (text.empty() ? "" : ", ") + w;
  return text;
}

// `-j N` is how everyone spells a worker count; the parser knows long options only.
std::vector<std::string> withJobsSpelledOut(const std::vector<std::string>& raw) {
  std::vector<std::string> args;
  for (const std::string& a : raw) {
    if (a == "-j") args.push_back("--jobs");
    else if (a.size() > 2 && a.compare(0, 2, "-j") == 0) args.insert(args.end(), {"--jobs", a.substr(2)});
    else args.push_back(a);
  }
  return args;
}

// The root blackboard keys the tree's ports read or write (a SubTree's remapped ports included):
// a --set or --variant key outside them would change nothing, so it is refused.
std::set<std::string> treeKeys(const std::string& file, const std::string& tree_id) {
  auto factory = makeFactory({});
  const std::string id = loadTreeFile(*factory, file, tree_id);
  auto blackboard = bt::Blackboard::create();
  const bt::Tree tree = factory->createTree(id, blackboard);
  const std::vector<std::string> keys = blackboard->getKeys();
  std::set<std::string> set(keys.begin(), keys.end());
  set.insert("distance");  // `run --sim` always sets it; the shipped trees read it
  return set;
}

std::optional<EvalConfig> readConfig(const fs::path& dir, std::string& error) {
  std::ifstream in(dir / "config.json");
  if (!in) {
    error = (dir / "config.json").string() + ": missing; not an evaluation folder";
    return std::nullopt;
  }
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  try {
    if (j.is_discarded()) throw std::invalid_argument("not JSON");
    return EvalConfig::fromJson(j);
  } catch (const std::exception& e) {
    error = (dir / "config.json").string() + ": " + e.what();
    return std::nullopt;
  }
}

std::vector<nlohmann::json> finishedEpisodes(const fs::path& dir, const EvalConfig& config, std::size_t& missing) {
  std::vector<nlohmann::json> episodes;
  missing = 0;
  for (const auto& [seed, variant] : config.shardEpisodes()) {
    nlohmann::json e = eval::readEpisode(dir, config.variants[std::size_t(variant)].name, seed);
    if (e.is_null()) ++missing;
    else episodes.push_back(std::move(e));
  }
  return episodes;
}

// An output folder holds this evaluation, or nothing at all; anything else is refused.
bool claimFolder(const fs::path& dir, const EvalConfig& config, std::string& error) {
  if (fs::exists(dir / "config.json")) {
    const std::optional<EvalConfig> stored = readConfig(dir, error);
    if (!stored) return false;
    const std::vector<std::string> diff = eval::differences(*stored, config, true);
    if (!diff.empty()) {
      error = dir.string() + " holds the results of another evaluation (it differs in: " + joined(diff) +
              "); give another --out, or remove the folder to start over";
      return false;
    }
    return true;
  }
  if (fs::exists(dir) && !fs::is_directory(dir)) {
    error = "--out " + dir.string() + ": not a folder";
    return false;
  }
  if (fs::exists(dir) && !fs::is_empty(dir)) {
    error = "--out " + dir.string() + ": the folder is not empty and holds no evaluation (no config.json); "
            "give an empty or new folder";
    return false;
  }
  fs::create_directories(dir);
  eval::writeAtomically(dir / "config.json", config.toJson().dump(2) + "\n");
  return true;
}

int report(const fs::path& dir, const EvalConfig& config) {
  std::size_t missing = 0;
  const std::vector<nlohmann::json> episodes = finishedEpisodes(dir, config, missing);
  const std::string note = eval::writeReport(dir, config, episodes);
  if (!note.empty()) std::cerr << "servotree eval: " << note << "\n";
  std::ifstream summary(dir / "summary.md");
  std::cout << summary.rdbuf();
  std::cout << "\nwritten: " << (dir / "steps.csv").string() << ", steps.jsonl, summary.md, summary.json"
            << (note.empty() ? ", success.png, failures.png, servo_steps.png" : "")
            << (config.features ? ", training.csv" : "") << "\n";
  if (missing) std::cout << missing << " episode(s) not finished: run the same command again to go on\n";
  return missing ? kFailure : kSuccess;
}

int runEval(const std::vector<std::string>& raw_args) {
  std::string tree, tree_id, scene, seeds_text, demos, out, fault, jobs_text = "1", shard_text = "1/1", flow = "dis";
  std::string depth_noise = "off", colour_balance = "off";
  std::vector<std::string> sets, variant_texts, vary;
  bool config_features = false;
  ArgParser parser("servotree eval --tree TREE.xml --scene SCENE --seeds A-B --demos POOL --out DIR [options]\n"
                   "       servotree eval merge DIR... --out DIR",
                   "Runs the tree once per seed and variant on the simulated robot (each episode in a worker\n"
                   "process), the simulator judging every step; writes DIR/steps.csv, steps.jsonl, summary.md,\n"
                   "summary.json and plots. Rerun the same command to go on after an interruption (docs/eval.md).\n"
                   "Exit status: 0 every episode done, 1 some episode failed to run, 2 invalid input.");
  parser.option("--tree", &tree, "TREE.xml", "the tree file");
  parser.option("--tree-id", &tree_id, "ID", "the <BehaviorTree> to run (default: main_tree_to_execute)");
  parser.option("--scene", &scene, "SCENE", "scene name (shape_sorting, tower) or scene file");
  parser.option("--seeds", &seeds_text, "A-B", "the scenes: A-B, A,B,C or a mix (quote results on 1000-1999)");
  parser.option("--demos", &demos, "POOL", "the demonstration pool folder (servotree record --seeds ... --out POOL)");
  parser.option("--out", &out, "DIR", "the results folder (new, empty, or this evaluation's to resume)");
  parser.repeated("--set", &sets, "KEY=VALUE", "a blackboard value for every variant");
  parser.repeated("--variant", &variant_texts, "NAME:K=V,...", "a named set of blackboard values (repeatable)");
  parser.option("--fault", &fault, "drop:p=P,...", "forced drops during the carry, seeded per episode");
  parser.option("--flow", &flow, "SPEC", "the optical flow (default dis)");
  parser.option("--depth-noise", &depth_noise, "off|d435", "exact depth (off, the default) or D435-like noise");
  parser.option("--colour-balance", &colour_balance, "off|grey_world",
                "balance the live colours to each demo view's before matching (default off)");
  parser.repeated("--vary", &vary, "NAME[:STRENGTH]",
                  "a variation of every live scene, strength 0..1 (docs/robustness.md); repeatable");
  parser.flag("--features", &config_features, "also write training.csv: the followed candidate's distances and the step's success");
  parser.option("--jobs", &jobs_text, "N", "worker processes, also -j N (default 1; results do not depend on it)");
  parser.option("--shard", &shard_text, "I/N", "run the I-th of N shards of the episodes (merge them with eval merge)");
  if (auto exit_code = parser.parseOrExit(withJobsSpelledOut(raw_args), "servotree eval")) return *exit_code;

  if (tree.empty() || scene.empty() || seeds_text.empty() || demos.empty() || out.empty())
    return invalid("--tree, --scene, --seeds, --demos and --out are all needed (servotree eval --help)");
  EvalConfig config;
  std::string error;
  if (!fs::is_regular_file(tree)) return invalid("--tree " + tree + ": no such file");
  config.tree = fs::absolute(tree).lexically_normal().string();
  config.tree_id = tree_id;
  config.tree_hash = eval::hashTreeFiles(config.tree);
  if (!eval::parseSeeds(seeds_text, config.seeds, error)) return invalid(error);
  if (!fs::is_directory(demos)) return invalid("--demos " + demos + ": no such folder (record a pool with servotree record --seeds 0-9 --objects all --out " + demos + ")");
  config.demos = fs::absolute(demos).lexically_normal().string();
  long jobs = 0;
  if (!parseLong(jobs_text, jobs) || jobs < 1 || jobs > 64) return invalid("-j '" + jobs_text + "': a number of workers from 1 to 64");
  if (!eval::parseShard(shard_text, config.shard, error)) return invalid(error);
  try {
    config.scene = scene;
    (void)sim::loadScene(sim::resolveScenePath(scene));
  } catch (const std::exception& e) {
    return invalid("--scene " + scene + ": " + e.what());
  }
  try {
    (void)sim::parseDepthNoise(depth_noise);
    (void)servo::parseColourBalance(colour_balance);
    for (const std::string& v : vary) (void)sim::parseVariationOverlay(v);
  } catch (const std::exception& e) {
    return invalid(e.what());
  }
  config.depth_noise = depth_noise;
  config.colour_balance = colour_balance;
  config.vary = vary;
  config.fault = fault;
  config.flow = flow;
  config.features = config_features;
  config.sets = sets;
  std::set<std::string> names;
  for (const std::string& text : variant_texts) {
    eval::Variant v;
    if (!eval::parseVariant(text, v, error)) return invalid(error);
    if (!names.insert(v.name).second) return invalid("--variant " + v.name + ": given twice");
    config.variants.push_back(v);
  }
  if (config.variants.empty()) config.variants.push_back({"default", {}});
  std::set<std::string> keys;
  try {
    keys = treeKeys(config.tree, tree_id);
  } catch (const std::exception& e) {
    reportError(e);
    return kInvalidInput;
  }
  std::vector<std::string> known(keys.begin(), keys.end());
  auto checkKey = [&](const std::string& setting, const std::string& where) -> std::string {
    const std::string key = eval::settingKey(setting);
    if (key.empty()) return where + " '" + setting + "': expected key=value";
    if (!keys.count(key))
      return where + " '" + setting + "': no port of " + fs::path(tree).filename().string() + " reads the key '" + key +
             "' (keys the tree reads: " + joined(known) + ")";
    return "";
  };
  for (const std::string& s : sets)
    if (auto e = checkKey(s, "--set"); !e.empty()) return invalid(e);
  for (const eval::Variant& v : config.variants)
    for (const std::string& s : v.sets)
      if (auto e = checkKey(s, "--variant " + v.name); !e.empty()) return invalid(e);

  const fs::path dir = fs::absolute(out).lexically_normal();
  try {
    if (!claimFolder(dir, config, error)) return invalid(error);
  } catch (const std::exception& e) {
    return invalid(e.what());
  }
  eval::RunOptions options;
  options.dir = dir;
  options.servotree = fs::read_symlink("/proc/self/exe");
  options.jobs = int(jobs);
  const int status = eval::runEpisodes(config, options);
  const int reported = report(dir, config);
  return status != 0 ? status : reported;
}

int mergeEval(const std::vector<std::string>& raw_args) {
  std::vector<std::string> dirs(raw_args.begin(), raw_args.end());
  std::string out;
  for (std::size_t i = 0; i < dirs.size(); ++i)
    if (dirs[i] == "--out" && i + 1 < dirs.size()) {
      out = dirs[i + 1];
      dirs.erase(dirs.begin() + long(i), dirs.begin() + long(i) + 2);
      break;
    }
  if (dirs.empty() || out.empty() || (dirs.size() == 1 && (dirs[0] == "--help" || dirs[0] == "-h"))) {
    std::cerr << "usage: servotree eval merge DIR... --out DIR\n"
                 "Joins the shards of one evaluation (eval --shard I/N) into one result; refuses shards of\n"
                 "different evaluations, a shard given twice and unfinished shards.\n";
    return kInvalidInput;
  }
  std::vector<EvalConfig> configs;
  std::string error;
  for (const std::string& d : dirs) {
    const std::optional<EvalConfig> c = readConfig(d, error);
    if (!c) return invalid("merge: " + error);
    configs.push_back(*c);
  }
  std::set<int> shards;
  for (std::size_t i = 0; i < configs.size(); ++i) {
    const std::vector<std::string> diff = eval::differences(configs[0], configs[i], false);
    if (!diff.empty())
      return invalid("merge: " + dirs[i] + " is a shard of another evaluation than " + dirs[0] + " (they differ in: " +
                     joined(diff) + ")");
    if (configs[i].shard.count != configs[0].shard.count)
      return invalid("merge: " + dirs[i] + " is shard " + std::to_string(configs[i].shard.index) + "/" +
                     std::to_string(configs[i].shard.count) + ", " + dirs[0] + " one of " +
                     std::to_string(configs[0].shard.count));
    if (!shards.insert(configs[i].shard.index).second)
      return invalid("merge: shard " + std::to_string(configs[i].shard.index) + " is given twice (" + dirs[i] + ")");
  }
  EvalConfig merged = configs[0];
  merged.shard = {1, 1};
  std::vector<nlohmann::json> by_dir;
  for (std::size_t i = 0; i < configs.size(); ++i) {
    std::size_t missing = 0;
    const std::vector<nlohmann::json> episodes = finishedEpisodes(dirs[i], configs[i], missing);
    if (missing) return invalid("merge: " + dirs[i] + " has " + std::to_string(missing) + " unfinished episode(s); rerun its eval command first");
  }
  if (int(shards.size()) != configs[0].shard.count)
    std::cerr << "servotree eval: merge: " << shards.size() << " of " << configs[0].shard.count
              << " shards given; the result holds their episodes only\n";
  const fs::path dir = fs::absolute(out).lexically_normal();
  try {
    if (!claimFolder(dir, merged, error)) return invalid("merge: " + error);
    for (std::size_t i = 0; i < configs.size(); ++i)
      for (const auto& [seed, variant] : configs[i].shardEpisodes()) {
        const std::string& name = configs[i].variants[std::size_t(variant)].name;
        const nlohmann::json e = eval::readEpisode(dirs[i], name, seed);
        eval::writeAtomically(eval::episodeFile(dir, name, seed), e.dump(1) + "\n");
      }
  } catch (const std::exception& e) {
    return invalid("merge: " + std::string(e.what()));
  }
  return report(dir, merged);
}

const bool registered = registerCommand({"eval", "evaluate a tree over many seeded scenes and variants", &runEval});
const bool registered_merge = registerCommand({"eval merge", "join the shards of one evaluation", &mergeEval});

}  // namespace
}  // namespace servotree::cli
