#include "servotree/util/child_processes.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <iostream>
#include <vector>

namespace servotree::util {

std::string ChildEnd::describe() const {
  if (signal != 0) return "killed by signal " + std::to_string(signal) + " (" + strsignal(signal) + ")";
  if (ran()) return "exited with status " + std::to_string(exit_status);
  return report.empty() ? "could not be started" : report;
}

bool writeAll(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

namespace {

struct Child {
  std::size_t task = 0;
  pid_t pid = -1;
  int fd = -1;  // the read end of the child's report pipe
  std::string report;
  std::chrono::steady_clock::time_point started;
  bool killed_for_time = false;
};

// In the child: dies with the parent, then runs the task and exits without the parent's
// atexit handlers and static destructors, which belong to the parent.
[[noreturn]] void childMain(std::size_t task, int report_fd, pid_t parent,
                            const std::function<int(std::size_t, int)>& run) {
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(127);
  int status = 127;
  try {
    status = run(task, report_fd);
  } catch (const std::exception& e) {
    std::cerr << "task " << task << ": " << e.what() << "\n";
  } catch (...) {
  }
  std::cout.flush();
  std::cerr.flush();
  ::_exit(status);
}

ChildEnd notStarted() {
  ChildEnd end;
  end.report = std::string("cannot start a child process: ") + std::strerror(errno);
  end.started = end.ended = std::chrono::steady_clock::now();
  return end;
}

ChildEnd reap(Child& child) {
  ::close(child.fd);
  child.fd = -1;
  int status = 0;
  while (::waitpid(child.pid, &status, 0) < 0 && errno == EINTR) {
  }
  ChildEnd end;
  end.report = std::move(child.report);
  end.started = child.started;
  end.ended = std::chrono::steady_clock::now();
  end.timed_out = child.killed_for_time;
  if (WIFSIGNALED(status)) end.signal = WTERMSIG(status);
  else if (WIFEXITED(status)) end.exit_status = WEXITSTATUS(status);
  return end;
}

// How long poll() may wait: until the next idle call or the earliest deadline of a child not
// yet killed, whichever comes first; -1 (for ever) when there is neither.
int pollTimeoutMs(const std::vector<Child>& running, const ChildPoolOptions& options) {
  long wait_ms = options.idle_interval.count() > 0 && options.on_idle ? long(options.idle_interval.count()) : -1;
  if (options.time_limit.count() <= 0) return int(wait_ms);
  const auto now = std::chrono::steady_clock::now();
  for (const Child& child : running) {
    if (child.killed_for_time) continue;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(child.started + options.time_limit - now);
    const long ms = std::max(0L, long(left.count()) + 1);
    if (wait_ms < 0 || ms < wait_ms) wait_ms = ms;
  }
  return int(wait_ms);
}

// Kills every child running past the time limit; its pipe then closes and it is reaped as usual.
void killOverdue(std::vector<Child>& running, const ChildPoolOptions& options) {
  if (options.time_limit.count() <= 0) return;
  const auto now = std::chrono::steady_clock::now();
  for (Child& child : running)
    if (!child.killed_for_time && now - child.started >= options.time_limit) {
      ::kill(child.pid, SIGKILL);
      child.killed_for_time = true;
    }
}

}  // namespace

std::size_t runInChildProcesses(std::size_t count, const ChildPoolOptions& options,
                                const std::function<int(std::size_t, int)>& run,
                                const std::function<bool(std::size_t, const ChildEnd&)>& ended) {
  const std::size_t parallel = static_cast<std::size_t>(std::max(options.parallel, 1));
  const pid_t parent = ::getpid();
  std::vector<Child> running;
  std::size_t next = 0;
  bool more = true;
  while ((more && next < count) || !running.empty()) {
    while (more && next < count && running.size() < parallel) {
      const std::size_t task = next++;
      int fds[2];
      if (::pipe(fds) != 0) {
        more = ended(task, notStarted());
        continue;
      }
      // The read end is the parent's alone (close-on-exec, and closed in every later child);
      // the write end stays open across an exec, so the pipe closes when the exec'd program ends.
      ::fcntl(fds[0], F_SETFD, FD_CLOEXEC);
      std::cout.flush();
      std::cerr.flush();
      const auto started = std::chrono::steady_clock::now();
      const pid_t pid = ::fork();
      if (pid == 0) {
        ::close(fds[0]);
        for (const Child& other : running) ::close(other.fd);
        childMain(task, fds[1], parent, run);
      }
      ::close(fds[1]);
      if (pid < 0) {
        ::close(fds[0]);
        more = ended(task, notStarted());
        continue;
      }
      running.push_back({task, pid, fds[0], {}, started});
    }
    if (running.empty()) break;

    // A child's report pipe closes when the child (or the program it exec'd) ends.
    std::vector<pollfd> fds;
    for (const Child& child : running) fds.push_back({child.fd, POLLIN, 0});
    const int n = ::poll(fds.data(), fds.size(), pollTimeoutMs(running, options));
    killOverdue(running, options);
    if (n < 0 && errno == EINTR) continue;
    if (n == 0) {
      if (options.on_idle) options.on_idle();
      continue;
    }
    std::vector<std::size_t> finished;
    for (std::size_t k = 0; k < fds.size(); ++k) {
      if (n > 0 && fds[k].revents == 0) continue;
      char buffer[4096];
      const ssize_t got = n < 0 ? 0 : ::read(running[k].fd, buffer, sizeof buffer);
      if (got < 0 && errno == EINTR) continue;
      if (got > 0) running[k].report.append(buffer, static_cast<std::size_t>(got));
      else finished.push_back(k);
    }
    std::vector<Child> ending;
    for (const std::size_t k : finished) ending.push_back(std::move(running[k]));
    for (auto it = finished.rbegin(); it != finished.rend(); ++it)
      running.erase(running.begin() + static_cast<std::ptrdiff_t>(*it));
    for (Child& child : ending) {
      const ChildEnd end = reap(child);
      more = ended(child.task, end) && more;
    }
  }
  return next;
}

}  // namespace servotree::util
