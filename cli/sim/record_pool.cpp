#include "record_pool.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "command.hpp"
#include "recording_to_demo.hpp"
#include "servotree/checks/servo_trial.hpp"
#include "servotree/servo/demo.hpp"
#include "servotree/sim/placement.hpp"
#include "servotree/sim/recorder.hpp"
#include "sim_cli_util.hpp"

namespace servotree::cli::pool {
namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

// Far more than any pool needs; stops "0-99999999999" from filling memory before anything runs.
constexpr std::size_t kMaxSeeds = 100000;
constexpr const char* kIndexFormat = "servotree-demo-pool";
constexpr int kIndexFormatVersion = 1;
constexpr const char* kIndexFile = "index.json";
// Held (flock) for the whole run, by the workers too: two runs writing one pool would record the
// same demos twice and race on the index.
constexpr const char* kLockFile = ".record.lock";

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> items;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = text.find(separator, start);
    items.push_back(text.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) return items;
    start = end + 1;
  }
}

bool startsWith(const std::string& s, const std::string& prefix) { return s.compare(0, prefix.size(), prefix) == 0; }

const char* statusName(JobStatus s) {
  switch (s) {
    case JobStatus::kOk: return "ok";
    case JobStatus::kExpertFailed: return "expert_failed";
    case JobStatus::kError: return "error";
    case JobStatus::kPending: break;
  }
  return "pending";
}

JobStatus statusFromName(const std::string& s) {
  if (s == "ok") return JobStatus::kOk;
  if (s == "expert_failed") return JobStatus::kExpertFailed;
  if (s == "error") return JobStatus::kError;
  return JobStatus::kPending;
}

std::string framePath(const char* kind, std::size_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "%s/%06zu.png", kind, index);
  return name;
}

// A folder saveDemonstration could have left or a person could have emptied: something to redo.
// Anything else (a person's own folder that happens to have a demo's name) is left alone.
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

std::string formatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = std::lround(seconds);
  std::ostringstream out;
  if (s < 60) out << s << " s";
  else if (s < 3600) out << s / 60 << " min " << std::setw(2) << std::setfill('0') << s % 60 << " s";
  else out << s / 3600 << " h " << std::setw(2) << std::setfill('0') << (s % 3600) / 60 << " min";
  return out.str();
}

double roundMs(double v) { return std::round(v * 1000.0) / 1000.0; }

// Far more than the way back from the box to the home pose takes at the default speed (about
// 3 s, 60 control periods).
constexpr int kMaxPeriodsToHome = 400;

// Takes `blocks` off, top first, each into its own hole, then goes back to the pose the episode
// started at: every demo starts at the scene's home pose, where GoHome brings the live robot
// before it selects, so first frames compare like with like.
void takeOff(sim::SimRobot& robot, const std::vector<std::string>& blocks) {
  const Eigen::Isometry3d T_base_home = robot.world().T_base_tcp();
  const sim::SequenceResult taken = sim::runSequence(robot, blocks);
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    const sim::EpisodeResult& r = taken.results[k];
    if (!r.success)
      throw TakeOffFailed("taking " + blocks[k] + " off first: " +
                          (r.failure.empty() ? std::string("it did not end in its hole") : r.failure));
  }
  const robot::CommandResult home = robot.commandTcp(robot::TcpTarget::fullPose(T_base_home));
  if (!home) throw TakeOffFailed("back to the home pose after the take-off: " + home.error);
  int periods = 0;
  const robot::MotionReport report = checks::advanceUntilSettled(robot, kMaxPeriodsToHome, periods);
  if (report.state != robot::MotionState::kReached)
    throw TakeOffFailed("back to the home pose after the take-off: robot " + std::string(robot::toString(report.state)) +
                        (report.message.empty() ? "" : ": " + report.message));
}

std::string joined(const std::vector<std::string>& items) {
  std::string text;
  for (const std::string& item : items) text += (text.empty() ? "" : ", ") + item;
  return text;
}

Json optionalNumber(const std::optional<double>& v) { return v ? Json(roundMs(*v)) : Json(nullptr); }

// --- worker <-> parent: one line per finished job, tab-separated, the reason last ------------

