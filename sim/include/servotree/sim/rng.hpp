// The simulation's one source of randomness: a seeded SplitMix64 generator whose draws are the
// same on every platform and standard library (std distributions are not), so a seed names one
// episode everywhere.
#pragma once

#include <cstdint>

#include "servotree/util/seed_mix.hpp"

namespace servotree::sim {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(seed) {}

  std::uint64_t next() { return util::splitMixNext(state_); }
  /// Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Uniform integer in [0, n).
  std::uint64_t index(std::uint64_t n) { return n == 0 ? 0 : next() % n; }
  bool bernoulli(double p) { return uniform() < p; }
  /// Standard normal (Box-Muller, one value per call).
  double normal();

 private:
  std::uint64_t state_;
};

}  // namespace servotree::sim
