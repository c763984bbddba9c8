// Observers: the JSON-lines trace (parsed back), the console logger, the statistics observer,
// and that a tree with no observer attached reports to nobody.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "servotree/bt/factory.hpp"
#include "servotree/bt/loggers/console_logger.hpp"
#include "servotree/bt/loggers/statistics_observer.hpp"
#include "servotree/bt/loggers/trace_file_logger.hpp"

using namespace servotree::bt;

namespace {
const char* kTree = R"(
<root BTCPP_format="4"><BehaviorTree ID="T">
  <Sequence name="main">
    <AlwaysSuccess name="first"/>
    <Fallback name="choose">
      <AlwaysFailure name="no"/>
      <AlwaysSuccess name="yes"/>
    </Fallback>
  </Sequence>
</BehaviorTree></root>)";

struct TraceLine {
  long t_us;
  int uid;
  std::string path, id, prev, status;
};

/// Parses one trace line; every field must be there, in the documented form.
TraceLine parseTraceLine(const std::string& line) {
  static const std::regex pattern(
      R"re(^\{"t_us":(\d+),"uid":(\d+),"path":"([^"]*)","id":"([^"]*)","prev":"([A-Z]+)","status":"([A-Z]+)"\}$)re");
  std::smatch match;
  if (!std::regex_match(line, match, pattern)) throw std::runtime_error("not a trace line: " + line);
  return {std::stol(match[1]), std::stoi(match[2]), match[3], match[4], match[5], match[6]};
}
}  // namespace

TEST(TraceFileLogger, WritesOneParsableLinePerTransition) {
  BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(kTree);
  const auto file = std::filesystem::temp_directory_path() / ("servotree_trace_" + std::to_string(::getpid()) + ".jsonl");
  {
    TraceFileLogger logger(tree, file);
    ASSERT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
  }
  std::ifstream in(file);
  std::vector<TraceLine> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(parseTraceLine(line));
  std::filesystem::remove(file);
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.front().path, "main");
  EXPECT_EQ(lines.front().id, "Sequence");
  EXPECT_EQ(lines.front().prev, "IDLE");
  EXPECT_EQ(lines.front().status, "RUNNING");
  bool saw_no_failure = false;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (i) EXPECT_GE(lines[i].t_us, lines[i - 1].t_us);
    if (lines[i].path == "main/choose/no" && lines[i].status == "FAILURE") saw_no_failure = true;
  }
  EXPECT_TRUE(saw_no_failure);
  EXPECT_EQ(lines.back().path, "main");
  EXPECT_EQ(lines.back().status, "IDLE");  // the root is reset after it finishes
}

TEST(ConsoleLogger, PrintsEveryTransition) {
  BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(kTree);
  std::ostringstream out;
  {
    ConsoleLogger logger(tree, out);
    tree.tickWhileRunning();
  }
  const std::string text = out.str();
  EXPECT_NE(text.find("main/choose/no (AlwaysFailure): IDLE -> FAILURE"), std::string::npos) << text;
  EXPECT_NE(text.find("main (Sequence): SUCCESS -> IDLE"), std::string::npos) << text;
}

TEST(StatisticsObserver, CountsTicksAndResultsPerNode) {
  BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(kTree);
  StatisticsObserver stats(tree);
  for (int i = 0; i < 3; ++i) tree.tickWhileRunning();
  const auto& no = stats.statistics("main/choose/no");
  EXPECT_EQ(no.ticks, 3u);
  EXPECT_EQ(no.failures, 3u);
  EXPECT_EQ(no.successes, 0u);
  const auto& main = stats.statistics("main");
  EXPECT_EQ(main.successes, 3u);
  EXPECT_GT(main.time_in_tick.count(), 0);
  std::ostringstream table;
  stats.print(table);
  EXPECT_NE(table.str().find("main/choose/yes"), std::string::npos);
}

TEST(Observers, UnsubscribedWhenTheHandleIsGone) {
  BehaviorTreeFactory factory;
  auto tree = factory.createTreeFromText(kTree);
  int changes = 0;
  {
    auto handle = tree.subscribeToStatusChanges([&](auto, const TreeNode&, NodeStatus, NodeStatus) { ++changes; });
    tree.tickWhileRunning();
  }
  const int seen = changes;
  EXPECT_GT(seen, 0);
  tree.tickWhileRunning();
  EXPECT_EQ(changes, seen);
}
