#include <gtest/gtest.h>

#include "servotree/util/seed_mix.hpp"

using namespace servotree::util;

TEST(SeedMix, SplitMixMatchesTheReferenceSequence) {
  // SplitMix64 from state 0: the reference generator's first outputs.
  std::uint64_t state = 0;
  EXPECT_EQ(splitMixNext(state), 0xE220A8397B1DCDAFull);
  EXPECT_EQ(splitMixNext(state), 0x6E789E6AA1B965F4ull);
  EXPECT_EQ(splitMixNext(state), 0x06C45D188009454Full);
  EXPECT_EQ(state, 3 * kGoldenGamma);
}

TEST(SeedMix, NeighbouringSeedsAreSpreadApart) {
  EXPECT_EQ(spreadSeed(1), kGoldenGamma);
  EXPECT_EQ(spreadSeed(1001) - spreadSeed(1000), kGoldenGamma);
  EXPECT_GT(spreadSeed(1) >> 60, 0u);  // the top bits change from seed 0 to seed 1
}
