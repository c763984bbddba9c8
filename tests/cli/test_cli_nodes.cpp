// `servotree nodes`: the list of node types, and the Groot2 model with --xml.
#include <gtest/gtest.h>

#include "cli_runner.hpp"

using namespace servotree::cli_tests;

TEST(CliNodes, ListsBuiltinsWithPorts) {
  const auto result = runServotree("nodes");
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_NE(result.out.find("RetryUntilSuccessful (Decorator)"), std::string::npos);
  EXPECT_NE(result.out.find("num_attempts"), std::string::npos);
}

TEST(CliNodes, XmlModelOfAPluginIsAGroot2Document) {
  const auto result = runServotree(std::string("nodes --xml --plugin '") + SERVOTREE_EXAMPLE_PLUGIN + "'");
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.out.rfind("<root BTCPP_format=\"4\">", 0), 0u) << result.out;
  EXPECT_NE(result.out.find("<TreeNodesModel>"), std::string::npos);
  EXPECT_NE(result.out.find("<Condition ID=\"IsAbove\">"), std::string::npos) << result.out;
  EXPECT_EQ(result.out.find("ID=\"Sequence\""), std::string::npos);
}
