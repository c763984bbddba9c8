// The live scene of a servo check: the world the robot works in, which differs from the one the
// demonstration was recorded in, as it would in use. Another scene seed lays out the other
// blocks, and the demonstrated block lies where the demo saw it, shifted and turned by a seeded
// amount. Ground truth (where the block is against the demo) stays here, for judging only.
#pragma once

#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "servotree/sim/rng.hpp"
#include "servotree/sim/world.hpp"

namespace servotree::sim_servo {

/// How the live scene differs from the demo's.
struct LiveSceneSpec {
  std::int64_t seed_offset = 0;  ///< live scene seed = demo seed + this (0: the demo's own scene)
  double max_shift_m = 0.0;      ///< the target block shifted by up to this (uniform in a disc)
  double max_turn_rad = 0.0;     ///< and turned about its vertical axis by up to this
  bool movesBlock() const { return max_shift_m > 0 || max_turn_rad > 0; }
};

/// The block's move in one trial, seeded by (seed, trial).
struct BlockMove {
  double dx_m = 0, dy_m = 0, dyaw_rad = 0;
};

inline BlockMove blockMove(std::uint64_t seed, int trial, const LiveSceneSpec& spec) {
  sim::Rng rng(seed * 0xD1B54A32D192ED03ull + 104729u * static_cast<std::uint64_t>(trial) + 3);
  const double r = spec.max_shift_m * std::sqrt(rng.uniform());
  const double angle = rng.uniform(-M_PI, M_PI);
  BlockMove m;
  m.dx_m = r * std::cos(angle);
  m.dy_m = r * std::sin(angle);
  m.dyaw_rad = rng.uniform(-spec.max_turn_rad, spec.max_turn_rad);
  return m;
}

struct LiveScene {
  std::unique_ptr<sim::World> world;
  std::uint64_t seed = 0;
  BlockMove move;
  /// Live block pose against the demo's: T_base_block_live = motion * T_base_block_demo.
  /// A pose the demo reached relative to the block is `motion * T_demo` live.
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
};

/// Builds the live world for a demo recorded in `scene` with seed `demo_seed`, for block
/// `block`. Another block that would lie closer than the placement's separation to the moved
/// block (the fingers would touch it) is put where the target block lay in the live layout, or
/// where it lay in the demo's, whichever keeps the separation.
LiveScene makeLiveScene(const sim::SceneSpec& scene, std::uint64_t demo_seed, int block,
                               const LiveSceneSpec& spec, std::uint64_t seed, int trial);

}  // namespace servotree::sim_servo
