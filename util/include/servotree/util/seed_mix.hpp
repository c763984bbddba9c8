// The seed mix: how one seed becomes many independent streams (an episode's noise, its
// variations, a trial's offsets). SplitMix64's increment and finaliser, the same on every
// compiler and standard library, so a seed names the same draws everywhere.
#pragma once

#include <cstdint>

namespace servotree::util {

/// SplitMix64's increment (2^64 / golden ratio): multiplying a seed by it spreads neighbouring
/// seeds (1000, 1001, ...) across the whole 64-bit range before another stream is mixed in.
inline constexpr std::uint64_t kGoldenGamma = 0x9E3779B97F4A7C15ull;

/// SplitMix64's finaliser: a well-mixed 64-bit hash of `z`.
constexpr std::uint64_t splitMixFinalise(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// One SplitMix64 step: advances `state` by kGoldenGamma and returns the finalised value.
constexpr std::uint64_t splitMixNext(std::uint64_t& state) { return splitMixFinalise(state += kGoldenGamma); }

/// `seed` spread over 64 bits (seed * kGoldenGamma), ready to have a stream's number mixed in.
constexpr std::uint64_t spreadSeed(std::uint64_t seed) { return seed * kGoldenGamma; }

}  // namespace servotree::util
