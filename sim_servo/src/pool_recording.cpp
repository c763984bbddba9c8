#include "servotree/sim_servo/pool_recording.hpp"

#include <algorithm>
#include <chrono>
#include <map>
#include <optional>
#include <set>

#include "servotree/servo/demo.hpp"
#include "servotree/sim/recorder.hpp"
#include "servotree/sim/renderer.hpp"
#include "servotree/sim/take_off.hpp"
#include "servotree/sim/world.hpp"
#include "servotree/sim_servo/pool_folders.hpp"
#include "servotree/sim_servo/recording_to_demo.hpp"
#include "servotree/util/child_processes.hpp"

namespace servotree::sim_servo {
namespace fs = std::filesystem;

namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

JobResult errorResult(const std::string& why) {
  JobResult r;
  r.status = JobStatus::kError;
  r.reason = why;
  return r;
}

// How a worker's end becomes its job's result: what it reported, or why there is nothing.
JobResult resultOfWorker(const util::ChildEnd& end) {
  JobResult r;
  if (parseResultLine(end.report, r)) return r;
  if (!end.ran()) return errorResult(end.report);
  return errorResult("the worker process recording it " + end.describe() + " before it was done");
}

std::string describeSettings(const PoolSettings& s) {
  return "scene '" + s.scene + "' at " + std::to_string(s.width_px) + "x" + std::to_string(s.height_px) +
         (s.depth_noise ? ", depth noise d435" : "");
}

// One run of recordPool(): the state its steps share.
class PoolRun {
 public:
  PoolRun(const sim::SceneSpec& scene, const PoolRequest& request, PoolObserver& observer)
      : scene_(scene), request_(request), observer_(observer) {
    out_.dir = request.dir;
    out_.dry_run = request.dry_run;
    out_.jobs = request.jobs;
  }

  PoolRecording run() {
    if (!openFolder() || !readOldIndex() || !planJobs() || out_.dry_run || !clearBrokenFolders()) return out_;
    carryOldEntries();
    saveIndex();
    out_.workers = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(std::max(request_.workers, 1)),
                                                          out_.to_record));
    observer_.starting(out_);
    recordInWorkers();
    return out_;
  }

 private:
  bool refuse(std::string line) {
    out_.invalid.push_back(std::move(line));
    return false;
  }

  // The pool's folder, made and locked (not in a dry run, which creates nothing).
  bool openFolder() {
    const fs::path& dir = request_.dir;
    std::error_code ec;
    if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) return refuse(dir.string() + " exists and is not a folder");
    if (request_.dry_run) return true;
    fs::create_directories(dir, ec);
    if (ec) return refuse(dir.string() + ": cannot create the folder: " + ec.message());
    lock_.emplace(dir);
    return lock_->held() || refuse(lock_->error());
  }

  bool readOldIndex() {
    std::optional<PoolIndex> old;
    try {
      old = readIndex(request_.dir);
    } catch (const std::exception& e) {
      // Every demo is judged by loading it, so a broken index loses nothing but old wall times.
      observer_.note(std::string("warning: ") + e.what() + " (ignored; the index is written again)");
    }
    if (!old) return true;
    if (old->settings != request_.settings)
      return refuse(indexPath(request_.dir).string() + ": this pool holds " + describeSettings(old->settings) +
                    "; this run asks for " + describeSettings(request_.settings) +
                    " (use another --out, or the pool's settings)");
    for (const IndexEntry& e : old->entries) old_by_name_[e.job.name] = e;
    return true;
  }

  // What is kept, what is (re)done, what is in the way.
  bool planJobs() {
    const std::vector<PoolJob>& jobs = request_.jobs;
    out_.plan.assign(jobs.size(), JobPlan::kRecord);
    out_.results.assign(jobs.size(), JobResult{});
    std::vector<std::string> conflicts;
    for (std::size_t i = 0; i < jobs.size(); ++i) {
      out_.taken_off_first.push_back(sim::blocksAbove(scene_, jobs[i].seed, jobs[i].object));
      const FolderCheck c = inspectDemoFolder(request_.dir / jobs[i].name, jobs[i], request_.settings);
      switch (c.state) {
        case FolderState::kComplete: keep(i, c); break;
        case FolderState::kBroken:
          out_.plan[i] = JobPlan::kRecordAgain;
          broken_.emplace_back(i, c.why);
          break;
        case FolderState::kConflict: conflicts.push_back((request_.dir / jobs[i].name).string() + " " + c.why); break;
        case FolderState::kAbsent: break;
      }
    }
    out_.to_record = jobs.size() - out_.kept;
    if (conflicts.empty()) return true;
    for (std::string& c : conflicts) refuse(std::move(c));
    return refuse(std::string("nothing was recorded: move ") + (conflicts.size() == 1 ? "it" : "them") +
                  " away or use another --out");
  }

  void keep(std::size_t i, const FolderCheck& c) {
    out_.plan[i] = JobPlan::kKeep;
    ++out_.kept;
    JobResult& r = out_.results[i];
    r.status = JobStatus::kOk;
    r.kept = true;
    r.frames = c.frames;
    r.format_version = c.format_version;
    // The wall time measured when it was recorded survives the rerun.
    const auto it = old_by_name_.find(request_.jobs[i].name);
    if (it != old_by_name_.end() && it->second.result.status == JobStatus::kOk) {
      r.wall_s = it->second.result.wall_s;
      r.sim_time_s = it->second.result.sim_time_s;
    }
  }

  bool clearBrokenFolders() {
    for (const auto& [i, why] : broken_) {
      const fs::path dir = request_.dir / request_.jobs[i].name;
      observer_.note(dir.string() + " is not a complete demo (" + why + "); recording it again");
      std::error_code ec;
      fs::remove_all(dir, ec);
      if (ec) {
        out_.error = dir.string() + ": cannot remove: " + ec.message();
        return false;
      }
    }
    // The lock is held, so every save in progress belongs to this run: what is there is stale.
    for (const PoolJob& j : request_.jobs) removeStaleTemporaries(request_.dir, j.name);
    removeStaleTemporaries(request_.dir, indexPath(request_.dir).filename().string());
    return true;
  }

  // Demos of earlier runs with other seeds or blocks stay in the index, checked again.
  void carryOldEntries() {
    std::set<std::string> names;
    for (const PoolJob& j : request_.jobs) names.insert(j.name);
    for (const auto& [name, entry] : old_by_name_) {
      if (names.count(name)) continue;
      IndexEntry e = entry;
      if (e.result.status == JobStatus::kOk) {
        e.result.kept = true;
        if (inspectDemoFolder(request_.dir / name, e.job, request_.settings).state != FolderState::kComplete) {
          e.result = JobResult{};
          e.result.reason = "no complete demo in the pool any more";
        }
      }
      carried_.push_back(std::move(e));
    }
  }

  void saveIndex() {
    std::vector<IndexEntry> entries = carried_;
    for (std::size_t i = 0; i < request_.jobs.size(); ++i) entries.push_back({request_.jobs[i], out_.results[i]});
    try {
      writeIndex(request_.dir, request_.settings, scene_, std::move(entries));
    } catch (const std::exception& e) {
      observer_.note(std::string("warning: ") + e.what());
    }
  }

  // One child process per job still to do, at most `workers` at once; each reports its result.
  void recordInWorkers() {
    std::vector<std::size_t> todo;
    for (std::size_t i = 0; i < out_.plan.size(); ++i)
      if (out_.plan[i] != JobPlan::kKeep) todo.push_back(i);
    const auto t0 = std::chrono::steady_clock::now();
    util::ChildPoolOptions options;
    options.parallel = std::max(out_.workers, 1);
    options.idle_interval = std::chrono::milliseconds(1000);
    options.on_idle = [this] { observer_.tick(out_); };
    util::runInChildProcesses(
        todo.size(), options,
        [&](std::size_t task, int report_fd) {
          const JobResult r = recordJob(scene_, request_.jobs[todo[task]], request_.settings, request_.dir);
          return util::writeAll(report_fd, resultLine(r)) ? 0 : 3;
        },
        [&](std::size_t task, const util::ChildEnd& end) {
          out_.results[todo[task]] = resultOfWorker(end);
          ++out_.finished;
          saveIndex();
          observer_.demoFinished(out_, todo[task]);
          return true;
        });
    out_.wall_s = secondsSince(t0);
  }

  const sim::SceneSpec& scene_;
  const PoolRequest& request_;
  PoolObserver& observer_;
  PoolRecording out_;
  std::optional<PoolLock> lock_;
  std::map<std::string, IndexEntry> old_by_name_;
  std::vector<std::pair<std::size_t, std::string>> broken_;
  std::vector<IndexEntry> carried_;
};

}  // namespace

