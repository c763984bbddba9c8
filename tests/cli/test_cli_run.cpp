// `servotree run`: statuses, exit codes, --set, --print-blackboard, --trace, --max-ticks.
#include <gtest/gtest.h>

#include <filesystem>
#include <cstdlib>
#include <fstream>
#include <iterator>

#include "cli_runner.hpp"

using namespace servotree::cli_tests;

namespace {
std::string writeTree(const std::string& name, const std::string& body) {
  const auto path = std::filesystem::temp_directory_path() / ("servotree_cli_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(path) << "<root BTCPP_format=\"4\">\n  <BehaviorTree ID=\"T\">\n    " << body
                      << "\n  </BehaviorTree>\n</root>\n";
  return path.string();
}
}  // namespace

TEST(CliRun, ShippedSortingPlanSucceedsWithItsTally) {
  const auto result = runServotree("run '" + sourcePath("trees/examples/sorting_plan.xml") + "' --print-blackboard");
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("status: SUCCESS"), std::string::npos) << result.out;
  EXPECT_EQ(result.lastLine(), R"({"attempts":4,"order":"square;triangle;circle;","placed":3})");
}

TEST(CliRun, ExamplePluginTreeRuns) {
  const auto result = runServotree("run '" + sourcePath("examples/custom_node/count.xml") + "' --plugin '" +
                                   SERVOTREE_EXAMPLE_PLUGIN + "' --print-blackboard --tick-period 0");
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.lastLine(), R"({"n":4})");
}

TEST(CliRun, FailureExitsWithOne) {
  const auto result = runServotree("run '" + writeTree("fail.xml", "<AlwaysFailure/>") + "'");
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.out.find("status: FAILURE"), std::string::npos);
}

TEST(CliRun, SetTypesValuesByTheirText) {
  const auto tree = writeTree("set.xml", "<Script code=\"sum := n + 1; both := flag &amp;&amp; true; msg := name .. '!'\"/>");
  const auto result = runServotree("run '" + tree + "' --set n=41 --set flag=true --set name=tri --set ratio=2.5e-1 --print-blackboard");
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.lastLine(), R"({"both":true,"flag":true,"msg":"tri!","n":41,"name":"tri","ratio":0.25,"sum":42})");
}

TEST(CliRun, SetValuesAreReadableByAnyPortType) {
  const auto tree2 = writeTree("ports2.xml", "<Sequence><Repeat num_cycles=\"{count}\"><AlwaysSuccess/></Repeat><SetBlackboard value=\"{count}\" output_key=\"copy\"/></Sequence>");
  const auto result = runServotree("run '" + tree2 + "' --set count=3 --print-blackboard");
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.lastLine(), R"({"copy":3,"count":3})");
}

TEST(CliRun, TraceFileHasOneJsonObjectPerLine) {
  const auto trace = std::filesystem::temp_directory_path() / ("servotree_cli_trace_" + std::to_string(::getpid()) + ".jsonl");
  const auto result = runServotree("run '" + writeTree("trace.xml", "<Sequence><AlwaysSuccess name=\"a\"/></Sequence>") +
                                   "' --trace '" + trace.string() + "'");
  EXPECT_EQ(result.exit_code, 0) << result.err;
  std::ifstream in(trace);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  std::filesystem::remove(trace);
  // Sequence IDLE->RUNNING, a IDLE->SUCCESS, a reset, Sequence RUNNING->SUCCESS, root reset.
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_NE(lines[1].find(R"("path":"Sequence/a","id":"AlwaysSuccess","prev":"IDLE","status":"SUCCESS")"), std::string::npos)
      << lines[1];
}

TEST(CliRun, MaxTicksHaltsARunningTreeAndFails) {
  const auto result = runServotree("run '" + writeTree("forever.xml", "<KeepRunningUntilFailure><AlwaysSuccess/></KeepRunningUntilFailure>") +
                                   "' --max-ticks 5 --tick-period 0");
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("stopped after --max-ticks 5"), std::string::npos) << result.err;
  EXPECT_NE(result.out.find("status: RUNNING"), std::string::npos) << result.out;
}

TEST(CliRun, TreeOptionChoosesAmongSeveral) {
  const auto path = std::filesystem::temp_directory_path() / ("servotree_cli_two_" + std::to_string(::getpid()) + ".xml");
  std::ofstream(path) << "<root BTCPP_format=\"4\"><BehaviorTree ID=\"A\"><AlwaysSuccess/></BehaviorTree>"
                         "<BehaviorTree ID=\"B\"><AlwaysFailure/></BehaviorTree></root>";
  EXPECT_EQ(runServotree("run '" + path.string() + "' --tree B").exit_code, 1);
  EXPECT_EQ(runServotree("run '" + path.string() + "' --tree A").exit_code, 0);
  const auto none = runServotree("run '" + path.string() + "'");
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.err.find(path.string() + ":1: the document defines several trees (A, B)"), std::string::npos) << none.err;
}

// Ctrl-C while a tree runs halts the tree (the task nodes stop the arm) and exits 1 saying so,
// rather than the process dying mid-tick. `timeout` sends SIGINT after two seconds (the command
// takes its handlers only once the tree ticks; before, the signal ends it as usual).
TEST(CliRun, InterruptHaltsTheTreeAndExitsOne) {
  const auto tree = writeTree("forever.xml", R"(<Repeat num_cycles="-1"><Sleep msec="20"/></Repeat>)");
  const std::string err_file = tree + ".err";
  const std::string command = std::string("timeout --preserve-status -s INT 2 '") + SERVOTREE_EXE + "' run '" + tree +
                              "' 2>'" + err_file + "'";
  const int status = std::system(command.c_str());
  std::ifstream err_in(err_file);
  const std::string err((std::istreambuf_iterator<char>(err_in)), std::istreambuf_iterator<char>());
  ASSERT_TRUE(WIFEXITED(status)) << status;
  EXPECT_EQ(WEXITSTATUS(status), 1) << err;
  EXPECT_NE(err.find("interrupted by SIGINT; the tree was halted"), std::string::npos) << err;
  std::filesystem::remove(tree);
  std::filesystem::remove(err_file);
}
