// Where each block is, as the success check sees it (BlockStatus): which hole it went through,
// whether it is inside the box, resting on the table or fallen off; updated after every step.
#include "world_impl.hpp"

namespace servotree::sim {

void World::Impl::startBlockStatus() {
  status.resize(blocks.size());
  previous_z.resize(blocks.size());
  for (std::size_t i = 0; i < blocks.size(); ++i) previous_z[i] = blocks[i]->getWorldTransform().getOrigin().z();
}

void World::Impl::updateStatus() {
  const BoxSpec& b = scene.box;
  const Eigen::Isometry3d T_box_base = T_base_box.inverse();
  const double lid_mid = b.outer_size_m.z() - b.lid_thickness_m / 2;
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    const Eigen::Vector3d p = T_box_base * eig(blocks[i]->getWorldTransform().getOrigin());
    BlockStatus& s = status[i];
    if (previous_z[i] >= lid_mid && p.z() < lid_mid) {
      for (std::size_t h = 0; h < hole_outlines.size(); ++h)
        if (polygonContains(hole_outlines[h], p.head<2>())) s.hole_passed = b.holes[h].name;
    }
    previous_z[i] = p.z();
    const double ix = b.outer_size_m.x() / 2 - b.wall_thickness_m, iy = b.outer_size_m.y() / 2 - b.wall_thickness_m;
    s.inside_box = std::abs(p.x()) < ix && std::abs(p.y()) < iy && p.z() < b.outer_size_m.z() - b.lid_thickness_m;
    s.inserted = s.inside_box && s.hole_passed == scene.blocks[i].hole;
    const Eigen::Vector3d pb = eig(blocks[i]->getWorldTransform().getOrigin());
    const Eigen::Vector2d rel = pb.head<2>() - scene.table.center_m;
    const bool over_table = std::abs(rel.x()) < scene.table.size_m.x() / 2 && std::abs(rel.y()) < scene.table.size_m.y() / 2;
    s.fell_off_table = s.fell_off_table || pb.z() < -0.02 || (!over_table && pb.z() < 0.05);
    s.resting_on_table = !s.inside_box && over_table && std::abs(pb.z() - 0) < 0.06 &&
                         blocks[i]->getLinearVelocity().length() < 0.01;
  }
}

BlockStatus World::blockStatus(int i) const { return impl_->status.at(i); }

}  // namespace servotree::sim
