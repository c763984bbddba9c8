// `servotree eval merge DIR... --out DIR`: joins the shards of one evaluation (eval --shard I/N)
// into one results folder and writes its report (docs/eval.md, "Shards and merging").
#include <filesystem>
#include <iostream>

#include "command.hpp"
#include "eval_printing.hpp"
#include "servotree/eval/merge.hpp"
#include "servotree/eval/results_folder.hpp"

namespace servotree::cli {
namespace {

namespace fs = std::filesystem;

int mergeEval(const std::vector<std::string>& raw_args) {
  std::vector<std::string> dirs(raw_args.begin(), raw_args.end());
  std::string out, error;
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
  eval::Shards shards;
  if (!eval::readShards(dirs, shards, error)) return invalidEvalInput("merge: " + error);
  if (int(shards.configs.size()) != shards.count())
    std::cerr << "servotree eval: merge: " << shards.configs.size() << " of " << shards.count()
              << " shards given; the result holds their episodes only\n";
  const fs::path dir = fs::absolute(out).lexically_normal();
  try {
    if (!eval::claimFolder(dir, shards.merged, error)) return invalidEvalInput("merge: " + error);
    eval::copyEpisodes(shards, dir);
  } catch (const std::exception& e) {
    return invalidEvalInput("merge: " + std::string(e.what()));
  }
  return printReport(dir, shards.merged);
}

const bool registered = registerCommand({"eval merge", "join the shards of one evaluation", &mergeEval});

}  // namespace
}  // namespace servotree::cli
