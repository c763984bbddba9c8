// Invalid input exits with 2 and says FILE:LINE: what on stderr; never a crash.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cli_runner.hpp"

using namespace servotree::cli_tests;

namespace {
std::string writeFile(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("servotree_clierr_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(path) << text;
  return path.string();
}
}  // namespace

TEST(CliErrors, UnknownNodeNamesFileAndLine) {
  const auto file = writeFile("unknown.xml", "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"T\">\n  <Sequense/>\n</BehaviorTree>\n</root>\n");
  for (const char* command : {"run", "validate"}) {
    const auto result = runServotree(std::string(command) + " '" + file + "'");
    EXPECT_EQ(result.exit_code, 2) << command;
    EXPECT_NE(result.err.find(file + ":3: unknown node type 'Sequense' (did you mean 'Sequence'"), std::string::npos)
        << result.err;
  }
}

TEST(CliErrors, MissingFile) {
  const auto result = runServotree("run /nonexistent/tree.xml");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("/nonexistent/tree.xml: cannot open file"), std::string::npos) << result.err;
}

TEST(CliErrors, RuntimePortErrorExitsWithTwo) {
  const auto file = writeFile("port.xml", "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"T\">\n  <Repeat num_cycles=\"many\"><AlwaysSuccess/></Repeat>\n</BehaviorTree>\n</root>\n");
  const auto result = runServotree("run '" + file + "'");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find(file + ":3: node 'Repeat' (Repeat) in tree 'T', port 'num_cycles'"), std::string::npos)
      << result.err;
}

TEST(CliErrors, BadOptionsAreRejected) {
  EXPECT_EQ(runServotree("run").exit_code, 2);
  EXPECT_EQ(runServotree("run tree.xml --frobnicate").exit_code, 2);
  EXPECT_EQ(runServotree("run tree.xml --max-ticks many").exit_code, 2);
  EXPECT_EQ(runServotree("run tree.xml --set novalue").exit_code, 2);
  EXPECT_EQ(runServotree("launch").exit_code, 2);
  const auto plugin = runServotree("nodes --plugin /nonexistent/libx.so");
  EXPECT_EQ(plugin.exit_code, 2);
  EXPECT_NE(plugin.err.find("plugin '/nonexistent/libx.so': file not found"), std::string::npos) << plugin.err;
}

TEST(CliErrors, ValidateAcceptsAGoodTree) {
  const auto result = runServotree("validate '" + sourcePath("trees/examples/sorting_plan.xml") + "'");
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("OK, tree 'SortBlocks'"), std::string::npos) << result.out;
}

TEST(CliErrors, EveryCommandHasHelp) {
  for (const char* command : {"run", "validate", "nodes"}) {
    const auto result = runServotree(std::string(command) + " --help");
    EXPECT_EQ(result.exit_code, 0) << command;
    EXPECT_NE(result.out.find("usage: servotree " + std::string(command)), std::string::npos) << result.out;
  }
  const auto top = runServotree("--help");
  EXPECT_EQ(top.exit_code, 0);
  EXPECT_NE(top.out.find("run "), std::string::npos);
}
