#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "servotree/util/atomic_write.hpp"

namespace fs = std::filesystem;
using servotree::util::temporarySibling;
using servotree::util::writeFileAtomically;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(SERVOTREE_BINARY_DIR) / "test_util_tmp" / name;
  fs::remove_all(p);
  return p;
}

std::string readFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

TEST(AtomicWrite, ReplacesTheFileWholeAndLeavesNoTemporary) {
  const fs::path dir = scratch("replace");
  const fs::path file = dir / "nested" / "index.json";
  writeFileAtomically(file, "first\n");
  EXPECT_EQ(readFile(file), "first\n");
  writeFileAtomically(file, std::string(100000, 'x'));
  EXPECT_EQ(readFile(file), std::string(100000, 'x'));
  EXPECT_FALSE(fs::exists(temporarySibling(file)));
  EXPECT_EQ(std::distance(fs::directory_iterator(file.parent_path()), fs::directory_iterator()), 1);
}

TEST(AtomicWrite, TheTemporaryIsAHiddenSiblingOfThisProcess) {
  const fs::path t = temporarySibling(fs::path("pool") / "index.json");
  EXPECT_EQ(t.parent_path(), fs::path("pool"));
  EXPECT_EQ(t.filename().string().rfind(".index.json.tmp-", 0), 0u) << t;
}

TEST(AtomicWrite, AFailedWriteThrowsNamingTheFileAndKeepsTheOldText) {
  const fs::path dir = scratch("fails");
  const fs::path file = dir / "summary.json";
  writeFileAtomically(file, "old");
  // A folder where the file should go cannot be replaced by a rename.
  const fs::path blocked = dir / "blocked";
  fs::create_directories(blocked / "inside");
  try {
    writeFileAtomically(blocked, "new");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(blocked.string()), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_directory(blocked / "inside"));
  EXPECT_FALSE(fs::exists(temporarySibling(blocked)));
  EXPECT_EQ(readFile(file), "old");
}
