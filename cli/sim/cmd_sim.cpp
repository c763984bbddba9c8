// `servotree sim`: looking at and measuring the simulation.
//   sim snapshot: one picture of a scene (scene camera, or the wrist camera at the start pose).
//   sim expert:   the scripted expert's success rate per block over a range of seeds.
#include <chrono>
#include <iomanip>
#include <iostream>
#include <opencv2/imgproc.hpp>

#include "args.hpp"
#include "command.hpp"
#include "servotree/sim/camera.hpp"
#include "servotree/sim/expert.hpp"
#include "servotree/sim/renderer.hpp"
#include "sim_cli_util.hpp"

namespace servotree::cli {
namespace {

const char* kSimUsage =
    "usage: servotree sim snapshot --scene NAME --seed N --out FILE.png [--resolution WxH] [--wrist]\n"
    "       servotree sim expert [--scene NAME] [--seeds N] [--first-seed S] [--object NAME]...\n"
    "       servotree sim servo-check --object NAME [--trials N] [--seed N] [--flow SPEC] ...\n";

int snapshot(const std::vector<std::string>& args) {
  std::string scene_name = "shape_sorting", seed_text = "0", out, resolution = "640x480";
  bool wrist = false, mask = false;
  ArgParser parser("servotree sim snapshot --scene NAME --seed N --out FILE.png [options]",
                   "Renders one picture of a scene as it starts for a seed.");
  parser.option("--scene", &scene_name, "NAME|FILE", "scene name in sim/scenes or a scene file (default shape_sorting)");
  parser.option("--seed", &seed_text, "N", "scene seed (default 0)");
  parser.option("--out", &out, "FILE.png", "image to write");
  parser.option("--resolution", &resolution, "WxH", "image size (default 640x480)");
  parser.flag("--wrist", &wrist, "the wrist camera instead of the scene camera");
  parser.flag("--mask", &mask, "write the object-id mask (ids scaled for viewing) instead of colour");
  if (auto exit_code = parser.parseOrExit(args, "servotree sim snapshot")) return *exit_code;
  std::uint64_t seed = 0;
  int width = 0, height = 0;
  if (out.empty()) {
    std::cerr << "servotree sim snapshot: --out is required\n";
    return kInvalidInput;
  }
  if (!sim_util::parseSeed(seed_text, seed)) {
    std::cerr << "servotree sim snapshot: --seed '" << seed_text << "' is not a non-negative integer\n";
    return kInvalidInput;
  }
  if (!sim_util::parseResolution(resolution, width, height)) {
    std::cerr << "servotree sim snapshot: --resolution '" << resolution << "' is not WxH with 16..4096 pixels\n";
    return kInvalidInput;
  }
  try {
    const sim::SceneSpec scene = sim::loadScene(sim::resolveScenePath(scene_name));
    sim::World world(scene, seed);
    world.stepFor(0.25);  // let the blocks settle
    sim::Renderer renderer(world);
    const sim::CameraView view = wrist ? sim::wristView(scene.wrist_camera, world.T_base_tcp(), width, height)
                                       : sim::sceneView(scene, width, height);
    const sim::RenderedImages images = renderer.render(world, view);
    if (mask) {
      cv::Mat scaled;
      images.mask.convertTo(scaled, CV_8U, 12.0);
      cv::Mat rgb;
      cv::applyColorMap(scaled, rgb, cv::COLORMAP_JET);
      cv::cvtColor(rgb, rgb, cv::COLOR_BGR2RGB);
      sim_util::writeRgb(out, rgb);
    } else {
      sim_util::writeRgb(out, images.rgb);
    }
    std::cout << "wrote " << out << " (" << width << "x" << height << ", " << renderer.glRenderer() << ")\n";
    return kSuccess;
  } catch (const sim::SceneError& e) {
    std::cerr << "servotree sim snapshot: " << e.what() << "\n";
    return kInvalidInput;
  } catch (const std::exception& e) {
    std::cerr << "servotree sim snapshot: " << e.what() << "\n";
    return kFailure;
  }
}

int expert(const std::vector<std::string>& args) {
  std::string scene_name = "shape_sorting", seeds_text = "100", first_text = "0";
  std::vector<std::string> objects;
  bool verbose = false;
  ArgParser parser("servotree sim expert [options]",
                   "Runs the scripted expert (physics only, no rendering) for every block over a range of\n"
                   "seeds and prints the success rate per block. Exit status 0 when every block reaches\n"
                   "95 %, 1 otherwise.");
  parser.option("--scene", &scene_name, "NAME|FILE", "scene (default shape_sorting)");
  parser.option("--seeds", &seeds_text, "N", "number of seeds (default 100)");
  parser.option("--first-seed", &first_text, "S", "first seed (default 0)");
  parser.repeated("--object", &objects, "NAME", "only these blocks (default all)");
  parser.flag("--verbose", &verbose, "print every failure");
  if (auto exit_code = parser.parseOrExit(args, "servotree sim expert")) return *exit_code;
  std::uint64_t seeds = 0, first = 0;
  if (!sim_util::parseSeed(seeds_text, seeds) || seeds == 0 || !sim_util::parseSeed(first_text, first)) {
    std::cerr << "servotree sim expert: --seeds must be a positive integer and --first-seed a non-negative one\n";
    return kInvalidInput;
  }
  try {
    const sim::SceneSpec scene = sim::loadScene(sim::resolveScenePath(scene_name));
    if (objects.empty())
      for (const auto& b : scene.blocks) objects.push_back(b.name);
    for (const auto& o : objects) scene.blockIndex(o);
    bool all_good = true;
    double wall_s = 0;
    int episodes = 0;
    for (const auto& o : objects) {
      int ok = 0;
      for (std::uint64_t s = first; s < first + seeds; ++s) {
        const auto t0 = std::chrono::steady_clock::now();
        sim::World world(scene, s);
        sim::SimRobotOptions options;
        options.render = false;
        sim::SimRobot robot(world, options);
        sim::Expert e(robot, o);
        const sim::EpisodeResult r = e.run();
        wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        ++episodes;
        ok += r.success;
        if (!r.success && verbose) std::cout << "  seed " << s << " " << o << ": " << r.failure << "\n";
      }
      const double rate = 100.0 * ok / seeds;
      all_good = all_good && rate >= 95.0;
      std::cout << std::left << std::setw(10) << o << " " << ok << "/" << seeds << " (" << std::fixed
                << std::setprecision(1) << rate << " %)\n";
    }
    std::cout << "mean wall time per episode (physics only): " << std::setprecision(3) << wall_s / episodes << " s\n";
    return all_good ? kSuccess : kFailure;
  } catch (const sim::SceneError& e) {
    std::cerr << "servotree sim expert: " << e.what() << "\n";
    return kInvalidInput;
  } catch (const std::exception& e) {
    std::cerr << "servotree sim expert: " << e.what() << "\n";
    return kFailure;
  }
}

int runSim(const std::vector<std::string>& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    (args.empty() ? std::cerr : std::cout) << kSimUsage;
    return args.empty() ? kInvalidInput : kSuccess;
  }
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  if (args[0] == "snapshot") return snapshot(rest);
  if (args[0] == "expert") return expert(rest);
  std::cerr << "servotree sim: unknown subcommand '" << args[0] << "'\n" << kSimUsage;
  return kInvalidInput;
}

const bool registered =
    registerCommand({"sim", "simulation tools: scene snapshots, expert success rates, servo checks", &runSim});

}  // namespace
}  // namespace servotree::cli
