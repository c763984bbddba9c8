#include "pool_printing.hpp"

#include <iomanip>
#include <iostream>
#include <sstream>

#include "command.hpp"

namespace servotree::cli {
using sim_servo::JobPlan;
using sim_servo::JobResult;
using sim_servo::JobStatus;
using sim_servo::PoolJob;
using sim_servo::PoolRecording;

namespace {

constexpr const char* kCommand = "servotree record: ";

std::size_t nameWidth(const PoolRecording& pool) {
  std::size_t width = 4;
  for (const PoolJob& j : pool.jobs) width = std::max(width, j.name.size());
  return width;
}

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

std::string joined(const std::vector<std::string>& items) {
  std::string text;
  for (const std::string& item : items) text += (text.empty() ? "" : ", ") + item;
  return text;
}

// Each demo and what a run would do with it, then how many.
void printDryRun(const PoolRecording& pool) {
  const std::size_t width = nameWidth(pool);
  for (std::size_t i = 0; i < pool.jobs.size(); ++i) {
    const PoolJob& job = pool.jobs[i];
    std::cout << std::left << std::setw(static_cast<int>(width)) << job.name << "  object " << job.object << ", seed "
              << job.seed << ": ";
    const std::string first = pool.taken_off_first[i].empty() ? "" : " after taking off " + joined(pool.taken_off_first[i]);
    switch (pool.plan[i]) {
      case JobPlan::kKeep: std::cout << "kept (" << pool.results[i].frames << " frames)\n"; break;
      case JobPlan::kRecordAgain: std::cout << "to record again" << first << " (the folder does not load)\n"; break;
      case JobPlan::kRecord: std::cout << "to record" << first << "\n"; break;
    }
  }
  std::cout << "pool " << pool.dir.string() << ": " << pool.jobs.size() << " demos, " << pool.kept << " kept, "
            << pool.to_record << " to record\n";
}

void printSummary(const PoolRecording& pool) {
  const std::size_t present = pool.count(JobStatus::kOk), failed = pool.count(JobStatus::kExpertFailed),
                    errors = pool.count(JobStatus::kError);
  std::cout << "pool " << pool.dir.string() << ": " << present << "/" << pool.jobs.size() << " demos present ("
            << present - pool.kept << " recorded, " << pool.kept << " kept), " << failed << " expert "
            << (failed == 1 ? "failure" : "failures");
  if (errors) std::cout << ", " << errors << (errors == 1 ? " error" : " errors");
  if (pool.workers > 0) std::cout << ", " << pool.workers << (pool.workers > 1 ? " workers" : " worker");
  std::cout << ", " << util::formatDuration(pool.wall_s) << "\nindex " << sim_servo::indexPath(pool.dir).string()
            << "\n";
}

}  // namespace

void PoolPrinter::note(const std::string& line) {
  erase();
  std::cerr << kCommand << line << "\n";
}

void PoolPrinter::starting(const PoolRecording& pool) {
  progress_.emplace(std::cerr);
  name_width_ = nameWidth(pool);
  for (std::size_t i = 0; i < pool.jobs.size(); ++i)
    if (pool.results[i].kept) std::cout << demoLine(pool.jobs[i], pool.results[i], name_width_) << "\n" << std::flush;
  if (pool.workers > 0) drawProgress(pool, false);
}

void PoolPrinter::demoFinished(const PoolRecording& pool, std::size_t job) {
  erase();
  std::cout << demoLine(pool.jobs[job], pool.results[job], name_width_) << "\n" << std::flush;
  drawProgress(pool, true);
}

void PoolPrinter::tick(const PoolRecording& pool) { drawProgress(pool, false); }

// On a terminal the line is redrawn every tick, so that the time left keeps moving; in a log it
// is one line per finished demo.
void PoolPrinter::drawProgress(const PoolRecording& pool, bool after_demo) {
  if (!progress_ || (!progress_->inPlace() && !after_demo)) return;
  const int workers = std::max(pool.workers, 1);
  std::ostringstream line;
  line << "progress " << pool.kept + pool.finished << "/" << pool.jobs.size() << " demos";
  if (pool.kept) line << " (" << pool.kept << " kept)";
  line << ", " << workers << (workers == 1 ? " worker" : " workers")
       << util::rateAndTimeLeft(pool.finished, pool.to_record - pool.finished, progress_->elapsedSeconds(), "demos");
  progress_->show(line.str());
}

void PoolPrinter::erase() {
  if (progress_) progress_->erase();
}

int PoolPrinter::report(const PoolRecording& pool) {
  erase();
  if (!pool.invalid.empty()) {
    for (const std::string& line : pool.invalid) std::cerr << kCommand << line << "\n";
    return kInvalidInput;
  }
  if (pool.dry_run) {
    printDryRun(pool);
    return kSuccess;
  }
  if (!pool.error.empty()) {
    std::cerr << kCommand << pool.error << "\n";
    return kFailure;
  }
  printSummary(pool);
  return pool.complete() ? kSuccess : kFailure;
}

}  // namespace servotree::cli
