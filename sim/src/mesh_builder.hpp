// Triangle soups (position + normal, counter-clockwise outward) for the visual primitives.
#pragma once

#include <vector>

#include "servotree/sim/visual.hpp"

namespace servotree::sim::detail {

struct Vertex {
  float position[3];
  float normal[3];
};

std::vector<Vertex> buildMesh(const MeshSpec& mesh);

}  // namespace servotree::sim::detail
