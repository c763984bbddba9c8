// What the renderer draws: primitive meshes attached to simulated bodies, each with a material
// and the object id written into the mask image.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "servotree/sim/scene.hpp"
#include "servotree/sim/shapes.hpp"

namespace servotree::sim {

/// Object ids in the mask image (CV_16UC1 when exported). Blocks are kFirstBlockId + index.
/// Distractors and the occluder (the variations' props) are kDistractorId and kOccluderId.
enum ObjectId : int {
  kBackgroundId = 0,
  kTableId = 1,
  kBoxId = 2,
  kRobotId = 3,
  kDistractorId = 4,
  kOccluderId = 5,
  kFirstBlockId = 10
};

struct MeshSpec {
  enum class Kind { kBox, kPrism, kCapsule, kCylinder } kind = Kind::kBox;
  Eigen::Vector3d half_extents_m{0.01, 0.01, 0.01};  ///< kBox
  Polygon2 polygon;                                   ///< kPrism: extruded along z
  double z_min_m = 0, z_max_m = 0;                    ///< kPrism
  double radius_m = 0, length_m = 0;                  ///< kCapsule / kCylinder: along z, centred
};

struct VisualPart {
  int body = 0;  ///< index into World::bodyPoses(); 0 is the fixed world
  Eigen::Isometry3d T_body_part = Eigen::Isometry3d::Identity();
  MeshSpec mesh;
  Material material;
  int object_id = kBackgroundId;
};

}  // namespace servotree::sim
