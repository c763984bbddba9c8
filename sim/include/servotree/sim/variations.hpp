// Nuisance variations of the live scene for the robustness experiments (issue 13,
// docs/robustness.md): recoloured blocks, distractors, an occluder, new table and background,
// light, camera noise and mounting error, an unseen block. They are data: the scene file's
// "variations" object, or `--vary NAME[:STRENGTH]` on the command line, and World applies them
// for its seed. See docs/sim.md for the scene format.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "servotree/sim/scene.hpp"

namespace servotree::sim {

/// Every variation's name, in the order they are applied:
/// same_colour, recolour, texture, light, unseen_block, distractors, occluder, depth_noise,
/// rgb_noise, blur, mounting.
const std::vector<std::string>& variationNames();

/// Whether a variation has a strength (same_colour, unseen_block and depth_noise do not).
bool variationHasStrength(const std::string& name);

/// Whether a variation changes only what the camera sees (colours, textures, light, camera
/// noise and mounting), as opposed to adding or changing bodies in the world.
bool variationIsAppearance(const std::string& name);

/// Parses `--vary NAME[:STRENGTH]`, e.g. "recolour:0.5" or "same_colour". Throws
/// std::invalid_argument naming the text and what is wrong: an unknown name (with the nearest
/// known one), a strength that is not a number in [0, 1], or a strength for a variation that
/// has none.
VariationSpec parseVariationOverlay(const std::string& text);

/// Adds each overlay to the scene's variations; one the scene already has takes the overlay's
/// strength (and its block, when it names one) and keeps its other fields.
void overlayVariations(SceneSpec& scene, const std::vector<VariationSpec>& overlays);

/// The scene `name_or_path` (resolveScenePath) with every `--vary` text parsed and overlaid,
/// as `record`, `run` and `sim snapshot` read their scene. Throws what loadScene and
/// parseVariationOverlay throw.
SceneSpec loadVariedScene(const std::string& name_or_path, const std::vector<std::string>& vary);

/// The scene as the variations make it for `seed` (each drawn from its own stream of the seed,
/// so adding one variation does not change another's draw, and the block layout is the
/// nominal one): materials, lights, background, the camera's noise and mounting error, an
/// unseen block's shape, and the props (distractors, occluder). A scene without variations, or
/// one already applied, is returned as it is. Throws SceneError (naming "variations.NAME") when
/// a variation cannot be made for this scene and seed, e.g. no room for the distractors.
SceneSpec applyVariations(const SceneSpec& scene, std::uint64_t seed);

/// The scene without its variations: what demonstrations are recorded in.
SceneSpec nominalScene(const SceneSpec& scene);

}  // namespace servotree::sim
