#include "servotree/sim_servo/pool_folders.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "servotree/servo/demo.hpp"

namespace servotree::sim_servo {
namespace fs = std::filesystem;

namespace {

constexpr const char* kLockFile = ".record.lock";

std::string framePath(const char* kind, std::size_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "%s/%06zu.png", kind, index);
  return name;
}

// A folder a save could have left or a person could have emptied: something to redo. Anything
// else (a person's own folder that happens to have a demo's name) is left alone.
bool looksLikeDemoFolder(const fs::path& dir) {
  std::error_code ec;
  fs::directory_iterator it(dir, ec), end;
  if (ec) return false;
  if (it == end) return true;
  for (; it != end; it.increment(ec)) {
    if (ec) return false;
    const std::string n = it->path().filename().string();
    if (n == "demo.json" || n == "rgb" || n == "depth" || n == "mask") return true;
  }
  return false;
}

FolderCheck conflict(std::string why) { return {FolderState::kConflict, std::move(why), 0, 0}; }

// Why the manifest is not the job's demo at the run's resolution; empty when it is.
std::string mismatch(const servo::Demonstration& manifest, const PoolJob& job, const PoolSettings& settings) {
  if (manifest.task != settings.scene || manifest.scene_seed != job.seed || manifest.target_object != job.object)
    return "holds a demo of '" + manifest.target_object + "', seed " + std::to_string(manifest.scene_seed) +
           ", scene '" + manifest.task + "', not '" + job.object + "', seed " + std::to_string(job.seed) +
           ", scene '" + settings.scene + "'";
  if (manifest.intrinsics.width != settings.width_px || manifest.intrinsics.height != settings.height_px)
    return "was recorded at " + std::to_string(manifest.intrinsics.width) + "x" +
           std::to_string(manifest.intrinsics.height) + ", this run asks for " + std::to_string(settings.width_px) +
           "x" + std::to_string(settings.height_px);
  return "";
}

}  // namespace

FolderCheck inspectDemoFolder(const fs::path& dir, const PoolJob& job, const PoolSettings& settings) {
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(dir, ec))) return {};
  if (!fs::is_directory(dir, ec)) return conflict("exists and is not a folder");
  servo::Demonstration manifest;
  try {
    manifest = servo::loadDemonstrationManifest(dir);
  } catch (const std::exception& e) {
    if (!looksLikeDemoFolder(dir)) return conflict("exists and is not a demo folder");
    return {FolderState::kBroken, e.what(), 0, 0};
  }
  if (std::string why = mismatch(manifest, job, settings); !why.empty()) return conflict(std::move(why));
  // The manifest alone does not prove the images are there (a copy cut short, files deleted by
  // hand).
  for (std::size_t i = 0; i < manifest.frames.size(); ++i) {
    for (const char* kind : {"rgb", "depth", "mask"}) {
      const fs::path file = dir / framePath(kind, i);
      if (!fs::is_regular_file(file, ec) || fs::file_size(file, ec) == 0 || ec)
        return {FolderState::kBroken, "frame " + std::to_string(i) + ": " + framePath(kind, i) + " is missing or empty",
                0, 0};
    }
  }
  return {FolderState::kComplete, "", manifest.frames.size(), manifest.format_version};
}

bool poolIsComplete(const fs::path& pool, const std::vector<PoolJob>& jobs, const PoolSettings& settings) {
  for (const PoolJob& job : jobs)
    if (inspectDemoFolder(pool / job.name, job, settings).state != FolderState::kComplete) return false;
  return true;
}

int removeStaleTemporaries(const fs::path& pool, const std::string& name) {
  const std::string prefix = "." + name + ".tmp-";
  std::error_code ec;
  std::vector<fs::path> stale;
  for (fs::directory_iterator it(pool, ec), end; !ec && it != end; it.increment(ec))
    if (it->path().filename().string().compare(0, prefix.size(), prefix) == 0) stale.push_back(it->path());
  for (const fs::path& p : stale) fs::remove_all(p, ec);
  return static_cast<int>(stale.size());
}

PoolLock::PoolLock(const fs::path& pool) {
  fd_ = ::open((pool / kLockFile).c_str(), O_RDWR | O_CREAT, 0644);
  if (fd_ < 0)
    error_ = std::string("cannot create ") + (pool / kLockFile).string() + ": " + std::strerror(errno);
  else if (::flock(fd_, LOCK_EX | LOCK_NB) != 0)
    error_ = "another `servotree record` is writing " + pool.string() + " (wait for it, or use another --out)";
}

PoolLock::~PoolLock() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace servotree::sim_servo