std::string encodeResult(std::size_t job, const JobResult& r) {
  std::string reason = r.reason;
  for (char& c : reason)
    if (c == '\t' || c == '\n' || c == '\r') c = ' ';
  std::ostringstream line;
  line << std::setprecision(17) << job << '\t' << static_cast<int>(r.status) << '\t' << r.frames << '\t'
       << (r.wall_s ? *r.wall_s : -1.0) << '\t' << (r.sim_time_s ? *r.sim_time_s : -1.0) << '\t' << r.format_version
       << '\t' << reason << '\n';
  return line.str();
}

bool decodeResult(const std::string& line, std::size_t& job, JobResult& r) {
  const std::vector<std::string> f = split(line, '\t');
  if (f.size() < 7) return false;
  try {
    job = std::stoull(f[0]);
    r.status = static_cast<JobStatus>(std::stoi(f[1]));
    r.frames = std::stoull(f[2]);
    const double wall = std::stod(f[3]), sim = std::stod(f[4]);
    if (wall >= 0) r.wall_s = wall;
    if (sim >= 0) r.sim_time_s = sim;
    r.format_version = std::stoi(f[5]);
  } catch (const std::exception&) {
    return false;
  }
  r.reason = f[6];
  for (std::size_t i = 7; i < f.size(); ++i) r.reason += " " + f[i];
  return true;
}

bool writeAll(int fd, const std::string& data) {
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = ::write(fd, data.data() + done, data.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

// --- the terminal -------------------------------------------------------------------------------

// Demo lines go to stdout, the progress line to stderr. On a terminal the progress line is
// redrawn in place (and erased before a demo line, which may share the terminal); otherwise it
// is one line per finished demo, so logs stay readable.
class Progress {
 public:
  Progress(std::size_t total, std::size_t kept, std::size_t to_record, int workers)
      : total_(total), kept_(kept), to_record_(to_record), workers_(workers), tty_(::isatty(STDERR_FILENO) == 1),
        start_(std::chrono::steady_clock::now()) {}

  bool tty() const { return tty_; }

  void demoLine(const std::string& text) {
    erase();
    std::cout << text << "\n" << std::flush;
  }

  void finished() { ++finished_; }

  void draw(bool after_demo) {
    if (!tty_ && !after_demo) return;
    const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    std::ostringstream line;
    line << "progress " << kept_ + finished_ << "/" << total_ << " demos";
    if (kept_) line << " (" << kept_ << " kept)";
    line << ", " << workers_ << (workers_ == 1 ? " worker" : " workers");
    if (finished_ > 0 && elapsed_s > 0) {
      const double per_min = 60.0 * static_cast<double>(finished_) / elapsed_s;
      line << ", " << std::fixed << std::setprecision(1) << per_min << " demos/min";
      if (finished_ < to_record_)
        line << ", about " << formatDuration(static_cast<double>(to_record_ - finished_) * elapsed_s / finished_)
             << " left";
    } else {
      line << ", " << formatDuration(elapsed_s) << " so far";
    }
    if (tty_) {
      std::cerr << "\r\033[K" << line.str() << std::flush;
      shown_ = true;
    } else {
      std::cerr << line.str() << "\n" << std::flush;
    }
  }

  void erase() {
    if (tty_ && shown_) std::cerr << "\r\033[K" << std::flush;
    shown_ = false;
  }

 private:
  std::size_t total_, kept_, to_record_, finished_ = 0;
  int workers_;
  bool tty_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_;
};

std::string demoLine(const PoolJob& job, const JobResult& r, std::size_t name_width) {
  std::ostringstream line;
  line << std::left << std::setw(static_cast<int>(name_width)) << job.name << "  ";
  std::string what;
  switch (r.status) {
    case JobStatus::kOk: what = r.kept ? "kept" : "ok"; break;
    case JobStatus::kExpertFailed: what = "expert failed: " + r.reason; break;
    case JobStatus::kError: what = "error: " + r.reason; break;
    case JobStatus::kPending: what = "not recorded"; break;
  }
  line << std::setw(14) << what;
  if (r.frames > 0) line << "  " << std::right << std::setw(5) << r.frames << " frames";
  if (r.wall_s && !r.kept) line << "  " << std::fixed << std::setprecision(1) << *r.wall_s << " s";
  return line.str();
}

class PoolLock {
 public:
  explicit PoolLock(const fs::path& dir) {
    fd_ = ::open((dir / kLockFile).c_str(), O_RDWR | O_CREAT, 0644);
    if (fd_ < 0) {
      error_ = std::string("cannot create ") + (dir / kLockFile).string() + ": " + std::strerror(errno);
    } else if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      error_ = "another `servotree record` is writing " + dir.string() + " (wait for it, or use another --out)";
    }
  }
  ~PoolLock() {
    if (fd_ >= 0) ::close(fd_);
  }
  PoolLock(const PoolLock&) = delete;
  PoolLock& operator=(const PoolLock&) = delete;
  const std::string& error() const { return error_; }

 private:
  int fd_ = -1;
  std::string error_;
};

[[noreturn]] void workerMain(int fd, const sim::SceneSpec& scene, const PoolRequest& request,
                             const std::vector<std::size_t>& share) {
  for (const std::size_t i : share) {
    const JobResult r = recordJob(scene, request.jobs[i], request.settings, request.dir);
    if (!writeAll(fd, encodeResult(i, r))) ::_exit(3);
  }
  ::close(fd);
  // _exit: the parent's atexit handlers and static destructors belong to the parent.
  ::_exit(0);
}

JobResult errorResult(const std::string& why) {
  JobResult r;
  r.status = JobStatus::kError;
  r.reason = why;
  return r;
}

std::string describeWaitStatus(int status) {
  if (WIFSIGNALED(status)) return std::string("killed by signal ") + std::to_string(WTERMSIG(status)) + " (" +
                                  strsignal(WTERMSIG(status)) + ")";
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  return "stopped";
}

}  // namespace

