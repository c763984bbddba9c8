// The worker pool of long batch work (`record --seeds -j N`, `eval -j N`): each task runs in a
// child process of its own, so a crash, a leak or a GL context stays with its task, and N run at
// once. The parent sees each child's end and what it reported, in the order they end.
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <string>

namespace servotree::util {

/// How one child process ended.
struct ChildEnd {
  int exit_status = -1;  ///< the status it exited with; -1 when it did not exit (a signal)
  int signal = 0;        ///< the signal that ended it; 0 when it exited
  std::string report;    ///< everything it wrote to its report descriptor
  std::chrono::steady_clock::time_point started;  ///< when it was forked
  std::chrono::steady_clock::time_point ended;    ///< when its end was seen
  bool timed_out = false;  ///< killed (SIGKILL) for running past ChildPoolOptions::time_limit

  /// Its wall time, from the fork to its end.
  double wallSeconds() const { return std::chrono::duration<double>(ended - started).count(); }

  bool exitedWith(int status) const { return signal == 0 && exit_status == status; }
  /// False when the process could not be started at all (the report says why).
  bool ran() const { return exit_status >= 0 || signal != 0; }
  /// "exited with status 3", "killed by signal 9 (Killed)".
  std::string describe() const;
};

struct ChildPoolOptions {
  int parallel = 1;  ///< children running at once (at least 1)
  /// When positive, `on_idle` is called this often while no child ends (a progress redraw).
  std::chrono::milliseconds idle_interval{0};
  std::function<void()> on_idle;
  /// When positive, a child still running this long after its fork is killed (SIGKILL) and
  /// reported with ChildEnd::timed_out: a task that hangs cannot stall the pool.
  std::chrono::milliseconds time_limit{0};
};

/// Runs tasks 0 .. count-1, started in order, each in a forked child process, at most
/// `options.parallel` at a time.
/// - In the child, `run(task, report_fd)` runs and the child exits (`_exit`) with its return
///   value. It may write a report to `report_fd` (a pipe to the parent), or exec another
///   program, which inherits `report_fd`: the child ends when that program ends. A child is
///   killed when this process dies, so an interrupted pool leaves nothing running.
/// - In the parent, `ended(task, end)` is called as each child ends; when it returns false no
///   further task is started (those running are waited for).
/// Flushes std::cout and std::cerr before each fork, so nothing buffered is written twice.
/// Returns how many tasks were taken up (the rest were never started because `ended` said
/// stop). A task whose process could not be started is reported to `ended` with exit_status
/// -1, signal 0 and the reason as its report.
std::size_t runInChildProcesses(std::size_t count, const ChildPoolOptions& options,
                                const std::function<int(std::size_t task, int report_fd)>& run,
                                const std::function<bool(std::size_t task, const ChildEnd& end)>& ended);

/// Writes all of `text` to `fd`, retrying short writes; false on an error.
bool writeAll(int fd, const std::string& text);

}  // namespace servotree::util
