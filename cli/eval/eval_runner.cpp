#include "eval_runner.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include "eval_report.hpp"

namespace servotree::cli::eval {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct Running {
  std::uint64_t seed = 0;
  int variant = 0;
  fs::path result;  // the child's --result, a temporary file of this run
  Clock::time_point started;
};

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

// fork + exec rather than posix_spawn: the child asks to be killed when the evaluation dies, so
// an interrupted evaluation leaves no episode running (and its temporary result is never used).
pid_t launch(const std::vector<std::string>& args, const fs::path& log) {
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid != 0) return pid;
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(127);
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
  ::_exit(127);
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

// The progress display: episodes done, success so far per variant, rate and time left.
class Progress {
 public:
  Progress(const EvalConfig& config, std::size_t total, std::size_t resumed)
      : config_(config), total_(total), done_(resumed), resumed_(resumed), tty_(::isatty(2)),
        first_(config.variants.size(), 0), all_(config.variants.size(), 0), count_(config.variants.size(), 0) {}

  void add(int variant, const nlohmann::json& result) {
    ++count_[variant];
    const nlohmann::json& steps = result["steps"];
    first_[variant] += !steps.empty() && steps[0].value("verdict", "") == "inserted";
    all_[variant] += result.value("inserted", -1) == int(result["blocks"].size());
  }
  void finished() { ++done_; }
  void show() {
    std::ostringstream line;
    line << "eval: " << done_ << "/" << total_ << " episodes";
    for (std::size_t v = 0; v < config_.variants.size(); ++v)
      line << " | " << config_.variants[v].name << " first " << first_[v] << "/" << count_[v] << " all " << all_[v]
           << "/" << count_[v];
    const double minutes = std::chrono::duration<double>(Clock::now() - start_).count() / 60.0;
    const std::size_t ran = done_ - resumed_;
    if (ran > 0 && minutes > 0) {
      const double per_minute = double(ran) / minutes;
      line << " | " << std::fixed << std::setprecision(1) << per_minute << " episodes/min, "
           << double(total_ - done_) / per_minute << " min left";
    }
    if (tty_) std::cerr << "\r" << line.str() << "\033[K" << std::flush;
    else std::cerr << line.str() << "\n";
  }
  void end() {
    if (tty_) std::cerr << "\n";
  }

 private:
  const EvalConfig& config_;
  std::size_t total_, done_, resumed_;
  bool tty_;
  std::vector<long> first_, all_, count_;
  Clock::time_point start_ = Clock::now();
};

}  // namespace

int runEpisodes(const EvalConfig& config, const RunOptions& options) {
  const fs::path tmp_dir = options.dir / "tmp";
  // What an interrupted run left half-done is thrown away: only renamed records count.
  fs::remove_all(tmp_dir);
  fs::create_directories(tmp_dir);
  fs::create_directories(options.dir / "logs");
  const auto episodes = config.shardEpisodes();
  std::vector<std::pair<std::uint64_t, int>> todo;
  std::vector<std::pair<int, nlohmann::json>> kept;  // (variant, result) of finished episodes
  for (const auto& [seed, variant] : episodes) {
    nlohmann::json done = readEpisode(options.dir, config.variants[std::size_t(variant)].name, seed);
    if (done.is_null()) todo.emplace_back(seed, variant);
    else kept.emplace_back(variant, std::move(done["result"]));
  }
  const std::size_t resumed = kept.size();
  Progress progress(config, episodes.size(), resumed);
  for (const auto& [variant, result] : kept) progress.add(variant, result);
  if (resumed > 0) std::cerr << "eval: " << resumed << " of " << episodes.size() << " episodes already done, kept\n";

  std::map<pid_t, Running> running;
  std::size_t next = 0;
  int status = 0;
  bool stop = false;
  while ((next < todo.size() && !stop) || !running.empty()) {
    while (!stop && next < todo.size() && int(running.size()) < options.jobs) {
      const auto [seed, variant] = todo[next++];
      const std::string& name = config.variants[std::size_t(variant)].name;
      Running r{seed, variant, tmp_dir / (name + "_" + std::to_string(seed) + ".json"), Clock::now()};
      const fs::path log = options.dir / "logs" / (name + "_" + std::to_string(seed) + ".log");
      const pid_t pid = launch(childArguments(config, options, seed, variant, r.result), log);
      if (pid < 0) {
        std::cerr << "eval: cannot start a worker process\n";
        return 1;
      }
      running[pid] = r;
    }
    int wstatus = 0;
    const pid_t pid = ::waitpid(-1, &wstatus, 0);
    if (pid < 0) break;
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const Running r = it->second;
    running.erase(it);
    const std::string& name = config.variants[std::size_t(r.variant)].name;
    const fs::path log = options.dir / "logs" / (name + "_" + std::to_string(r.seed) + ".log");
    const int code = WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : -1;
    nlohmann::json result;
    if (code == 0 || code == 1) {
      std::ifstream in(r.result);
      result = nlohmann::json::parse(in, nullptr, false);
    }
    if ((code == 0 || code == 1) && !result.is_discarded() && result.contains("steps")) {
      nlohmann::json record = {{"seed", r.seed},
                               {"variant", name},
                               {"exit_status", code},
                               {"wall_s", std::chrono::duration<double>(Clock::now() - r.started).count()},
                               {"result", result}};
      writeAtomically(episodeFile(options.dir, name, r.seed), record.dump(1) + "\n");
      fs::remove(r.result);
      progress.add(r.variant, result);
      progress.finished();
      progress.show();
      continue;
    }
    progress.end();
    if (code == 2) {
      std::cerr << "eval: episode seed " << r.seed << " variant " << name
                << ": invalid input, stopping (log " << log.string() << "):\n" << lastLines(log, 6);
      status = 2;
      stop = true;
    } else {
      std::cerr << "eval: episode seed " << r.seed << " variant " << name << " failed ("
                << (WIFSIGNALED(wstatus) ? "signal " + std::to_string(WTERMSIG(wstatus)) : "exit " + std::to_string(code))
                << "; log " << log.string() << "); a rerun tries it again:\n" << lastLines(log, 6);
      if (status == 0) status = 1;
    }
  }
  progress.end();
  return status;
}

}  // namespace servotree::cli::eval