bool parseSeedList(const std::string& text, std::vector<std::uint64_t>& seeds, std::string& error) {
  seeds.clear();
  const std::string expected = "expected A-B, A,B,C or a mix such as 0-4,7";
  if (text.empty()) {
    error = "empty (" + expected + ")";
    return false;
  }
  std::set<std::uint64_t> seen;
  for (const std::string& item : split(text, ',')) {
    if (item.empty()) {
      error = "empty item (" + expected + ")";
      return false;
    }
    std::uint64_t first = 0, last = 0;
    const std::size_t dash = item.find('-');
    const bool ok = dash == std::string::npos
                        ? sim_util::parseSeed(item, first) && sim_util::parseSeed(item, last)
                        : sim_util::parseSeed(item.substr(0, dash), first) &&
                              sim_util::parseSeed(item.substr(dash + 1), last);
    if (!ok) {
      error = "'" + item + "' is neither a seed N nor a range A-B of non-negative integers";
      return false;
    }
    if (last < first) {
      error = "range " + item + " runs backwards (A-B needs A <= B)";
      return false;
    }
    if (last - first >= kMaxSeeds) {
      error = "range " + item + " has more than " + std::to_string(kMaxSeeds) + " seeds";
      return false;
    }
    for (std::uint64_t s = first;; ++s) {
      if (seen.insert(s).second) seeds.push_back(s);
      if (s == last) break;
    }
    if (seeds.size() > kMaxSeeds) {
      error = "more than " + std::to_string(kMaxSeeds) + " seeds";
      return false;
    }
  }
  return true;
}

bool parseObjectList(const std::string& text, const sim::SceneSpec& scene, std::vector<std::string>& objects,
                     std::string& error) {
  objects.clear();
  if (text == "all") {
    for (const auto& b : scene.blocks) objects.push_back(b.name);
    return true;
  }
  for (const std::string& item : split(text, ',')) {
    try {
      if (item.empty()) throw sim::SceneError("empty item");
      scene.blockIndex(item);
    } catch (const sim::SceneError& e) {
      error = item.empty() ? std::string("empty item (expected 'all' or names such as square,circle)")
                           : std::string(e.what());
      return false;
    }
    if (std::find(objects.begin(), objects.end(), item) == objects.end()) objects.push_back(item);
  }
  return true;
}

std::vector<std::string> blocksAbove(const sim::SceneSpec& scene, std::uint64_t seed, const std::string& object) {
  const int target = scene.blockIndex(object);
  if (scene.placement.mode != sim::PlacementMode::kTower) return {};
  // One stack: every block whose centre lies higher is on top of this one.
  const std::vector<Eigen::Isometry3d> poses = sim::drawBlockPoses(scene, seed);
  std::vector<int> above;
  for (int b = 0; b < static_cast<int>(poses.size()); ++b)
    if (poses[b].translation().z() > poses[target].translation().z()) above.push_back(b);
  std::sort(above.begin(), above.end(),
            [&poses](int a, int b) { return poses[a].translation().z() > poses[b].translation().z(); });
  std::vector<std::string> names;
  for (const int b : above) names.push_back(scene.blocks[b].name);
  return names;
}

