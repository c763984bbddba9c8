// Demo set: a folder of demo folders loads in name order with first frames cached.
#include <fstream>

#include <gtest/gtest.h>

#include "servotree/servo/demo_set.hpp"
#include "servotree/servo/flow_image.hpp"
#include "support/small_demo.hpp"
#include "support/temp_dir.hpp"

namespace servotree::servo {
namespace {

namespace fs = std::filesystem;
using testing::makeSmallDemo;
using testing::TempDir;

TEST(ServoDemoSet, LoadsDemoFoldersInNameOrderWithFirstFrameCached) {
  TempDir temp("demo-set");
  saveDemonstration(makeSmallDemo(2), temp.path() / "b_square");
  saveDemonstration(makeSmallDemo(1, 2), temp.path() / "a_triangle");
  fs::create_directories(temp.path() / ".c_partial.tmp-1");  // a save in progress: skipped
  std::ofstream(temp.path() / "README.txt") << "notes";       // plain files: skipped

  const DemoSet set = DemoSet::load(temp.path());
  ASSERT_EQ(set.size(), 2u);
  EXPECT_EQ(set[0].demo.name, "a_triangle");
  EXPECT_EQ(set[1].demo.name, "b_square");
  EXPECT_EQ(set.find("b_square"), std::optional<std::size_t>(1));
  EXPECT_EQ(set.find("c_partial"), std::nullopt);
  ASSERT_EQ(set[1].demo.frames.size(), 3u);
  EXPECT_FALSE(set[1].first().rgb.empty());
  EXPECT_TRUE(set[1].demo.frames[1].rgb.empty());
  EXPECT_EQ(cv::norm(set[1].first_gray, flowInputGray(makeSmallDemo(2).frames[0].rgb), cv::NORM_INF), 0.0);

  const Demonstration full = set.loadFull(1);
  EXPECT_FALSE(full.frames[2].rgb.empty());
  EXPECT_THROW(set.loadFull(2), std::out_of_range);
}

TEST(ServoDemoSet, BrokenMemberNamesTheDemo) {
  TempDir temp("demo-set-broken");
  saveDemonstration(makeSmallDemo(1), temp.path() / "good");
  fs::create_directories(temp.path() / "empty_folder");
  try {
    DemoSet::load(temp.path());
    FAIL() << "expected DemoFormatError";
  } catch (const DemoFormatError& e) {
    EXPECT_EQ(std::string(e.what()),
              "demo '" + (temp.path() / "empty_folder").string() + "' (demo.json): file is missing");
  }
}

TEST(ServoDemoSet, EmptyOrMissingRootIsAnError) {
  TempDir temp("demo-set-empty");
  EXPECT_THROW(DemoSet::load(temp.path()), DemoFormatError);
  EXPECT_THROW(DemoSet::load(temp.path() / "missing"), DemoFormatError);
}

TEST(ServoDemoSet, InMemorySetKeepsFullDemos) {
  Demonstration demo = makeSmallDemo(4);
  demo.name = "mem";
  const DemoSet set = DemoSet::fromDemonstrations({demo});
  EXPECT_TRUE(set[0].demo.frames[1].rgb.empty());
  EXPECT_FALSE(set.loadFull(0).frames[1].rgb.empty());
}

}  // namespace
}  // namespace servotree::servo
