// The world's scene bodies: the table, the sorter box with its holed lid, the blocks and the
// variations' props, with their collision shapes and visual parts.
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>

#include <algorithm>
#include <stdexcept>

#include "world_impl.hpp"

namespace servotree::sim {

btCollisionShape* World::Impl::keep(btCollisionShape* s) {
  s->setMargin(kMargin_m);
  shapes.emplace_back(s);
  return s;
}

// A body that moves freely (a block, a distractor): no bounce, a little damping, asleep while
// it stays where it is (SleepAtRest). The caller owns and adds it.
btRigidBody* World::Impl::newMovableBody(btCollisionShape* shape, const Eigen::Isometry3d& T, double mass_kg,
                                         double friction) {
  btVector3 inertia(0, 0, 0);
  shape->calculateLocalInertia(mass_kg, inertia);
  auto* ms = new btDefaultMotionState(bt(T));
  motion_states.emplace_back(ms);
  btRigidBody::btRigidBodyConstructionInfo info(mass_kg, ms, shape, inertia);
  info.m_friction = friction;
  info.m_rollingFriction = 0.0;
  info.m_restitution = 0.0;
  info.m_linearDamping = 0.05;
  info.m_angularDamping = 0.05;
  auto* body = new btRigidBody(info);
  sleep_at_rest.watch(body);
  return body;
}

btRigidBody* World::Impl::addStatic(btCollisionShape* shape, const Eigen::Isometry3d& T, double friction) {
  btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, shape);
  info.m_startWorldTransform = bt(T);
  info.m_friction = friction;
  auto* body = new btRigidBody(info);
  statics.emplace_back(body);
  world->addRigidBody(body, kGroupStatic, kGroupBlock | kGroupArm);
  return body;
}

void World::Impl::addVisual(int body, const Eigen::Isometry3d& T, const MeshSpec& mesh, const Material& m, int id) {
  VisualPart v;
  v.body = body;
  v.T_body_part = T;
  v.mesh = mesh;
  v.material = m;
  v.object_id = id;
  visuals.push_back(v);
}

void World::Impl::buildTable() {
  const TableSpec& t = scene.table;
  const Eigen::Vector3d half(t.size_m.x() / 2, t.size_m.y() / 2, t.thickness_m / 2);
  const Eigen::Isometry3d T = translation(t.center_m.x(), t.center_m.y(), -t.thickness_m / 2);
  addStatic(keep(new btBoxShape(bt(half))), T, t.friction);
  addVisual(0, T, boxMesh(half), t.material, kTableId);
}

void World::Impl::buildBox() {
  const BoxSpec& b = scene.box;
  T_base_box = translation(b.center_m.x(), b.center_m.y(), 0) * Eigen::AngleAxisd(b.yaw_rad, Eigen::Vector3d::UnitZ());
  auto* compound = new btCompoundShape();
  shapes.emplace_back(compound);
  buildBoxWalls(compound);
  buildLid(compound);
  addStatic(compound, T_base_box, b.friction);
}

// The floor and the four walls, boxes of the box's compound.
void World::Impl::buildBoxWalls(btCompoundShape* compound) {
  const BoxSpec& b = scene.box;
  const double sx = b.outer_size_m.x() / 2, sy = b.outer_size_m.y() / 2, h = b.outer_size_m.z();
  const double w = b.wall_thickness_m, lid = b.lid_thickness_m;
  auto addBox = [&](const Eigen::Vector3d& half, const Eigen::Vector3d& centre) {
    btCollisionShape* s = keep(new btBoxShape(bt(half)));
    const Eigen::Isometry3d T = translation(centre.x(), centre.y(), centre.z());
    compound->addChildShape(bt(T), s);
    addVisual(0, T_base_box * T, boxMesh(half), b.material, kBoxId);
  };
  addBox({sx, sy, w / 2}, {0, 0, w / 2});                           // floor
  addBox({sx, w / 2, (h - lid) / 2}, {0, -sy + w / 2, (h - lid) / 2});  // walls
  addBox({sx, w / 2, (h - lid) / 2}, {0, sy - w / 2, (h - lid) / 2});
  addBox({w / 2, sy - w, (h - lid) / 2}, {-sx + w / 2, 0, (h - lid) / 2});
  addBox({w / 2, sy - w, (h - lid) / 2}, {sx - w / 2, 0, (h - lid) / 2});
}

