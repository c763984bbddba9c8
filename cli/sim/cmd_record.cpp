// `servotree record`: runs the scripted expert in the simulation and saves the episode as one
// demonstration folder (docs/demo-format.md), optionally with a video for a person to watch.
#include <filesystem>
#include <iostream>
#include <opencv2/videoio.hpp>

#include "args.hpp"
#include "command.hpp"
#include "recording_to_demo.hpp"
#include "servotree/sim/camera.hpp"
#include "servotree/sim/recorder.hpp"
#include "sim_cli_util.hpp"

namespace servotree::cli {
namespace {

int runRecord(const std::vector<std::string>& args) {
  std::string scene_name = "shape_sorting", object, seed_text = "0", out, resolution = "256x256", video;
  bool overwrite = false, keep_failed = false;
  ArgParser parser("servotree record --object NAME --out DIR [options]",
                   "Runs the scripted expert on one block of a simulated scene and saves the episode\n"
                   "as a demonstration folder (docs/demo-format.md). Exit status: 0 saved, 1 the expert\n"
                   "failed (nothing saved unless --keep-failed), 2 invalid input.");
  parser.option("--scene", &scene_name, "NAME|FILE", "scene name in sim/scenes or a scene file (default shape_sorting)");
  parser.option("--object", &object, "NAME", "block to pick and insert (e.g. square, circle, triangle)");
  parser.option("--seed", &seed_text, "N", "scene seed (default 0)");
  parser.option("--out", &out, "DIR", "demonstration folder to create");
  parser.option("--resolution", &resolution, "WxH", "wrist camera resolution (default 256x256)");
  parser.option("--video", &video, "FILE.mp4", "also write a video: scene camera and wrist camera side by side");
  parser.flag("--overwrite", &overwrite, "replace an existing demonstration folder");
  parser.flag("--keep-failed", &keep_failed, "save the episode even when the expert failed");
  if (auto exit_code = parser.parseOrExit(args, "servotree record")) return *exit_code;
  std::uint64_t seed = 0;
  int width = 0, height = 0;
  if (object.empty() || out.empty()) {
    std::cerr << "servotree record: --object and --out are required\n";
    return kInvalidInput;
  }
  if (!sim_util::parseSeed(seed_text, seed)) {
    std::cerr << "servotree record: --seed '" << seed_text << "' is not a non-negative integer\n";
    return kInvalidInput;
  }
  if (!sim_util::parseResolution(resolution, width, height)) {
    std::cerr << "servotree record: --resolution '" << resolution << "' is not WxH with 16..4096 pixels\n";
    return kInvalidInput;
  }
  if (std::filesystem::exists(out) && !overwrite) {
    std::cerr << "servotree record: " << out << " already exists (pass --overwrite to replace it)\n";
    return kInvalidInput;
  }
  try {
    const sim::SceneSpec scene = sim::loadScene(sim::resolveScenePath(scene_name));
    scene.blockIndex(object);  // unknown object: SceneError listing the blocks
    sim::RecordOptions options;
    options.width_px = width;
    options.height_px = height;
    cv::VideoWriter writer;
    if (!video.empty()) {
      const int side = 360;
      writer.open(video, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), scene.physics.control_rate_hz,
                  cv::Size(480 + side, side));
      if (!writer.isOpened()) {
        std::cerr << "servotree record: " << video << ": cannot open the video for writing\n";
        return kInvalidInput;
      }
      options.on_frame = [&writer, &scene, side](sim::SimRobot& robot, const sim::RecordedFrame& frame) {
        const sim::RenderedImages view = robot.renderer().render(robot.world(), sim::sceneView(scene, 480, side));
        cv::Mat wrist, canvas(side, 480 + side, CV_8UC3);
        cv::resize(frame.observation.rgb, wrist, cv::Size(side, side), 0, 0, cv::INTER_NEAREST);
        view.rgb.copyTo(canvas(cv::Rect(0, 0, 480, side)));
        wrist.copyTo(canvas(cv::Rect(480, 0, side, side)));
        cv::cvtColor(canvas, canvas, cv::COLOR_RGB2BGR);
        writer.write(canvas);
      };
    }
    const sim::Recording rec = sim::recordExpertEpisode(scene, seed, object, options);
    std::cout << "expert " << (rec.result.success ? "succeeded" : "failed: " + rec.result.failure) << " after "
              << rec.result.sim_time_s << " s simulated, " << rec.frames.size() << " frames\n";
    if (!rec.result.success && !keep_failed) return kFailure;
    const std::string name = std::filesystem::path(out).filename().string();
    servo::saveDemonstration(sim_util::toDemonstration(rec, name), out, overwrite);
    std::cout << "saved " << out << "\n";
    return rec.result.success ? kSuccess : kFailure;
  } catch (const sim::SceneError& e) {
    std::cerr << "servotree record: " << e.what() << "\n";
    return kInvalidInput;
  } catch (const std::exception& e) {
    std::cerr << "servotree record: " << e.what() << "\n";
    return kFailure;
  }
}

const bool registered =
    registerCommand({"record", "record a scripted-expert demonstration in the simulation", &runRecord});

}  // namespace
}  // namespace servotree::cli
