#include "bench_pool.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "servotree/servo/demo.hpp"

extern char** environ;

namespace servotree::bench {

namespace fs = std::filesystem;

namespace {

constexpr int kPoolSeeds = 10;  // scenes 0-9, as the default pool of `run --sim`

// Runs a program with its arguments (no shell), its output going to ours. Returns the exit status.
int runProgram(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0)
    throw std::runtime_error("cannot start " + args[0]);
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) throw std::runtime_error("lost track of " + args[0]);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace

BenchPool::BenchPool(std::optional<fs::path> given)
    : given_(std::move(given)), scene_(sim::loadScene(sim::resolveScenePath("shape_sorting"))) {}

bool BenchPool::holdsEveryDemo(const fs::path& dir) const {
  std::set<std::string> names;
  try {
    const servo::DemoSet set = servo::DemoSet::load(dir);
    for (const servo::DemoSetEntry& e : set.entries()) names.insert(e.demo.name);
  } catch (const servo::DemoFormatError&) {
    return false;  // absent, empty or a demo half written: the recorder redoes what is missing
  }
  for (int seed = 0; seed < kPoolSeeds; ++seed)
    for (const sim::BlockSpec& b : scene_.blocks)
      if (!names.count(b.name + "_" + std::to_string(seed))) return false;
  return true;
}

void BenchPool::record(const fs::path& dir) const {
  std::fprintf(stderr,
               "bench_nodes: recording the benchmark pool (%d scenes x %zu blocks, once) into %s\n"
               "bench_nodes: (or pass --pool=DIR / SERVOTREE_BENCH_POOL to reuse a pool)\n",
               kPoolSeeds, scene_.blocks.size(), dir.string().c_str());
  const auto start = std::chrono::steady_clock::now();
  // Two workers, as `run --sim` records its default pool; the demos do not depend on it.
  const int status = runProgram({SERVOTREE_COMMAND, "record", "--scene", "shape_sorting", "--seeds",
                                 "0-" + std::to_string(kPoolSeeds - 1), "--objects", "all", "-j", "2", "--out",
                                 dir.string()});
  if (status != 0 || !holdsEveryDemo(dir))
    throw std::runtime_error("recording the benchmark pool into " + dir.string() + " failed (servotree record exit " +
                             std::to_string(status) + ")");
  std::fprintf(stderr, "bench_nodes: pool recorded in %.0f s\n",
               std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

const fs::path& BenchPool::dir() {
  if (ready_) return dir_;
  if (given_) {
    dir_ = *given_;
    try {
      (void)servo::DemoSet::load(dir_);
    } catch (const servo::DemoFormatError& e) {
      throw std::runtime_error("--pool / SERVOTREE_BENCH_POOL " + dir_.string() + ": " + e.what());
    }
  } else {
    dir_ = fs::path(SERVOTREE_BENCH_POOL_DIR);
    if (!holdsEveryDemo(dir_)) record(dir_);
  }
  ready_ = true;
  return dir_;
}

servo::DemoSet BenchPool::load() { return servo::DemoSet::load(dir()); }

}  // namespace servotree::bench