void World::Impl::buildLid(btCompoundShape* compound) {
  const BoxSpec& b = scene.box;
  const double sx = b.outer_size_m.x() / 2, sy = b.outer_size_m.y() / 2;
  // Lid: one cell per hole along x, split half-way between neighbouring holes; each cell is
  // tiled by convex pieces around its hole.
  std::vector<int> order(b.holes.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::sort(order.begin(), order.end(), [&](int l, int r) { return b.holes[l].center_m.x() < b.holes[r].center_m.x(); });
  hole_outlines.resize(b.holes.size());
  double x_lo = -sx;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const HoleSpec& hole = b.holes[order[k]];
    const double x_hi = k + 1 < order.size() ? 0.5 * (hole.center_m.x() + b.holes[order[k + 1]].center_m.x()) : sx;
    Polygon2 outline = shapeOutline(hole.shape, hole.size_m, hole.clearance_m);
    for (auto& v : outline) v = Eigen::Rotation2Dd(hole.yaw_rad) * v + hole.center_m;
    hole_outlines[order[k]] = outline;
    std::vector<Polygon2> pieces;
    try {
      pieces = convexPiecesAroundHole({x_lo, -sy}, {x_hi, sy}, outline);
    } catch (const std::invalid_argument&) {
      throw SceneError(scene.source + ": box.holes: hole '" + hole.name + "' does not fit in its part of the lid");
    }
    for (const auto& piece : pieces) addLidPiece(compound, piece);
    x_lo = x_hi;
  }
}

void World::Impl::addLidPiece(btCompoundShape* compound, const Polygon2& piece) {
  const BoxSpec& b = scene.box;
  const double h = b.outer_size_m.z(), lid = b.lid_thickness_m;
  // Bullet collides a hull's points grown by its margin: the points are pulled in by the
  // margin so that the faces, and with them the hole's clearance, are where the scene says.
  auto* hull = new btConvexHullShape();
  for (const auto& v : insetPolygon(piece, kMargin_m)) {
    hull->addPoint(btVector3(v.x(), v.y(), h - lid + kMargin_m), false);
    hull->addPoint(btVector3(v.x(), v.y(), h - kMargin_m), false);
  }
  hull->recalcLocalAabb();
  keep(hull);
  compound->addChildShape(btTransform::getIdentity(), hull);
  MeshSpec m;
  m.kind = MeshSpec::Kind::kPrism;
  m.polygon = piece;
  m.z_min_m = h - lid;
  m.z_max_m = h;
  addVisual(0, T_base_box, m, b.material, kBoxId);
}

// A convex prism (centred, z from -height/2 to height/2) from its outline already pulled in
// by the margin: Bullet grows a hull by its margin, so the collision surface is the true prism.
btCollisionShape* World::Impl::prismShape(const Polygon2& inset_outline, double height_m) {
  auto* hull = new btConvexHullShape();
  for (const auto& v : inset_outline) {
    hull->addPoint(btVector3(v.x(), v.y(), -height_m / 2 + kMargin_m), false);
    hull->addPoint(btVector3(v.x(), v.y(), height_m / 2 - kMargin_m), false);
  }
  hull->recalcLocalAabb();
  return keep(hull);
}

btCollisionShape* World::Impl::blockShape(const BlockSpec& b, MeshSpec& mesh) {
  const double hh = b.height_m / 2;
  switch (b.shape) {
    case ShapeKind::kSquare:
      mesh = boxMesh({b.size_m / 2, b.size_m / 2, hh});
      return keep(new btBoxShape(btVector3(b.size_m / 2, b.size_m / 2, hh)));
    case ShapeKind::kCircle:
      mesh.kind = MeshSpec::Kind::kCylinder;
      mesh.radius_m = b.size_m / 2;
      mesh.length_m = b.height_m;
      return keep(new btCylinderShapeZ(btVector3(b.size_m / 2, b.size_m / 2, hh)));
    case ShapeKind::kTriangle:
    case ShapeKind::kHexagon: {
      mesh.kind = MeshSpec::Kind::kPrism;
      mesh.polygon = shapeOutline(b.shape, b.size_m, 0.0);
      mesh.z_min_m = -hh;
      mesh.z_max_m = hh;
      return prismShape(shapeOutline(b.shape, b.size_m, -kMargin_m), b.height_m);
    }
  }
  return nullptr;
}