std::vector<std::string> takeBlocksAboveOffFirst(sim::RecordOptions& options, const sim::SceneSpec& scene,
                                                 std::uint64_t seed, const std::string& object) {
  std::vector<std::string> above = blocksAbove(scene, seed, object);
  if (!above.empty()) options.before_recording = [above](sim::SimRobot& robot) { takeOff(robot, above); };
  return above;
}

std::vector<PoolJob> makeJobs(const std::vector<std::uint64_t>& seeds, const std::vector<std::string>& objects) {
  std::vector<PoolJob> jobs;
  for (const std::uint64_t seed : seeds)
    for (const std::string& object : objects) jobs.push_back({object + "_" + std::to_string(seed), object, seed});
  return jobs;
}

FolderCheck inspectDemoFolder(const fs::path& dir, const PoolJob& job, const PoolSettings& settings) {
  FolderCheck check;
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(dir, ec))) return check;
  if (!fs::is_directory(dir, ec)) {
    check.state = FolderState::kConflict;
    check.why = "exists and is not a folder";
    return check;
  }
  servo::Demonstration manifest;
  try {
    manifest = servo::loadDemonstrationManifest(dir);
  } catch (const std::exception& e) {
    const bool demo_like = looksLikeDemoFolder(dir);
    check.state = demo_like ? FolderState::kBroken : FolderState::kConflict;
    check.why = demo_like ? e.what() : "exists and is not a demo folder";
    return check;
  }
  if (manifest.task != settings.scene || manifest.scene_seed != job.seed || manifest.target_object != job.object) {
    check.state = FolderState::kConflict;
    check.why = "holds a demo of '" + manifest.target_object + "', seed " + std::to_string(manifest.scene_seed) +
                ", scene '" + manifest.task + "', not '" + job.object + "', seed " + std::to_string(job.seed) +
                ", scene '" + settings.scene + "'";
    return check;
  }
  if (manifest.intrinsics.width != settings.width_px || manifest.intrinsics.height != settings.height_px) {
    check.state = FolderState::kConflict;
    check.why = "was recorded at " + std::to_string(manifest.intrinsics.width) + "x" +
                std::to_string(manifest.intrinsics.height) + ", this run asks for " +
                std::to_string(settings.width_px) + "x" + std::to_string(settings.height_px);
    return check;
  }
  // The manifest alone does not prove the images are there (a copy cut short, files deleted by
  // hand); decoding every PNG would cost as much as writing them, so a present, non-empty file
  // counts.
  for (std::size_t i = 0; i < manifest.frames.size(); ++i) {
    for (const char* kind : {"rgb", "depth", "mask"}) {
      const fs::path file = dir / framePath(kind, i);
      if (!fs::is_regular_file(file, ec) || fs::file_size(file, ec) == 0 || ec) {
        check.state = FolderState::kBroken;
        check.why = "frame " + std::to_string(i) + ": " + framePath(kind, i) + " is missing or empty";
        return check;
      }
    }
  }
  check.state = FolderState::kComplete;
  check.frames = manifest.frames.size();
  check.format_version = manifest.format_version;
  return check;
}

int removeStaleTemporaries(const fs::path& pool, const std::string& name) {
  const std::string prefix = "." + name + ".tmp-";
  std::error_code ec;
  std::vector<fs::path> stale;
  for (fs::directory_iterator it(pool, ec), end; !ec && it != end; it.increment(ec))
    if (startsWith(it->path().filename().string(), prefix)) stale.push_back(it->path());
  for (const fs::path& p : stale) fs::remove_all(p, ec);
  return static_cast<int>(stale.size());
}

std::vector<std::size_t> workerShare(std::size_t count, int worker, int workers) {
  std::vector<std::size_t> share;
  for (std::size_t i = static_cast<std::size_t>(worker); i < count; i += static_cast<std::size_t>(workers))
    share.push_back(i);
  return share;
}

