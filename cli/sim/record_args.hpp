// `servotree record`'s arguments, shared by its two forms: one demonstration (cmd_record.cpp)
// and a pool of them (record_pool_form.cpp).
#pragma once

#include <string>
#include <vector>

#include "servotree/sim/scene.hpp"
#include "servotree/sim/sim_robot.hpp"

namespace servotree::cli {

struct RecordArgs {
  std::string scene = "shape_sorting", object, seed = "0", out, resolution, video, depth_noise = "off";
  std::vector<std::string> vary;
  bool overwrite = false, keep_failed = false;
  std::string seeds, objects, jobs;  // a pool
  bool dry_run = false;
  sim::DepthNoiseSpec noise;
};

/// Prints "servotree record: MESSAGE" to stderr and returns `status`.
int failRecord(int status, const std::string& message);
/// failRecord(kInvalidInput, message).
int invalidRecordInput(const std::string& message);

/// "WxH", or the scene's wrist camera size when `text` is empty. False when malformed.
bool resolutionFor(const sim::SceneSpec& scene, const std::string& text, int& width, int& height);

/// The pool form (`--seeds`, `--objects`): checks the arguments, records, prints; the exit status.
int recordPoolFromArgs(const RecordArgs& a, bool seeds_given);

}  // namespace servotree::cli
