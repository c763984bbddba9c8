// `servotree record`: runs the scripted expert in the simulation and saves the episode as one
// demonstration folder (docs/demo-format.md), optionally with a video for a person to watch; with
// --seeds it records a pool of them (sim_servo's pool_recording.hpp, shown by pool_printing.hpp).
// In a tower scene the blocks above the one recorded are taken off first, unrecorded.
#include <algorithm>
#include <filesystem>
#include <iostream>

#include "args.hpp"
#include "command.hpp"
#include "record_args.hpp"
#include "servotree/sim/renderer.hpp"
#include "servotree/sim/variations.hpp"
#include "servotree/sim_servo/demo_recording.hpp"
#include "servotree/sim_servo/recording_to_demo.hpp"
#include "servotree/util/seed_list.hpp"
#include "sim_cli_util.hpp"

namespace servotree::cli {
namespace {

int runOne(const RecordArgs& a) {
  std::uint64_t seed = 0;
  sim_servo::DemoRecordingOptions options;
  if (a.object.empty() || a.out.empty()) return invalidRecordInput("--object and --out are required");
  if (!util::parseSeed(a.seed, seed)) return invalidRecordInput("--seed '" + a.seed + "' is not a non-negative integer");
  if (!a.resolution.empty() && !sim_util::parseResolution(a.resolution, options.record.width_px, options.record.height_px))
    return invalidRecordInput("--resolution '" + a.resolution + "' is not WxH with 16..4096 pixels");
  if (std::filesystem::exists(a.out) && !a.overwrite)
    return invalidRecordInput(a.out + " already exists (pass --overwrite to replace it)");
  try {
    const sim::SceneSpec scene = sim::loadVariedScene(a.scene, a.vary);
    scene.blockIndex(a.object);  // unknown object: SceneError listing the blocks
    resolutionFor(scene, a.resolution, options.record.width_px, options.record.height_px);
    options.record.depth_noise = a.noise;
    options.video = a.video;
    const sim::Recording rec = sim_servo::recordDemo(scene, seed, a.object, options, [](const auto& above) {
      if (above.empty()) return;
      std::cout << "taking off first (unrecorded):";
      for (const std::string& b : above) std::cout << " " << b;
      std::cout << "\n" << std::flush;
    });
    std::cout << "expert " << (rec.result.success ? "succeeded" : "failed: " + rec.result.failure) << " after "
              << rec.result.sim_time_s << " s simulated, " << rec.frames.size() << " frames\n";
    if (!rec.result.success && !a.keep_failed) return kFailure;
    const std::string name = std::filesystem::path(a.out).filename().string();
    servo::saveDemonstration(sim_servo::toDemonstration(rec, name), a.out, a.overwrite);
    std::cout << "saved " << a.out << "\n";
    return rec.result.success ? kSuccess : kFailure;
  } catch (const std::exception& e) {
    // A bad scene or --vary, a video that cannot be written, no GL device: input and set-up.
    const bool input = dynamic_cast<const sim::SceneError*>(&e) || dynamic_cast<const std::invalid_argument*>(&e) ||
                       dynamic_cast<const sim::RenderError*>(&e);
    return failRecord(input ? kInvalidInput : kFailure, e.what());
  }
}

ArgParser recordParser(RecordArgs& a) {
  ArgParser parser("servotree record --object NAME --seed N --out DIR [options]\n"
                   "       servotree record --seeds A-B --objects all|NAME,... --out POOL [-j N] [options]",
                   "Runs the scripted expert on one block of a simulated scene and saves the episode\n"
                   "as a demonstration folder (docs/demo-format.md). Exit status: 0 saved, 1 the expert\n"
                   "failed (nothing saved unless --keep-failed), 2 invalid input or set-up (e.g. no EGL\n"
                   "device to render with).\n"
                   "With --seeds, records a pool: one demo per seed and block in POOL/<object>_<seed>,\n"
                   "listed in POOL/index.json. A rerun keeps the complete demos and records the rest.\n"
                   "Exit status: 0 every demo present, 1 some expert episode failed, 2 invalid input.\n"
                   "In a tower scene the expert first takes the blocks above the recorded one off\n"
                   "(unrecorded, each into its hole) and goes back home: the demo shows the block at\n"
                   "the level where it lies once they are gone.");
  parser.option("--scene", &a.scene, "NAME|FILE", "scene name in sim/scenes or a scene file (default shape_sorting)");
  parser.option("--object", &a.object, "NAME", "block to pick and insert (e.g. square, circle, triangle)");
  parser.option("--seed", &a.seed, "N", "scene seed (default 0)");
  parser.option("--out", &a.out, "DIR", "demonstration folder to create (a pool: the pool's folder)");
  parser.option("--resolution", &a.resolution, "WxH", "wrist camera resolution (default: the scene's wrist_camera size)");
  parser.option("--depth-noise", &a.depth_noise, "off|d435",
                "depth as rendered (off, the default) or with the D435-like noise model (d435)");
  parser.option("--video", &a.video, "FILE.mp4", "also write a video: scene camera and wrist camera side by side");
  parser.repeated("--vary", &a.vary, "NAME[:STRENGTH]", "one demo: a variation of the scene (docs/robustness.md)");
  parser.flag("--overwrite", &a.overwrite, "replace an existing demonstration folder");
  parser.flag("--keep-failed", &a.keep_failed, "save the episode even when the expert failed");
  parser.option("--seeds", &a.seeds, "LIST", "pool: scene seeds, A-B, A,B,C or a mix (0-4,7)");
  parser.option("--objects", &a.objects, "LIST", "pool: 'all' (default) or blocks, e.g. square,circle");
  parser.option("--jobs", &a.jobs, "N", "pool: worker processes, also -j N (default 1)");
  parser.flag("--dry-run", &a.dry_run, "pool: list what would be recorded or kept, record nothing");
  return parser;
}

int runRecord(const std::vector<std::string>& raw_args) {
  const std::vector<std::string> args = withJobsSpelledOut(raw_args);
  RecordArgs a;
  if (auto exit_code = recordParser(a).parseOrExit(args, "servotree record")) return *exit_code;
  try {
    a.noise = sim::parseDepthNoise(a.depth_noise);
  } catch (const std::invalid_argument& e) {
    return invalidRecordInput(std::string("--depth-noise: ") + e.what());
  }
  // Whether an option was given at all: `--seeds ''` is a pool with a bad seed list.
  auto given = [&args](const std::string& name) {
    return std::any_of(args.begin(), args.end(), [&name](const std::string& arg) {
      return arg == name || arg.compare(0, name.size() + 1, name + "=") == 0;
    });
  };
  if (given("--seeds") || given("--objects")) {
    const char* single_only = !a.object.empty() ? "--object"    : given("--seed") ? "--seed"
                              : !a.vary.empty() ? "--vary"      : !a.video.empty() ? "--video"
                              : a.overwrite     ? "--overwrite" : a.keep_failed    ? "--keep-failed"
                                                                                   : nullptr;
    if (single_only)
      return invalidRecordInput(std::string(single_only) + " is for one demo; a pool takes --seeds and --objects and never "
                     "overwrites or keeps failed episodes");
    return recordPoolFromArgs(a, given("--seeds"));
  }
  if (!a.jobs.empty() || a.dry_run) return invalidRecordInput(std::string(a.dry_run ? "--dry-run" : "-j") + " needs --seeds (a pool)");
  return runOne(a);
}

const bool registered =
    registerCommand({"record", "record a scripted-expert demonstration in the simulation", &runRecord});

}  // namespace
}  // namespace servotree::cli
