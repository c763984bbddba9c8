#include "servotree/sim_servo/live_scene.hpp"

namespace servotree::sim_servo {

LiveScene makeLiveScene(const sim::SceneSpec& scene, std::uint64_t demo_seed, int block,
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

}  // namespace servotree::sim_servo
