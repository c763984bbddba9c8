// Internal: demo.json <-> Demonstration metadata, and the error-message prefix shared by the
// demo store. Not installed.
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "servotree/servo/demo.hpp"

namespace servotree::servo::detail {

// "demo 'WHERE' frame N (FILE): " with the frame and file parts left out when absent.
std::string demoErrorPrefix(const std::string& where, std::optional<std::size_t> frame = {},
                            const std::string& file = {});

// Empty if T is a rigid transform (orthonormal rotation with det +1, finite), else why not.
std::string rigidTransformProblem(const Eigen::Isometry3d& T);

// Parses a demo.json document into `demo` (metadata and frames without images). Throws
// DemoFormatError naming `where`, the frame and the field.
void parseManifest(const nlohmann::json& doc, const std::string& where, Demonstration& demo);

// The demo.json document for `demo` (which must be valid).
nlohmann::json writeManifest(const Demonstration& demo);

// Relative image paths of a frame: "rgb/000012.png" and so on. kind is "rgb", "depth", "mask".
std::string framePath(const char* kind, std::size_t frame_index);

}  // namespace servotree::servo::detail
