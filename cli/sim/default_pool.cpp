#include "default_pool.hpp"

#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <stdexcept>
#include <vector>

#include "command.hpp"
#include "pool_printing.hpp"
#include "servotree/sim_servo/pool_folders.hpp"

namespace servotree::cli {
namespace fs = std::filesystem;

namespace {

constexpr std::uint64_t kDefaultPoolSeeds = 10;

fs::path cacheRoot() {
  if (const char* own = std::getenv("SERVOTREE_CACHE"); own && *own) return own;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return fs::path(xdg) / "servotree";
  if (const char* home = std::getenv("HOME"); home && *home) return fs::path(home) / ".cache" / "servotree";
  return fs::temp_directory_path() / "servotree-cache";
}

}  // namespace

fs::path ensureDefaultPool(const sim::SceneSpec& nominal_scene) {
  const sim::SceneSpec& scene = nominal_scene;
  sim_servo::PoolRequest request;
  request.dir = cacheRoot() / "pools" / (scene.name + "-seeds-0-" + std::to_string(kDefaultPoolSeeds - 1));
  request.settings.scene = scene.name;
  request.settings.width_px = scene.wrist_camera.width_px;
  request.settings.height_px = scene.wrist_camera.height_px;
  std::vector<std::uint64_t> seeds;
  for (std::uint64_t s = 0; s < kDefaultPoolSeeds; ++s) seeds.push_back(s);
  request.jobs = sim_servo::makeJobs(seeds, sim_servo::allBlocks(scene));
  if (sim_servo::poolIsComplete(request.dir, request.jobs, request.settings)) return request.dir;
  std::cerr << "servotree run: recording the default demonstration pool (" << request.jobs.size()
            << " demos, once) into " << request.dir.string() << "\n";
  request.workers = 2;
  PoolPrinter printer;
  const int status = printer.report(sim_servo::recordPool(scene, request, printer));
  if (status == kInvalidInput)
    throw std::invalid_argument("the default pool at " + request.dir.string() + " cannot be recorded");
  if (status != kSuccess)
    std::cerr << "servotree run: some demonstrations of the default pool failed; using the others\n";
  return request.dir;
}

}  // namespace servotree::cli
