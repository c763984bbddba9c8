// The demonstration pool `servotree run --sim` uses when no --demos is given: every block of
// scenes 0-9 (development seeds), recorded once per scene into the user's cache and reused.
#pragma once

#include <filesystem>

#include "servotree/sim/scene.hpp"

namespace servotree::cli {

/// The default pool's folder for `nominal_scene` ($SERVOTREE_CACHE, else
/// $XDG_CACHE_HOME/servotree, else ~/.cache/servotree: pools/<scene>-seeds-0-9), recorded first
/// (two workers, with the pool's progress display) unless every demo is there already. Demos
/// that fail are reported and left out; throws std::invalid_argument when the pool cannot be
/// recorded at all (its folder is in the way, another run holds it).
std::filesystem::path ensureDefaultPool(const sim::SceneSpec& nominal_scene);

}  // namespace servotree::cli
