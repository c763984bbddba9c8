#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <map>

#include "servotree/util/child_processes.hpp"

using servotree::util::ChildEnd;
using servotree::util::ChildPoolOptions;
using servotree::util::runInChildProcesses;
using servotree::util::writeAll;

TEST(ChildProcesses, EveryTaskRunsInItsOwnChildAndReportsBack) {
  ChildPoolOptions options;
  options.parallel = 3;
  std::map<std::size_t, ChildEnd> ends;
  const pid_t parent = ::getpid();
  const std::size_t started = runInChildProcesses(
      7, options,
      [&](std::size_t task, int fd) {
        // A child of its own: another process than the parent's.
        writeAll(fd, std::to_string(task * task) + (::getpid() == parent ? " parent" : " child"));
        return static_cast<int>(task % 3);
      },
      [&](std::size_t task, const ChildEnd& end) {
        ends[task] = end;
        return true;
      });
  EXPECT_EQ(started, 7u);
  ASSERT_EQ(ends.size(), 7u);
  for (const auto& [task, end] : ends) {
    EXPECT_EQ(end.report, std::to_string(task * task) + " child");
    EXPECT_TRUE(end.exitedWith(static_cast<int>(task % 3))) << end.describe();
  }
}

TEST(ChildProcesses, NoMoreThanParallelRunAtOnce) {
  // Each child reports when it started and ended (a clock all processes share); at no instant
  // may more than `parallel` of those intervals overlap.
  ChildPoolOptions options;
  options.parallel = 2;
  std::vector<std::pair<long long, long long>> spans;
  auto nowUs = [] {
    return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  };
  runInChildProcesses(
      6, options,
      [&](std::size_t, int fd) {
        const long long started = nowUs();
        ::usleep(30000);
        writeAll(fd, std::to_string(started) + " " + std::to_string(nowUs()));
        return 0;
      },
      [&](std::size_t, const ChildEnd& end) {
        long long a = 0, b = 0;
        EXPECT_EQ(std::sscanf(end.report.c_str(), "%lld %lld", &a, &b), 2) << end.report;
        spans.emplace_back(a, b);
        return true;
      });
  ASSERT_EQ(spans.size(), 6u);
  for (const auto& [at, unused] : spans) {
    int overlapping = 0;
    for (const auto& [a, b] : spans) overlapping += a <= at && at < b;
    EXPECT_LE(overlapping, 2);
  }
}

TEST(ChildProcesses, ACrashIsReportedAsItsSignalAndTheOthersStillRun) {
  ChildPoolOptions options;
  options.parallel = 2;
  std::map<std::size_t, ChildEnd> ends;
  runInChildProcesses(
      4, options,
      [](std::size_t task, int) {
        if (task == 1) ::raise(SIGSEGV);
        return 0;
      },
      [&](std::size_t task, const ChildEnd& end) {
        ends[task] = end;
        return true;
      });
  ASSERT_EQ(ends.size(), 4u);
  EXPECT_EQ(ends[1].signal, SIGSEGV);
  EXPECT_TRUE(ends[1].ran());
  EXPECT_FALSE(ChildEnd{}.ran()) << "an end with no status and no signal is a process never started";
  EXPECT_NE(ends[1].describe().find("killed by signal 11"), std::string::npos) << ends[1].describe();
  for (std::size_t t : {0u, 2u, 3u}) EXPECT_TRUE(ends[t].exitedWith(0)) << t;
}

TEST(ChildProcesses, AnExceptionInTheChildIsExitStatus127) {
  std::map<std::size_t, ChildEnd> ends;
  runInChildProcesses(
      1, ChildPoolOptions{},
      [](std::size_t, int) -> int { throw std::runtime_error("no demo"); },
      [&](std::size_t task, const ChildEnd& end) {
        ends[task] = end;
        return true;
      });
  EXPECT_TRUE(ends[0].exitedWith(127)) << ends[0].describe();
}

TEST(ChildProcesses, StoppingStartsNoFurtherTask) {
  ChildPoolOptions options;
  options.parallel = 1;
  std::vector<std::size_t> seen;
  const std::size_t started = runInChildProcesses(
      10, options, [](std::size_t task, int) { return task == 2 ? 2 : 0; },
      [&](std::size_t task, const ChildEnd& end) {
        seen.push_back(task);
        return !end.exitedWith(2);
      });
  EXPECT_EQ(started, 3u);
  EXPECT_EQ(seen, (std::vector<std::size_t>{0, 1, 2}));
}

TEST(ChildProcesses, AnExecdProgramEndsItsTask) {
  // The child execs /bin/sh, which writes to the inherited report descriptor and exits 4.
  std::map<std::size_t, ChildEnd> ends;
  runInChildProcesses(
      1, ChildPoolOptions{},
      [](std::size_t, int fd) {
        const std::string script = "sleep 0.05; echo from-sh >&" + std::to_string(fd) + "; exit 4";
        ::execl("/bin/sh", "sh", "-c", script.c_str(), static_cast<char*>(nullptr));
        return 127;
      },
      [&](std::size_t task, const ChildEnd& end) {
        ends[task] = end;
        return true;
      });
  EXPECT_TRUE(ends[0].exitedWith(4)) << ends[0].describe();
  EXPECT_EQ(ends[0].report, "from-sh\n");
}

TEST(ChildProcesses, IdleCallbackRunsWhileChildrenWork) {
  ChildPoolOptions options;
  options.idle_interval = std::chrono::milliseconds(10);
  int idle = 0;
  options.on_idle = [&] { ++idle; };
  runInChildProcesses(
      1, options,
      [](std::size_t, int) {
        ::usleep(200000);
        return 0;
      },
      [](std::size_t, const ChildEnd&) { return true; });
  EXPECT_GE(idle, 3);
}

TEST(ChildProcesses, EachEndCarriesTheChildsWallTime) {
  std::map<std::size_t, ChildEnd> ends;
  runInChildProcesses(
      1, ChildPoolOptions{},
      [](std::size_t, int) {
        ::usleep(100000);
        return 0;
      },
      [&](std::size_t task, const ChildEnd& end) {
        ends[task] = end;
        return true;
      });
  EXPECT_GE(ends[0].wallSeconds(), 0.1);
  EXPECT_LT(ends[0].wallSeconds(), 30.0);
}