std::size_t PoolRecording::count(JobStatus status) const {
  return static_cast<std::size_t>(
      std::count_if(results.begin(), results.end(), [status](const JobResult& r) { return r.status == status; }));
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
    sim::takeBlocksAboveOffFirst(options, scene, job.seed, job.object);
    const sim::Recording rec = sim::recordExpertEpisode(scene, job.seed, job.object, options);
    r.frames = rec.frames.size();
    r.sim_time_s = rec.result.sim_time_s;
    if (rec.result.success) {
      servo::saveDemonstration(toDemonstration(rec, job.name), pool / job.name, false);
      r.status = JobStatus::kOk;
      r.format_version = servo::kDemoFormatVersion;
    } else {
      r.status = JobStatus::kExpertFailed;
      r.reason = rec.result.failure.empty() ? "the block did not end in its hole" : rec.result.failure;
    }
  } catch (const sim::TakeOffFailed& e) {
    r.status = JobStatus::kExpertFailed;
    r.reason = e.what();
  } catch (const std::exception& e) {
    r = errorResult(e.what());
  } catch (...) {
    r = errorResult("unknown exception");
  }
  r.wall_s = secondsSince(t0);
  return r;
}

std::string renderingProblem(const sim::SceneSpec& scene) {
  std::string problem;
  util::runInChildProcesses(
      1, {},
      [&scene](std::size_t, int report_fd) {
        try {
          sim::World world(scene, 0);
          sim::Renderer renderer(world);
        } catch (const std::exception& e) {
          util::writeAll(report_fd, e.what());
          return 3;
        }
        return 0;
      },
      [&problem](std::size_t, const util::ChildEnd& end) {
        // A check that could not be started cannot tell: the workers will find out.
        if (end.ran() && !end.exitedWith(0))
          problem = end.report.empty() ? "the rendering check " + end.describe() : end.report;
        return true;
      });
  return problem;
}

PoolRecording recordPool(const sim::SceneSpec& scene, const PoolRequest& request, PoolObserver& observer) {
  return PoolRun(scene, request, observer).run();
}

}  // namespace servotree::sim_servo
