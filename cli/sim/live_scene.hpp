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

namespace servotree::cli::sim_util {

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
inline LiveScene makeLiveScene(const sim::SceneSpec& scene, std::uint64_t demo_seed, int block,
                               const LiveSceneSpec& spec, std::uint64_t seed, int trial) {
  LiveScene live;
  live.seed = static_cast<std::uint64_t>(static_cast<std::int64_t>(demo_seed) + spec.seed_offset);
  live.world = std::make_unique<sim::World>(scene, live.seed);
  if (!spec.movesBlock() && spec.seed_offset == 0) return live;
  const sim::World demo_world(scene, demo_seed);
  const Eigen::Isometry3d T_demo_block = demo_world.blockPose(block);
  live.move = blockMove(seed, trial, spec);
  const Eigen::Vector3d c = T_demo_block.translation();
  live.motion = Eigen::Translation3d(live.move.dx_m, live.move.dy_m, 0) * Eigen::Translation3d(c) *
                Eigen::AngleAxisd(live.move.dyaw_rad, Eigen::Vector3d::UnitZ()) * Eigen::Translation3d(-c);
  const Eigen::Isometry3d T_live_block = live.motion * T_demo_block;
  const double separation = scene.placement.min_separation_m;
  std::vector<Eigen::Vector3d> taken{T_live_block.translation()};
  const auto clear = [&](const Eigen::Vector3d& p) {
    for (const Eigen::Vector3d& q : taken)
      if ((p - q).head<2>().norm() < separation) return false;
    return true;
  };
  std::vector<Eigen::Isometry3d> spares{live.world->blockPose(block)};
  for (int other = 0; other < live.world->blockCount(); ++other)
    if (other != block) spares.push_back(demo_world.blockPose(other));
  for (int other = 0; other < live.world->blockCount(); ++other) {
    if (other == block) continue;
    const Eigen::Isometry3d T_other = live.world->blockPose(other);
    if (clear(T_other.translation())) {
      taken.push_back(T_other.translation());
      continue;
    }
    for (const Eigen::Isometry3d& spare : spares) {
      if (!clear(spare.translation())) continue;
      Eigen::Isometry3d T = spare;
      T.linear() = T_other.linear();
      T.translation().z() = T_other.translation().z();
      live.world->placeBlock(other, T);
      taken.push_back(T.translation());
      break;
    }
  }
  live.world->placeBlock(block, T_live_block);
  return live;
}

}  // namespace servotree::cli::sim_util
