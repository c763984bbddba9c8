// Hostile tree files: what a file may ask of the engine is bounded (servotree/bt/limits.hpp),
// and passing a bound is a TreeLoadError naming the file, the line and the limit, never a
// crash, a hang or an allocation of gigabytes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "servotree/bt/factory.hpp"
#include "servotree/bt/limits.hpp"
#include "servotree/bt/loggers/trace_file_logger.hpp"
#include "test_helpers.hpp"

namespace servotree::bt {
namespace {

using testing::Contains;

/// A folder of its own for each test, removed afterwards.
class HostileTrees : public ::testing::Test {
 protected:
  HostileTrees() {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("servotree_hostile_" + std::to_string(::getpid()) + "_" + test->name());
    std::filesystem::create_directories(dir_);
  }
  ~HostileTrees() override {
    std::error_code ignored;
    std::filesystem::remove_all(dir_, ignored);
  }
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    const auto path = dir_ / name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  std::filesystem::path dir_;
};

/// Trees T0 -> T1 -> ... -> T<levels-1>, each the SubTree of the one before.
std::string subtreeChain(int levels) {
  std::string xml = "<root BTCPP_format=\"4\" main_tree_to_execute=\"T0\">\n";
  for (int i = 0; i < levels; ++i) {
    xml += "<BehaviorTree ID=\"T" + std::to_string(i) + "\">";
    xml += i + 1 < levels ? "<SubTree ID=\"T" + std::to_string(i + 1) + "\"/>" : "<AlwaysSuccess/>";
    xml += "</BehaviorTree>\n";
  }
  return xml + "</root>\n";
}

TEST_F(HostileTrees, DeepSubTreeChainIsALoadErrorNamingTheLimitAndWhere) {
  BehaviorTreeFactory factory;
  // 4,000 nested SubTrees crashed the builder (stack overflow) before the bound.
  const std::string error = SERVOTREE_ERROR_OF(factory.createTreeFromText(subtreeChain(4000)));
  // T<i> is on line i + 2 and its root is level i + 1: the first too deep is T<limit>.
  EXPECT_TRUE(Contains(error, "<string>:" + std::to_string(limits::kMaxTreeDepth + 2) + ": "));
  EXPECT_TRUE(Contains(error, "more than " + std::to_string(limits::kMaxTreeDepth) + " levels deep"));
  EXPECT_TRUE(Contains(error, "SubTree chain: T0 -> T1 -> T2 -> ... ("));
  EXPECT_LT(error.size(), 400u) << error;
}

TEST_F(HostileTrees, SubTreeChainWithinTheDepthLimitBuildsAndTicks) {
  BehaviorTreeFactory factory;
  // The deepest chain allowed builds, ticks and halts within the stack.
  Tree tree = factory.createTreeFromText(subtreeChain(limits::kMaxTreeDepth));
  EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.subtrees().size(), std::size_t(limits::kMaxTreeDepth));
  tree.haltTree();
}

TEST_F(HostileTrees, IncludeFanOutLoadsEachFileOnce) {
  // f0 includes f1 twice, f1 includes f2 twice, ...: 2^31 loads without load-once.
  const int files = 31;
  for (int i = 0; i < files; ++i) {
    const std::string next = "f" + std::to_string(i + 1) + ".xml";
    std::string body = i + 1 < files ? "<include path=\"" + next + "\"/><include path=\"" + next + "\"/>" : "";
    if (i + 1 == files) body = "<BehaviorTree ID=\"Leaf\"><AlwaysSuccess/></BehaviorTree>";
    write("f" + std::to_string(i) + ".xml", "<root BTCPP_format=\"4\">" + body + "</root>\n");
  }
  const auto main = write("main.xml",
                          "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">\n<include path=\"f0.xml\"/>\n"
                          "<BehaviorTree ID=\"Main\"><SubTree ID=\"Leaf\"/></BehaviorTree>\n</root>\n");
  BehaviorTreeFactory factory;
  factory.registerBehaviorTreeFromFile(main);
  EXPECT_EQ(factory.createTree("Main").tickWhileRunning(), NodeStatus::SUCCESS);
}

TEST_F(HostileTrees, IncludeChainDeeperThanTheLimitIsAnError) {
  const int files = limits::kMaxIncludeDepth + 5;
  for (int i = 0; i < files; ++i)
    write("c" + std::to_string(i) + ".xml",
          "<root BTCPP_format=\"4\">\n<include path=\"c" + std::to_string(i + 1) + ".xml\"/>\n</root>\n");
  write("c" + std::to_string(files) + ".xml", "<root BTCPP_format=\"4\"/>\n");
  BehaviorTreeFactory factory;
  const std::string error = SERVOTREE_ERROR_OF(factory.registerBehaviorTreeFromFile(dir_ / "c0.xml"));
  EXPECT_TRUE(Contains(error, ":2: <include path=\""));
  EXPECT_TRUE(Contains(error, "nested more than " + std::to_string(limits::kMaxIncludeDepth) + " includes deep"));
}

TEST_F(HostileTrees, IncludingADeviceIsRefusedNamingTheFile) {
  const auto main = write("main.xml", "<root BTCPP_format=\"4\">\n  <include path=\"/dev/zero\"/>\n</root>\n");
  BehaviorTreeFactory factory;
  try {
    factory.registerBehaviorTreeFromFile(main);
    FAIL() << "expected an error";
  } catch (const TreeLoadError& e) {
    EXPECT_EQ(e.file(), main.string());
    EXPECT_EQ(e.line(), 2);
    EXPECT_TRUE(Contains(e.what(), "included file '/dev/zero' is not a regular file"));
  }
}

TEST_F(HostileTrees, IncludingADirectoryIsRefused) {
  std::filesystem::create_directories(dir_ / "folder.xml");
  const auto main = write("main.xml", "<root BTCPP_format=\"4\">\n  <include path=\"folder.xml\"/>\n</root>\n");
  BehaviorTreeFactory factory;
  EXPECT_TRUE(Contains(SERVOTREE_ERROR_OF(factory.registerBehaviorTreeFromFile(main)), "is not a regular file"));
}

TEST_F(HostileTrees, FileLargerThanTheLimitIsRefusedWithoutReadingIt) {
  // A sparse file: its size is what counts, it takes no disk space.
  const auto big = dir_ / "big.xml";
  std::ofstream(big, std::ios::binary).close();
  std::filesystem::resize_file(big, limits::kMaxDocumentBytes + 1);
  const auto main = write("main.xml", "<root BTCPP_format=\"4\">\n  <include path=\"big.xml\"/>\n</root>\n");
  BehaviorTreeFactory factory;
  const std::string error = SERVOTREE_ERROR_OF(factory.registerBehaviorTreeFromFile(main));
  EXPECT_TRUE(Contains(error, "main.xml:2: included file '"));
  EXPECT_TRUE(Contains(error, "big.xml' is " + std::to_string(limits::kMaxDocumentBytes + 1) + " bytes"));
  EXPECT_TRUE(Contains(error, "at most " + std::to_string(limits::kMaxDocumentBytes) + " bytes"));
  // The main file is held to the same limit.
  EXPECT_TRUE(Contains(SERVOTREE_ERROR_OF(factory.registerBehaviorTreeFromFile(big)), "a tree file may have at most"));
}

TEST_F(HostileTrees, AttributeLongerThanTheLiteralLimitIsAnError) {
  const std::string code(limits::kMaxLiteralBytes + 1, ' ');
  BehaviorTreeFactory factory;
  const std::string error = SERVOTREE_ERROR_OF(factory.createTreeFromText(
      "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"A\">\n<Script code=\"" + code + "\"/>\n</BehaviorTree>\n</root>"));
  EXPECT_TRUE(Contains(error, "<string>:3: attribute 'code' of <Script> is " +
                                  std::to_string(limits::kMaxLiteralBytes + 1) + " bytes long"));
  EXPECT_LT(error.size(), 300u);
}

TEST_F(HostileTrees, DeeplyNestedScriptGetsAShortError) {
  const std::string code = std::string(100000, '(') + "1" + std::string(100000, ')');
  BehaviorTreeFactory factory;
  const std::string error = SERVOTREE_ERROR_OF(factory.createTreeFromText(
      "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"A\">\n<Script code=\"" + code + "\"/>\n</BehaviorTree>\n</root>"));
  EXPECT_TRUE(Contains(error, "<string>:3: "));
  EXPECT_TRUE(Contains(error, "nested too deeply"));
  EXPECT_TRUE(Contains(error, "(200001 bytes)"));
  EXPECT_LT(error.size(), 600u) << error.size();
}

TEST_F(HostileTrees, InvalidUtf8InANameIsReplacedInTheMessage) {
  BehaviorTreeFactory factory;
  const std::string error = SERVOTREE_ERROR_OF(factory.createTreeFromText(
      "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"A\">\n<Nope\xff\xfe/>\n</BehaviorTree>\n</root>"));
  EXPECT_TRUE(Contains(error, "unknown node type 'Nope\xEF\xBF\xBD\xEF\xBF\xBD'"));
  EXPECT_EQ(validUtf8Prefix(error), error.size());
}

TEST_F(HostileTrees, InvalidUtf8ValuesGiveValidUtf8InTheTraceAndTheBlackboardJson) {
  BehaviorTreeFactory factory;
  auto blackboard = Blackboard::create();
  Tree tree = factory.createTreeFromText(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"A\">"
      "<SetBlackboard name=\"set\xff\" output_key=\"key\xc3\" value=\"\xe2\x82 \xf4\x90\x80\x80 \xc3\xa9\"/>"
      "</BehaviorTree></root>",
      blackboard);
  const auto trace_path = dir_ / "trace.jsonl";
  {
    TraceFileLogger trace(tree, trace_path);
    EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
  }
  std::ifstream in(trace_path, std::ios::binary);
  std::string line;
  int lines = 0;
  while (std::getline(in, line)) {
    ++lines;
    EXPECT_EQ(validUtf8Prefix(line), line.size()) << line;
    EXPECT_TRUE(Contains(line, "set\xEF\xBF\xBD"));
  }
  EXPECT_EQ(lines, 2);
  const std::string json = blackboard->toJson();
  EXPECT_EQ(validUtf8Prefix(json), json.size()) << json;
  // A truncated sequence and a code point past U+10FFFF are replaced; the valid "é" is kept.
  EXPECT_TRUE(Contains(json, "\"key\xEF\xBF\xBD\":\"\xEF\xBF\xBD\xEF\xBF\xBD \xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD \xc3\xa9\""));
}

TEST_F(HostileTrees, SubTreeFanOutCannotAskForGigabytesOfText) {
  // L0 uses L1 16 times, L1 uses L2 16 times, ...: 16^4 = 65536 instances of a node whose
  // 500 KB value is copied into each, about 32 GB, if nothing bounded it.
  const std::string script(500000, ' ');
  std::string xml = "<root BTCPP_format=\"4\" main_tree_to_execute=\"L0\">\n";
  for (int level = 0; level < 4; ++level) {
    xml += "<BehaviorTree ID=\"L" + std::to_string(level) + "\"><Sequence>";
    for (int i = 0; i < 16; ++i) xml += "<SubTree ID=\"L" + std::to_string(level + 1) + "\"/>";
    xml += "</Sequence></BehaviorTree>\n";
  }
  xml += "<BehaviorTree ID=\"L4\"><SetBlackboard output_key=\"x\" value=\"" + script + "\"/></BehaviorTree>\n</root>\n";
  BehaviorTreeFactory factory;
  const std::string error = SERVOTREE_ERROR_OF(factory.createTreeFromText(xml));
  EXPECT_TRUE(Contains(error, "MiB of names, paths and port values"));
}

TEST_F(HostileTrees, TooManyNodesIsAnError) {
  // 4 levels of 16 SubTrees of 2 nodes: more than 65,534 nodes.
  std::string xml = "<root BTCPP_format=\"4\" main_tree_to_execute=\"L0\">\n";
  for (int level = 0; level < 4; ++level) {
    xml += "<BehaviorTree ID=\"L" + std::to_string(level) + "\"><Sequence>";
    for (int i = 0; i < 16; ++i) xml += "<SubTree ID=\"L" + std::to_string(level + 1) + "\"/>";
    xml += "</Sequence></BehaviorTree>\n";
  }
  xml += "<BehaviorTree ID=\"L4\"><Inverter><AlwaysFailure/></Inverter></BehaviorTree>\n</root>\n";
  BehaviorTreeFactory factory;
  EXPECT_TRUE(Contains(SERVOTREE_ERROR_OF(factory.createTreeFromText(xml)), "the tree has more than 65534 nodes"));
}

}  // namespace
}  // namespace servotree::bt
