#include "servotree/sim/placement.hpp"

#include <algorithm>
#include <cmath>

#include "servotree/sim/rng.hpp"

namespace servotree::sim {
namespace {

Eigen::Isometry3d pose(double x, double y, double z, double yaw) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(x, y, z);
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

// Distance from a point to the box footprint (0 inside), base frame.
double distanceToBox(const BoxSpec& box, const Eigen::Vector2d& p) {
  const Eigen::Vector2d local = Eigen::Rotation2Dd(-box.yaw_rad) * (p - box.center_m);
  const Eigen::Vector2d d = (local.cwiseAbs() - box.outer_size_m.head<2>() / 2).cwiseMax(0.0);
  return d.norm();
}

}  // namespace

std::vector<Eigen::Isometry3d> drawBlockPoses(const SceneSpec& s, std::uint64_t seed) {
  Rng rng(seed * 0x2545F4914F6CDD1Dull + 17);
  const PlacementSpec& p = s.placement;
  // A tiny lift so blocks start just clear of what they rest on and settle without popping.
  const double gap_m = 0.0005;
  std::vector<Eigen::Isometry3d> poses(s.blocks.size());
  if (p.mode == PlacementMode::kTower) {
    std::vector<int> order(s.blocks.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
    for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng.index(i)]);
    const double x = rng.uniform(p.x_range_m[0], p.x_range_m[1]);
    const double y = rng.uniform(p.y_range_m[0], p.y_range_m[1]);
    double z = 0;
    for (int i : order) {
      const double yaw = rng.uniform(p.yaw_range_rad[0], p.yaw_range_rad[1]);
      // Stacked by hand: each block a few millimetres off the common axis.
      const double dx = rng.uniform(-p.tower_offset_m, p.tower_offset_m);
      const double dy = rng.uniform(-p.tower_offset_m, p.tower_offset_m);
      poses[i] = pose(x + dx, y + dy, z + s.blocks[i].height_m / 2 + gap_m, yaw);
      z += s.blocks[i].height_m + gap_m;
    }
    return poses;
  }
  for (std::size_t i = 0; i < s.blocks.size(); ++i) {
    const double r_i = circumradius(s.blocks[i].shape, s.blocks[i].size_m);
    bool placed = false;
    for (int attempt = 0; attempt < 1000 && !placed; ++attempt) {
      const Eigen::Vector2d xy(rng.uniform(p.x_range_m[0], p.x_range_m[1]), rng.uniform(p.y_range_m[0], p.y_range_m[1]));
      const double yaw = rng.uniform(p.yaw_range_rad[0], p.yaw_range_rad[1]);
      // Keep room for the open gripper (4 cm beyond the block) around each block and the box.
      bool ok = distanceToBox(s.box, xy) > r_i + 0.05;
      for (std::size_t k = 0; k < i && ok; ++k)
        ok = (poses[k].translation().head<2>() - xy).norm() >= p.min_separation_m;
      if (ok) {
        poses[i] = pose(xy.x(), xy.y(), s.blocks[i].height_m / 2 + gap_m, yaw);
        placed = true;
      }
    }
    if (!placed)
      throw SceneError(s.source + ": placement: no room for block '" + s.blocks[i].name +
                       "' in the x/y ranges with min_separation_m and clear of the box");
  }
  return poses;
}

}  // namespace servotree::sim
