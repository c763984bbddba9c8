#include "servotree/eval/runner.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include "servotree/eval/episode_record.hpp"
#include "servotree/eval/progress.hpp"
#include "servotree/util/child_processes.hpp"
#include "servotree/util/progress_line.hpp"

namespace servotree::eval {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> childArguments(const EvalConfig& config, const RunOptions& options, std::uint64_t seed,
                                        int variant, const fs::path& result) {
  std::vector<std::string> args = {options.servotree.string(), "run", config.tree};
  if (!config.tree_id.empty()) args.insert(args.end(), {"--tree", config.tree_id});
  args.insert(args.end(), {"--sim", config.scene, "--seed", std::to_string(seed), "--quiet", "--result", result.string(),
                           "--flow", config.flow});
  if (!config.demos.empty()) args.insert(args.end(), {"--demos", config.demos});
  if (!config.fault.empty()) args.insert(args.end(), {"--fault", config.fault});
  if (config.features) args.push_back("--features");
  if (config.depth_noise != "off") args.insert(args.end(), {"--depth-noise", config.depth_noise});
  if (config.colour_balance != "off") args.insert(args.end(), {"--colour-balance", config.colour_balance});
  for (const std::string& v : config.vary) args.insert(args.end(), {"--vary", v});
  for (const std::string& s : config.sets) args.insert(args.end(), {"--set", s});
  for (const std::string& s : config.variants[std::size_t(variant)].sets) args.insert(args.end(), {"--set", s});
  return args;
}

// In the worker process: sends its output to the log and becomes `args`.
int becomeEpisode(const std::vector<std::string>& args, const fs::path& log) {
  const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd >= 0) {
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    ::close(fd);
  }
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  ::execv(argv[0], argv.data());
  return 127;
}

std::string lastLines(const fs::path& file, int count) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  std::string text;
  for (std::size_t i = lines.size() > std::size_t(count) ? lines.size() - count : 0; i < lines.size(); ++i)
    text += "  " + lines[i] + "\n";
  return text;
}

}  // namespace

int runEpisodes(const EvalConfig& config, const RunOptions& options) {
  const fs::path tmp_dir = options.dir / "tmp";
  // What an interrupted run left half-done is thrown away: only renamed records count.
  fs::remove_all(tmp_dir);
  fs::create_directories(tmp_dir);
  fs::create_directories(options.dir / "logs");
  const auto episodes = config.shardEpisodes();
  Progress progress(config, episodes.size());
  std::vector<std::pair<std::uint64_t, int>> todo;
  for (const auto& [seed, variant] : episodes) {
    const nlohmann::json done = readEpisode(options.dir, config.variants[std::size_t(variant)].name, seed);
    if (done.is_null()) todo.emplace_back(seed, variant);
    else progress.kept(variant, done["result"]);
  }
  if (todo.size() < episodes.size())
    std::cerr << "eval: " << episodes.size() - todo.size() << " of " << episodes.size()
              << " episodes already done, kept\n";

  auto name = [&](std::size_t task) -> const std::string& { return config.variants[std::size_t(todo[task].second)].name; };
  auto file = [&](std::size_t task, const std::string& folder, const std::string& extension) {
    return options.dir / folder / (name(task) + "_" + std::to_string(todo[task].first) + extension);
  };
  util::ProgressLine line(std::cerr);
  int status = 0;
  util::ChildPoolOptions pool;
  pool.parallel = options.jobs;
  pool.time_limit = std::chrono::milliseconds(long(options.episode_time_limit_s * 1000.0));
  util::runInChildProcesses(
      todo.size(), pool,
      [&](std::size_t task, int) {
        const auto [seed, variant] = todo[task];
        return becomeEpisode(childArguments(config, options, seed, variant, file(task, "tmp", ".json")),
                             file(task, "logs", ".log"));
      },
      [&](std::size_t task, const util::ChildEnd& end) {
        const auto [seed, variant] = todo[task];
        const fs::path result_file = file(task, "tmp", ".json"), log = file(task, "logs", ".log");
        const int code = end.exit_status;
        nlohmann::json result;
        if (code == 0 || code == 1) {
          std::ifstream in(result_file);
          result = nlohmann::json::parse(in, nullptr, false);
        }
        if ((code == 0 || code == 1) && !result.is_discarded() && result.contains("steps")) {
          const nlohmann::json record = {{"seed", seed},
                                         {"variant", name(task)},
                                         {"exit_status", code},
                                         {"wall_s", end.wallSeconds()},
                                         {"result", result}};
          writeEpisode(options.dir, name(task), seed, record);
          fs::remove(result_file);
          progress.ran(variant, result);
          line.show(progress.text(line.elapsedSeconds()));
          return true;
        }
        line.erase();
        if (!end.ran()) {
          std::cerr << "eval: cannot start a worker process\n";
          status = 1;
          return false;
        }
        if (code == 2) {
          std::cerr << "eval: episode seed " << seed << " variant " << name(task) << ": invalid input, stopping (log "
                    << log.string() << "):\n" << lastLines(log, 6);
          status = 2;
          return false;
        }
        // A crash, a hang or a result that cannot be read is the episode's failure, not a gap
        // in the figures: recorded, so that the rates count it.
        const std::string why = end.timed_out ? "ran past the episode time limit of " +
                                                    std::to_string(long(options.episode_time_limit_s)) + " s"
                                : code == 0 || code == 1 ? "left no readable result (" + end.describe() + ")"
                                                         : end.describe();
        const nlohmann::json record = unfinishedEpisode(seed, name(task), why, code, end.wallSeconds());
        writeEpisode(options.dir, name(task), seed, record);
        fs::remove(result_file);
        progress.ran(variant, record["result"]);
        std::cerr << "eval: episode seed " << seed << " variant " << name(task) << " did not finish (" << why
                  << "; log " << log.string() << "): counted as a failure\n" << lastLines(log, 6);
        if (status == 0) status = 1;
        return true;
      });
  line.keep();  // on a terminal the last progress line stays, above what follows
  return status;
}

}  // namespace servotree::eval