void World::Impl::buildBlocks(const std::vector<Eigen::Isometry3d>& poses) {
  for (std::size_t i = 0; i < scene.blocks.size(); ++i) {
    const BlockSpec& b = scene.blocks[i];
    MeshSpec mesh;
    btRigidBody* body = newMovableBody(blockShape(b, mesh), poses[i], b.mass_kg, b.friction);
    blocks.emplace_back(body);
    world->addRigidBody(body, kGroupBlock, kGroupStatic | kGroupBlock | kGroupArm);
    addVisual(1 + static_cast<int>(i), Eigen::Isometry3d::Identity(), mesh, b.material, kFirstBlockId + static_cast<int>(i));
  }
}

// Distractors (movable, like blocks) and occluders (fixed to the table): real bodies that the
// arm, the blocks and the table collide with, drawn with their own mask ids.
void World::Impl::buildProps() {
  for (std::size_t i = 0; i < scene.props.size(); ++i) {
    const PropSpec& p = scene.props[i];
    MeshSpec mesh;
    btCollisionShape* shape = nullptr;
    if (p.round) {
      mesh.kind = MeshSpec::Kind::kCylinder;
      mesh.radius_m = p.diameter_m / 2;
      mesh.length_m = p.height_m;
      shape = keep(new btCylinderShapeZ(btVector3(p.diameter_m / 2, p.diameter_m / 2, p.height_m / 2)));
    } else {
      mesh.kind = MeshSpec::Kind::kPrism;
      mesh.polygon = p.footprint;
      mesh.z_min_m = -p.height_m / 2;
      mesh.z_max_m = p.height_m / 2;
      shape = prismShape(insetPolygon(p.footprint, kMargin_m), p.height_m);
    }
    btRigidBody* body = nullptr;
    if (p.mass_kg <= 0) {
      body = addStatic(shape, p.T_base_prop, p.friction);
    } else {
      body = newMovableBody(shape, p.T_base_prop, p.mass_kg, p.friction);
      movable_props.emplace_back(body);
      world->addRigidBody(body, kGroupBlock, kGroupStatic | kGroupBlock | kGroupArm);
    }
    props.push_back(body);
    addVisual(propBody(static_cast<int>(i)), Eigen::Isometry3d::Identity(), mesh, p.material,
              p.role == PropSpec::Role::kOccluder ? kOccluderId : kDistractorId);
  }
}

int World::blockCount() const { return static_cast<int>(impl_->blocks.size()); }
Eigen::Isometry3d World::blockPose(int i) const { return eig(impl_->blocks.at(i)->getWorldTransform()); }
Eigen::Vector3d World::blockLinearVelocity(int i) const { return eig(impl_->blocks.at(i)->getLinearVelocity()); }
void World::placeBlock(int i, const Eigen::Isometry3d& T) {
  btRigidBody* b = impl_->blocks.at(i).get();
  b->setWorldTransform(bt(T));
  b->getMotionState()->setWorldTransform(bt(T));
  b->setLinearVelocity(btVector3(0, 0, 0));
  b->setAngularVelocity(btVector3(0, 0, 0));
  b->clearForces();
  impl_->sleep_at_rest.restart(b);  // a sleeping block would stay where it was put, even in mid-air
  impl_->previous_z[i] = (impl_->T_base_box.inverse() * T.translation()).z();
  impl_->status[i] = BlockStatus{};
}
int World::propCount() const { return static_cast<int>(impl_->props.size()); }
Eigen::Isometry3d World::propPose(int i) const { return eig(impl_->props.at(i)->getWorldTransform()); }
Eigen::Isometry3d World::holePose(int h) const {
  const HoleSpec& hole = impl_->scene.box.holes.at(h);
  return impl_->T_base_box * translation(hole.center_m.x(), hole.center_m.y(), impl_->scene.box.outer_size_m.z()) *
         Eigen::AngleAxisd(hole.yaw_rad, Eigen::Vector3d::UnitZ());
}
double World::lidTopZ() const { return impl_->scene.box.outer_size_m.z(); }

}  // namespace servotree::sim
