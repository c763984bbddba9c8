// The command line's --depth-noise: which depth-noise model a recording or a run renders with.
#include <stdexcept>

#include "servotree/sim/camera.hpp"

namespace servotree::sim {

DepthNoiseSpec parseDepthNoise(const std::string& text) {
  DepthNoiseSpec spec;
  if (text == "off") return spec;
  if (text == "d435") {
    spec.enabled = true;
    return spec;
  }
  throw std::invalid_argument("unknown depth noise '" + text + "' (off: exact depth, d435: the D435-like model)");
}

}  // namespace servotree::sim
