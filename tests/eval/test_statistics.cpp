// The 95 % Wilson score interval against published values: Newcombe (1998), "Two-sided
// confidence intervals for the single proportion: comparison of seven methods", Statistics in
// Medicine 17, table I, method 3 (score interval without continuity correction).
#include <gtest/gtest.h>

#include "servotree/eval/statistics.hpp"

namespace {

using servotree::eval::Interval;
using servotree::eval::wilson;

void expectInterval(long k, long n, double low, double high) {
  const Interval ci = wilson(k, n);
  EXPECT_NEAR(ci.low, low, 1e-4) << k << "/" << n;
  EXPECT_NEAR(ci.high, high, 1e-4) << k << "/" << n;
}

TEST(Wilson, MatchesNewcombesPublishedIntervals) {
  expectInterval(81, 263, 0.2553, 0.3662);
  expectInterval(15, 148, 0.0624, 0.1605);
  expectInterval(0, 20, 0.0000, 0.1611);
  expectInterval(1, 29, 0.0061, 0.1718);
}

TEST(Wilson, StaysInsideZeroToOneAtTheEnds) {
  const Interval none = wilson(0, 20), all = wilson(20, 20);
  EXPECT_NEAR(none.low, 0.0, 1e-12);
  EXPECT_GE(none.low, 0.0);
  EXPECT_NEAR(all.high, 1.0, 1e-12);
  EXPECT_LE(all.high, 1.0);
  EXPECT_NEAR(all.low, 1.0 - 0.1611, 1e-4);  // the mirror image of 0/20
}

TEST(Wilson, NoEpisodesIsZeroToZero) {
  const Interval ci = wilson(0, 0);
  EXPECT_EQ(ci.low, 0.0);
  EXPECT_EQ(ci.high, 0.0);
}

}  // namespace