JobResult recordJob(const sim::SceneSpec& scene, const PoolJob& job, const PoolSettings& settings,
                    const fs::path& pool) {
  const auto t0 = std::chrono::steady_clock::now();
  JobResult r;
  try {
    sim::RecordOptions options;
    options.width_px = settings.width_px;
    options.height_px = settings.height_px;
    options.depth_noise.enabled = settings.depth_noise;
    takeBlocksAboveOffFirst(options, scene, job.seed, job.object);
    const sim::Recording rec = sim::recordExpertEpisode(scene, job.seed, job.object, options);
    r.frames = rec.frames.size();
    r.sim_time_s = rec.result.sim_time_s;
    if (rec.result.success) {
      servo::saveDemonstration(sim_util::toDemonstration(rec, job.name), pool / job.name, false);
      r.status = JobStatus::kOk;
      r.format_version = servo::kDemoFormatVersion;
    } else {
      r.status = JobStatus::kExpertFailed;
      r.reason = rec.result.failure.empty() ? "the block did not end in its hole" : rec.result.failure;
    }
  } catch (const TakeOffFailed& e) {
    r.status = JobStatus::kExpertFailed;
    r.reason = e.what();
  } catch (const std::exception& e) {
    r.status = JobStatus::kError;
    r.reason = e.what();
  } catch (...) {
    r.status = JobStatus::kError;
    r.reason = "unknown exception";
  }
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

void writeIndex(const fs::path& pool, const PoolSettings& settings, const sim::SceneSpec& scene,
                std::vector<IndexEntry> entries) {
  auto blockOrder = [&scene](const std::string& object) {
    for (std::size_t i = 0; i < scene.blocks.size(); ++i)
      if (scene.blocks[i].name == object) return i;
    return scene.blocks.size();
  };
  std::stable_sort(entries.begin(), entries.end(), [&](const IndexEntry& a, const IndexEntry& b) {
    if (a.job.seed != b.job.seed) return a.job.seed < b.job.seed;
    const std::size_t oa = blockOrder(a.job.object), ob = blockOrder(b.job.object);
    if (oa != ob) return oa < ob;
    return a.job.name < b.job.name;
  });
  // An entry carried over from an index written by hand may name a block the scene lacks.
  auto takenOffFirst = [&scene](const PoolJob& job) {
    try {
      return blocksAbove(scene, job.seed, job.object);
    } catch (const sim::SceneError&) {
      return std::vector<std::string>{};
    }
  };
  std::size_t present = 0, failed = 0, errors = 0, pending = 0;
  Json demos = Json::array();
  for (const IndexEntry& e : entries) {
    const JobResult& r = e.result;
    present += r.status == JobStatus::kOk;
    failed += r.status == JobStatus::kExpertFailed;
    errors += r.status == JobStatus::kError;
    pending += r.status == JobStatus::kPending;
    Json d;
    d["name"] = e.job.name;
    d["object"] = e.job.object;
    d["seed"] = e.job.seed;
    d["taken_off_first"] = takenOffFirst(e.job);
    d["status"] = statusName(r.status);
    d["kept"] = r.kept;
    d["frames"] = r.frames;
    d["reason"] = r.reason;
    d["wall_s"] = optionalNumber(r.wall_s);
    d["sim_time_s"] = optionalNumber(r.sim_time_s);
    d["format_version"] = r.format_version > 0 ? Json(r.format_version) : Json(nullptr);
    demos.push_back(std::move(d));
  }
  Json index;
  index["format"] = kIndexFormat;
  index["format_version"] = kIndexFormatVersion;
  index["scene"] = settings.scene;
  index["resolution"] = {{"width", settings.width_px}, {"height", settings.height_px}};
  index["depth_noise"] = settings.depth_noise ? "d435" : "off";
  index["demo_format_version"] = servo::kDemoFormatVersion;
  index["summary"] = {{"demos", entries.size()},
                      {"present", present},
                      {"expert_failed", failed},
                      {"errors", errors},
                      {"pending", pending}};
  index["demos"] = std::move(demos);
  const std::string text = index.dump(2) + "\n";

  const fs::path target = pool / kIndexFile;
  const fs::path temp = pool / ("." + std::string(kIndexFile) + ".tmp-" + std::to_string(::getpid()));
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw std::runtime_error(temp.string() + ": cannot write: " + std::strerror(errno));
  // fsync before the rename: after a power cut the index is the old one or the new one, not empty.
  const bool written = writeAll(fd, text) && ::fsync(fd) == 0;
  const int saved_errno = errno;
  ::close(fd);
  if (!written) {
    std::error_code ec;
    fs::remove(temp, ec);
    throw std::runtime_error(temp.string() + ": cannot write: " + std::strerror(saved_errno));
  }
  fs::rename(temp, target);
}

std::optional<PoolIndex> readIndex(const fs::path& pool) {
  const fs::path file = pool / kIndexFile;
  std::error_code ec;
  if (!fs::exists(file, ec)) return std::nullopt;
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot open");
  try {
    const Json j = Json::parse(in);
    if (!j.is_object() || j.value("format", std::string()) != kIndexFormat)
      throw std::runtime_error("not a servotree pool index (\"format\" is not \"" + std::string(kIndexFormat) + "\")");
    PoolIndex index;
    index.settings.scene = j.at("scene").get<std::string>();
    index.settings.width_px = j.at("resolution").at("width").get<int>();
    index.settings.height_px = j.at("resolution").at("height").get<int>();
    index.settings.depth_noise = j.value("depth_noise", std::string("off")) == "d435";  // older pools: exact depth
    for (const Json& d : j.at("demos")) {
      IndexEntry e;
      e.job.name = d.at("name").get<std::string>();
      e.job.object = d.at("object").get<std::string>();
      e.job.seed = d.at("seed").get<std::uint64_t>();
      e.result.status = statusFromName(d.value("status", std::string()));
      e.result.kept = d.value("kept", false);
      e.result.frames = d.value("frames", std::size_t{0});
      e.result.reason = d.value("reason", std::string());
      if (d.contains("wall_s") && d["wall_s"].is_number()) e.result.wall_s = d["wall_s"].get<double>();
      if (d.contains("sim_time_s") && d["sim_time_s"].is_number()) e.result.sim_time_s = d["sim_time_s"].get<double>();
      if (d.contains("format_version") && d["format_version"].is_number_integer())
        e.result.format_version = d["format_version"].get<int>();
      index.entries.push_back(std::move(e));
    }
    return index;
  } catch (const std::exception& e) {
    throw std::runtime_error(file.string() + ": " + e.what());
  }
}

int recordPool(const sim::SceneSpec& scene, const PoolRequest& request) {
  const fs::path& dir = request.dir;
  const PoolSettings& settings = request.settings;
  const std::vector<PoolJob>& jobs = request.jobs;
  const std::string cmd = "servotree record: ";
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    std::cerr << cmd << dir.string() << " exists and is not a folder\n";
    return kInvalidInput;
  }
  std::optional<PoolLock> lock;
  if (!request.dry_run) {
    fs::create_directories(dir, ec);
    if (ec) {
      std::cerr << cmd << dir.string() << ": cannot create the folder: " << ec.message() << "\n";
      return kInvalidInput;
    }
    lock.emplace(dir);
    if (!lock->error().empty()) {
      std::cerr << cmd << lock->error() << "\n";
      return kInvalidInput;
    }
  }

  std::optional<PoolIndex> old;
  try {
    old = readIndex(dir);
  } catch (const std::exception& e) {
    // Every demo is judged by loading it, so a broken index loses nothing but old wall times.
    std::cerr << cmd << "warning: " << e.what() << " (ignored; the index is written again)\n";
  }
  if (old && (old->settings.scene != settings.scene || old->settings.width_px != settings.width_px ||
              old->settings.height_px != settings.height_px || old->settings.depth_noise != settings.depth_noise)) {
    auto noise = [](bool on) { return on ? ", depth noise d435" : ""; };
    std::cerr << cmd << (dir / kIndexFile).string() << ": this pool holds scene '" << old->settings.scene << "' at "
              << old->settings.width_px << "x" << old->settings.height_px << noise(old->settings.depth_noise)
              << "; this run asks for scene '" << settings.scene << "' at " << settings.width_px << "x"
              << settings.height_px << noise(settings.depth_noise)
              << " (use another --out, or the pool's settings)\n";
    return kInvalidInput;
  }
  std::map<std::string, IndexEntry> old_by_name;
  if (old)
    for (const IndexEntry& e : old->entries) old_by_name[e.job.name] = e;

  // Plan: what is kept, what is (re)done, what is in the way.
  std::vector<JobResult> results(jobs.size());
  std::vector<std::size_t> todo;
  std::vector<std::pair<std::size_t, std::string>> broken;
  std::vector<std::string> conflicts;
  std::set<std::string> names;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    names.insert(jobs[i].name);
    const FolderCheck c = inspectDemoFolder(dir / jobs[i].name, jobs[i], settings);
    switch (c.state) {
      case FolderState::kComplete: {
        JobResult& r = results[i];
        r.status = JobStatus::kOk;
        r.kept = true;
        r.frames = c.frames;
        r.format_version = c.format_version;
        const auto it = old_by_name.find(jobs[i].name);
        if (it != old_by_name.end() && it->second.result.status == JobStatus::kOk) {
          r.wall_s = it->second.result.wall_s;
          r.sim_time_s = it->second.result.sim_time_s;
        }
        break;
      }
      case FolderState::kBroken:
        broken.emplace_back(i, c.why);
        todo.push_back(i);
        break;
      case FolderState::kAbsent: todo.push_back(i); break;
      case FolderState::kConflict: conflicts.push_back((dir / jobs[i].name).string() + " " + c.why); break;
    }
  }
  if (!conflicts.empty()) {
    for (const std::string& c : conflicts) std::cerr << cmd << c << "\n";
    std::cerr << cmd << "nothing was recorded: move " << (conflicts.size() == 1 ? "it" : "them")
              << " away or use another --out\n";
    return kInvalidInput;
  }
  // Demos of earlier runs with other seeds or blocks stay in the index, checked again.
  std::vector<IndexEntry> carried;
  for (const auto& [name, entry] : old_by_name) {
    if (names.count(name)) continue;
    IndexEntry e = entry;
    if (e.result.status == JobStatus::kOk) {
      const FolderCheck c = inspectDemoFolder(dir / name, e.job, settings);
      e.result.kept = true;
      if (c.state != FolderState::kComplete) {
        e.result = JobResult{};
        e.result.reason = "no complete demo in the pool any more";
      }
    }
    carried.push_back(std::move(e));
  }

  std::size_t name_width = 4;
  for (const PoolJob& j : jobs) name_width = std::max(name_width, j.name.size());
  const std::size_t kept = jobs.size() - todo.size();

  if (request.dry_run) {
    std::set<std::size_t> broken_jobs;
    for (const auto& [i, why] : broken) broken_jobs.insert(i);
    for (std::size_t i = 0; i < jobs.size(); ++i) {
      std::cout << std::left << std::setw(static_cast<int>(name_width)) << jobs[i].name << "  object "
                << jobs[i].object << ", seed " << jobs[i].seed << ": ";
      const std::vector<std::string> above = blocksAbove(scene, jobs[i].seed, jobs[i].object);
      const std::string first = above.empty() ? "" : " after taking off " + joined(above);
      if (results[i].kept) std::cout << "kept (" << results[i].frames << " frames)\n";
      else if (broken_jobs.count(i)) std::cout << "to record again" << first << " (the folder does not load)\n";
      else std::cout << "to record" << first << "\n";
    }
    std::cout << "pool " << dir.string() << ": " << jobs.size() << " demos, " << kept << " kept, " << todo.size()
              << " to record\n";
    return kSuccess;
  }

  for (const auto& [i, why] : broken) {
    std::cerr << cmd << (dir / jobs[i].name).string() << " is not a complete demo (" << why
              << "); recording it again\n";
    fs::remove_all(dir / jobs[i].name, ec);
    if (ec) {
      std::cerr << cmd << (dir / jobs[i].name).string() << ": cannot remove: " << ec.message() << "\n";
      return kFailure;
    }
  }
  // The lock is held, so every save in progress belongs to this run: what is there is stale.
  for (const PoolJob& j : jobs) removeStaleTemporaries(dir, j.name);
  removeStaleTemporaries(dir, kIndexFile);

  auto saveIndex = [&] {
    std::vector<IndexEntry> entries = carried;
    for (std::size_t i = 0; i < jobs.size(); ++i) entries.push_back({jobs[i], results[i]});
    try {
      writeIndex(dir, settings, scene, std::move(entries));
    } catch (const std::exception& e) {
      std::cerr << cmd << "warning: " << e.what() << "\n";
    }
  };
  saveIndex();

  const auto t0 = std::chrono::steady_clock::now();
  const int workers = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(request.workers), todo.size()));
  Progress progress(jobs.size(), kept, todo.size(), std::max(workers, 1));
  for (std::size_t i = 0; i < jobs.size(); ++i)
    if (results[i].kept) progress.demoLine(demoLine(jobs[i], results[i], name_width));

  struct Worker {
    pid_t pid = -1;
    int fd = -1;
    std::string buffer;
    std::vector<std::size_t> jobs;
    std::set<std::size_t> reported;
  };
  std::vector<Worker> pool_workers;
  auto finish = [&](std::size_t i, const JobResult& r) {
    results[i] = r;
    progress.finished();
    progress.demoLine(demoLine(jobs[i], r, name_width));
    saveIndex();
    progress.draw(true);
  };

  if (workers > 0) {
    // Nothing buffered may be written twice by the children.
    std::cout.flush();
    std::cerr.flush();
    for (int w = 0; w < workers; ++w) {
      Worker worker;
      for (const std::size_t k : workerShare(todo.size(), w, workers)) worker.jobs.push_back(todo[k]);
      int fds[2];
      if (::pipe(fds) != 0) {
        const std::string why = std::string("cannot start a worker process: ") + std::strerror(errno);
        for (const std::size_t i : worker.jobs) finish(i, errorResult(why));
        continue;
      }
      // Nothing GL exists in this process: an EGL context does not survive fork(), so every
      // worker opens its own renderer (in recordJob) after it.
      const pid_t pid = ::fork();
      if (pid == 0) {
        ::close(fds[0]);
        for (const Worker& other : pool_workers) ::close(other.fd);
        workerMain(fds[1], scene, request, worker.jobs);
      }
      ::close(fds[1]);
      if (pid < 0) {
        ::close(fds[0]);
        const std::string why = std::string("cannot start a worker process: ") + std::strerror(errno);
        for (const std::size_t i : worker.jobs) finish(i, errorResult(why));
        continue;
      }
      worker.pid = pid;
      worker.fd = fds[0];
      pool_workers.push_back(std::move(worker));
    }
    progress.draw(false);

    auto closeWorker = [&](Worker& worker) {
      ::close(worker.fd);
      worker.fd = -1;
      int status = 0;
      while (::waitpid(worker.pid, &status, 0) < 0 && errno == EINTR) {
      }
      for (const std::size_t i : worker.jobs) {
        if (worker.reported.count(i)) continue;
        finish(i, errorResult("the worker process recording it " + describeWaitStatus(status) + " before it was done"));
      }
    };
    while (true) {
      std::vector<pollfd> fds;
      std::vector<Worker*> owners;
      for (Worker& worker : pool_workers) {
        if (worker.fd < 0) continue;
        fds.push_back({worker.fd, POLLIN, 0});
        owners.push_back(&worker);
      }
      if (fds.empty()) break;
      // On a terminal, wake every second so that the time left keeps moving.
      const int n = ::poll(fds.data(), fds.size(), progress.tty() ? 1000 : -1);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) {
        std::cerr << cmd << "waiting for the workers: " << std::strerror(errno) << "\n";
        for (Worker* worker : owners) closeWorker(*worker);
        break;
      }
      if (n == 0) {
        progress.draw(false);
        continue;
      }
      for (std::size_t k = 0; k < fds.size(); ++k) {
        if (fds[k].revents == 0) continue;
        Worker& worker = *owners[k];
        char buffer[4096];
        const ssize_t got = ::read(worker.fd, buffer, sizeof buffer);
        if (got < 0 && errno == EINTR) continue;
        if (got <= 0) {
          closeWorker(worker);
          continue;
        }
        worker.buffer.append(buffer, static_cast<std::size_t>(got));
        for (std::size_t end; (end = worker.buffer.find('\n')) != std::string::npos;) {
          const std::string line = worker.buffer.substr(0, end);
          worker.buffer.erase(0, end + 1);
          std::size_t i = 0;
          JobResult r;
          if (!decodeResult(line, i, r) || i >= jobs.size() || worker.reported.count(i)) continue;
          worker.reported.insert(i);
          finish(i, r);
        }
      }
    }
  }
  progress.erase();

  std::size_t present = 0, failed = 0, errors = 0;
  for (const JobResult& r : results) {
    present += r.status == JobStatus::kOk;
    failed += r.status == JobStatus::kExpertFailed;
    errors += r.status == JobStatus::kError;
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "pool " << dir.string() << ": " << present << "/" << jobs.size() << " demos present (" << present - kept
            << " recorded, " << kept << " kept), " << failed << " expert " << (failed == 1 ? "failure" : "failures");
  if (errors) std::cout << ", " << errors << (errors == 1 ? " error" : " errors");
  if (workers > 0) std::cout << ", " << workers << (workers > 1 ? " workers" : " worker");
  std::cout << ", " << formatDuration(wall_s) << "\nindex " << (dir / kIndexFile).string() << "\n";
  return present == jobs.size() ? kSuccess : kFailure;
}

}  // namespace servotree::cli::pool
