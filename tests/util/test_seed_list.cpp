#include <gtest/gtest.h>

#include "servotree/util/seed_list.hpp"

using servotree::util::parseSeed;
using servotree::util::parseSeedList;

namespace {

std::vector<std::uint64_t> seedsOf(const std::string& text) {
  std::vector<std::uint64_t> seeds;
  std::string error;
  EXPECT_TRUE(parseSeedList(text, seeds, error)) << text << ": " << error;
  return seeds;
}

std::string errorOf(const std::string& text) {
  std::vector<std::uint64_t> seeds;
  std::string error;
  EXPECT_FALSE(parseSeedList(text, seeds, error)) << text;
  return error;
}

}  // namespace

TEST(SeedList, RangesAndSeedsKeepTheirOrderWithoutRepeats) {
  EXPECT_EQ(seedsOf("3-5,1,4,8-8"), (std::vector<std::uint64_t>{3, 4, 5, 1, 8}));
  EXPECT_EQ(seedsOf("1000-1002"), (std::vector<std::uint64_t>{1000, 1001, 1002}));
  EXPECT_EQ(seedsOf("7"), (std::vector<std::uint64_t>{7}));
  EXPECT_EQ(seedsOf("9999999999999999999").front(), 9999999999999999999ull);  // 19 digits, the most
}

TEST(SeedList, MalformedListsSayWhatIsWrong) {
  EXPECT_EQ(errorOf("5-3"), "range 5-3 runs backwards (A-B needs A <= B)");
  EXPECT_NE(errorOf("1,,2").find("empty item"), std::string::npos);
  EXPECT_NE(errorOf("").find("empty (expected A-B"), std::string::npos);
  EXPECT_NE(errorOf("1,").find("empty item"), std::string::npos);
  for (const char* bad : {"a-b", "-3", "4-", "1-2-3", "+4", " 4"})
    EXPECT_EQ(errorOf(bad), "'" + std::string(bad) + "' is neither a seed N nor a range A-B of non-negative integers");
  EXPECT_EQ(errorOf("0-200000"), "range 0-200000 has more than 100000 seeds");
  EXPECT_EQ(errorOf("0-59999,100000-159999"), "more than 100000 seeds");
}

TEST(SeedList, OneSeedIsDecimalDigitsOnly) {
  std::uint64_t seed = 0;
  EXPECT_TRUE(parseSeed("42", seed));
  EXPECT_EQ(seed, 42u);
  EXPECT_FALSE(parseSeed("", seed));
  EXPECT_FALSE(parseSeed("4.2", seed));
  EXPECT_FALSE(parseSeed("-1", seed));
  EXPECT_FALSE(parseSeed("12345678901234567890", seed));  // 20 digits: past 2^64
}
