#include <iostream>

#include "args.hpp"
#include "command.hpp"
#include "pool_printing.hpp"
#include "record_args.hpp"
#include "servotree/sim/variations.hpp"
#include "servotree/sim_servo/pool_recording.hpp"
#include "servotree/util/seed_list.hpp"
#include "sim_cli_util.hpp"

namespace servotree::cli {

int failRecord(int status, const std::string& message) {
  std::cerr << "servotree record: " << message << "\n";
  return status;
}

int invalidRecordInput(const std::string& message) { return failRecord(kInvalidInput, message); }

bool resolutionFor(const sim::SceneSpec& scene, const std::string& text, int& width, int& height) {
  if (!text.empty()) return sim_util::parseResolution(text, width, height);
  width = scene.wrist_camera.width_px;
  height = scene.wrist_camera.height_px;
  return true;
}

int recordPoolFromArgs(const RecordArgs& a, bool seeds_given) {
  if (a.out.empty()) return invalidRecordInput("--out is required");
  if (!seeds_given) return invalidRecordInput("--objects needs --seeds (e.g. --seeds 0-9)");
  std::vector<std::uint64_t> seeds;
  std::string error;
  if (!util::parseSeedList(a.seeds, seeds, error)) return invalidRecordInput("--seeds '" + a.seeds + "': " + error);
  long workers = 1;
  if (!a.jobs.empty() && (!parseLong(a.jobs, workers) || workers < 1 || workers > 256))
    return invalidRecordInput("-j '" + a.jobs + "' is not a number of workers from 1 to 256");
  sim_servo::PoolRequest request{a.out, {}, {}, static_cast<int>(workers), a.dry_run};
  try {
    const sim::SceneSpec scene = sim::loadScene(sim::resolveScenePath(a.scene));
    // A pool's index does not record variations, so a rerun could not tell varied demos from
    // nominal ones: pools are recorded in the nominal scene.
    if (!scene.variations.empty())
      return invalidRecordInput(scene.source + " has variations; a pool is recorded in the nominal scene (record one varied demo "
                     "with --object and --seed)");
    if (!resolutionFor(scene, a.resolution, request.settings.width_px, request.settings.height_px))
      return invalidRecordInput("--resolution '" + a.resolution + "' is not WxH with 16..4096 pixels");
    request.settings.scene = scene.name;
    request.settings.depth_noise = a.noise.enabled;
    // Without a device to render with the set-up is invalid, which no expert episode can fix.
    if (const std::string problem = a.dry_run ? "" : sim_servo::renderingProblem(scene); !problem.empty())
      return invalidRecordInput(problem);
    std::vector<std::string> objects;
    const std::string objects_text = a.objects.empty() ? "all" : a.objects;
    if (!sim_servo::parseObjectList(objects_text, scene, objects, error))
      return invalidRecordInput("--objects '" + objects_text + "': " + error);
    request.jobs = sim_servo::makeJobs(seeds, objects);
    PoolPrinter printer;
    return printer.report(sim_servo::recordPool(scene, request, printer));
  } catch (const sim::SceneError& e) {
    return invalidRecordInput(e.what());
  } catch (const std::exception& e) {
    return failRecord(kFailure, e.what());
  }
}

}  // namespace servotree::cli
