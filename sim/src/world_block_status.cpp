// Where each block is, as the success check sees it (BlockStatus): which hole it went through,
// whether it is inside the box, resting on the table or fallen off; updated after every step.
#include "world_impl.hpp"

namespace servotree::sim {
namespace {

constexpr double kRestSpeed_mps = 0.01;
constexpr double kRestTurn_radps = 0.1;

// The block's extent along the box's axes (box frame): the extreme points of its convex shape
// in +-x, +-y, +-z, exact at any tilt (a bounding box of the rotated shape would grow with it).
void extentInBox(const btRigidBody& body, const Eigen::Isometry3d& T_box_base, Eigen::Vector3d& low,
                 Eigen::Vector3d& high) {
  const Eigen::Isometry3d T_box_block = T_box_base * eig(body.getWorldTransform());
  const auto* convex = dynamic_cast<const btConvexShape*>(body.getCollisionShape());
  if (!convex) {  // every block is convex; a bounding box keeps the check conservative otherwise
    btVector3 lo, hi;
    body.getCollisionShape()->getAabb(bt(T_box_block), lo, hi);
    low = eig(lo);
    high = eig(hi);
    return;
  }
  for (int axis = 0; axis < 3; ++axis) {
    for (const double sign : {-1.0, 1.0}) {
      const Eigen::Vector3d dir_block = T_box_block.linear().transpose() * (sign * Eigen::Vector3d::Unit(axis));
      const Eigen::Vector3d p = T_box_block * eig(convex->localGetSupportingVertex(bt(dir_block)));
      (sign < 0 ? low : high)[axis] = p[axis];
    }
  }
}

}  // namespace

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
    const double underside = b.outer_size_m.z() - b.lid_thickness_m;
    s.inside_box = std::abs(p.x()) < ix && std::abs(p.y()) < iy && p.z() < underside;
    Eigen::Vector3d low, high;
    extentInBox(*blocks[i], T_box_base, low, high);
    s.wholly_inside = high.z() < underside && low.x() > -ix && high.x() < ix && low.y() > -iy && high.y() < iy;
    s.at_rest = blocks[i]->getLinearVelocity().length() < kRestSpeed_mps &&
                blocks[i]->getAngularVelocity().length() < kRestTurn_radps;
    s.own_hole_passed = s.hole_passed == scene.blocks[i].hole;
    s.inserted = s.wholly_inside && s.at_rest && s.own_hole_passed;
    const Eigen::Vector3d pb = eig(blocks[i]->getWorldTransform().getOrigin());
    const Eigen::Vector2d rel = pb.head<2>() - scene.table.center_m;
    const bool over_table = std::abs(rel.x()) < scene.table.size_m.x() / 2 && std::abs(rel.y()) < scene.table.size_m.y() / 2;
    s.fell_off_table = s.fell_off_table || pb.z() < -0.02 || (!over_table && pb.z() < 0.05);
    s.resting_on_table = !s.inside_box && over_table && std::abs(pb.z() - 0) < 0.06 &&
                         blocks[i]->getLinearVelocity().length() < kRestSpeed_mps;
  }
}

BlockStatus World::blockStatus(int i) const { return impl_->status.at(i); }

}  // namespace servotree::sim
