// `servotree sim`: looking at and measuring the simulation.
//   sim snapshot: one picture of a scene (scene camera, or the wrist camera at the start pose).
//   sim expert:   the scripted expert's success rate per block over a range of seeds (in the tower
//                 scene, unstacking every block in one episode).
#include <chrono>
#include <cstdio>
#include <optional>
#include <iomanip>
#include <iostream>
#include <opencv2/imgproc.hpp>

#include "args.hpp"
#include "command.hpp"
#include "servotree/sim/camera.hpp"
#include "servotree/robot/pose.hpp"
#include "servotree/sim/expert.hpp"
#include "servotree/sim/ik.hpp"
#include "servotree/sim/renderer.hpp"
#include "servotree/sim/variations.hpp"
#include "sim_cli_util.hpp"

namespace servotree::cli {
namespace {

const char* kSimUsage =
    "usage: servotree sim snapshot --scene NAME --seed N --out FILE.png [--resolution WxH] [--wrist]\n"
    "                             [--vary NAME[:STRENGTH]]... [--beside-nominal] [--tcp X,Y,Z] [--mask|--depth]\n"
    "       servotree sim expert [--scene NAME] [--seeds N] [--first-seed S] [--object NAME]... [--unstack|--separate]\n"
    "       servotree sim servo-check --object NAME [--trials N] [--seed N] [--flow SPEC] ...\n";

// The picture of one world as it starts for a seed: the scene camera, or the wrist camera at
// the home pose (what demo selection compares) or with the arm put at a gripper-down TCP
// position; colour or the object-id mask.
cv::Mat startPicture(const sim::SceneSpec& scene, std::uint64_t seed, bool wrist, bool mask, bool depth, int width,
                     int height, const std::optional<Eigen::Vector3d>& p_tcp_m, std::string& gl_renderer) {
  sim::World world(scene, seed);
  world.stepFor(0.25);  // let the blocks settle
  if (p_tcp_m) {
    const sim::IkResult ik =
        sim::solveIk(robot::gripperDownPose(*p_tcp_m, scene.home.yaw_rad), world.jointPositions());
    if (!ik.q) throw std::invalid_argument("--tcp: " + ik.message);
    world.resetArm(*ik.q);
  }
  sim::Renderer renderer(world);
  gl_renderer = renderer.glRenderer();
  const sim::CameraView view = wrist ? sim::wristView(world.scene().wrist_camera, world.T_base_tcp(), width, height)
                                     : sim::sceneView(world.scene(), width, height);
  const sim::RenderedImages images = renderer.render(world, view);
  if (depth) {
    // 0.1 m white to 0.6 m black; no reading (0) red, so dropouts show.
    cv::Mat gray, rgb;
    images.depth_m.convertTo(gray, CV_8U, -255.0 / 0.5, 255.0 * 0.6 / 0.5);
    cv::cvtColor(gray, rgb, cv::COLOR_GRAY2RGB);
    rgb.setTo(cv::Scalar(220, 30, 30), images.depth_m <= 0);
    return rgb;
  }
  if (!mask) return images.rgb;
  cv::Mat scaled, rgb;
  images.mask.convertTo(scaled, CV_8U, 12.0);
  cv::applyColorMap(scaled, rgb, cv::COLORMAP_JET);
  cv::cvtColor(rgb, rgb, cv::COLOR_BGR2RGB);
  return rgb;
}

int snapshot(const std::vector<std::string>& args) {
  std::string scene_name = "shape_sorting", seed_text = "0", out, resolution;
  std::vector<std::string> vary;
  std::string tcp_text;
  bool wrist = false, mask = false, depth = false, beside_nominal = false;
  ArgParser parser("servotree sim snapshot --scene NAME --seed N --out FILE.png [options]",
                   "Renders one picture of a scene as it starts for a seed.");
  parser.option("--scene", &scene_name, "NAME|FILE", "scene name in sim/scenes or a scene file (default shape_sorting)");
  parser.option("--seed", &seed_text, "N", "scene seed (default 0)");
  parser.option("--out", &out, "FILE.png", "image to write");
  parser.option("--resolution", &resolution, "WxH",
                "image size (default 640x480; with --wrist the scene's wrist_camera size)");
  parser.flag("--wrist", &wrist, "the wrist camera instead of the scene camera");
  parser.flag("--mask", &mask, "write the object-id mask (ids scaled for viewing) instead of colour");
  parser.flag("--depth", &depth, "write the depth (0.1 m white to 0.6 m black, no reading red) instead of colour");
  parser.repeated("--vary", &vary, "NAME[:STRENGTH]", "a variation on top of the scene's own (docs/robustness.md)");
  parser.flag("--beside-nominal", &beside_nominal,
              "the scene without its variations on the left, with them on the right (same seed)");
  parser.option("--tcp", &tcp_text, "X,Y,Z", "with --wrist: the arm put (by IK) at this gripper-down TCP position, metres");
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
  if (!resolution.empty() && !sim_util::parseResolution(resolution, width, height)) {
    std::cerr << "servotree sim snapshot: --resolution '" << resolution << "' is not WxH with 16..4096 pixels\n";
    return kInvalidInput;
  }
  std::optional<Eigen::Vector3d> p_tcp_m;
  if (!tcp_text.empty()) {
    Eigen::Vector3d p;
    char c1 = 0, c2 = 0, rest = 0;
    if (!wrist || std::sscanf(tcp_text.c_str(), "%lf%c%lf%c%lf%c", &p.x(), &c1, &p.y(), &c2, &p.z(), &rest) != 5 ||
        c1 != ',' || c2 != ',') {
      std::cerr << "servotree sim snapshot: --tcp '" << tcp_text << "' is not X,Y,Z in metres (with --wrist)\n";
      return kInvalidInput;
    }
    p_tcp_m = p;
  }
  try {
    sim::SceneSpec scene = sim::loadVariedScene(scene_name, vary);
    if (resolution.empty()) {
      width = wrist ? scene.wrist_camera.width_px : 640;
      height = wrist ? scene.wrist_camera.height_px : 480;
    }
    std::string gl;
    cv::Mat picture = startPicture(scene, seed, wrist, mask, depth, width, height, p_tcp_m, gl);
    if (beside_nominal) {
      const cv::Mat nominal = startPicture(sim::nominalScene(scene), seed, wrist, mask, depth, width, height, p_tcp_m, gl);
      const int gap = std::max(2, width / 64);
      cv::Mat canvas(height, 2 * width + gap, CV_8UC3, cv::Scalar(255, 255, 255));
      nominal.copyTo(canvas(cv::Rect(0, 0, width, height)));
      picture.copyTo(canvas(cv::Rect(width + gap, 0, width, height)));
      picture = canvas;
    }
    sim_util::writeRgb(out, picture);
    std::cout << "wrote " << out << " (" << picture.cols << "x" << picture.rows << ", " << gl << ")\n";
    return kSuccess;
  } catch (const sim::SceneError& e) {
    std::cerr << "servotree sim snapshot: " << e.what() << "\n";
    return kInvalidInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << "servotree sim snapshot: " << e.what() << "\n";  // a bad --vary
    return kInvalidInput;
  } catch (const sim::RenderError& e) {
    std::cerr << "servotree sim snapshot: " << e.what() << "\n";  // no GL device: the set-up, exit 2
    return kInvalidInput;
  } catch (const std::exception& e) {
    std::cerr << "servotree sim snapshot: " << e.what() << "\n";
    return kFailure;
  }
}

// "square     97/100 (97.0 %)", without the line end.
void printRate(const std::string& label, int ok, std::uint64_t seeds) {
  std::cout << std::left << std::setw(10) << label << " " << ok << "/" << seeds << " (" << std::fixed
            << std::setprecision(1) << 100.0 * ok / seeds << " %)";
}

// One physics-only episode (a fresh world for `seed`, no rendering): returns what `run` returns
// for the world and its robot and adds the episode's wall time.
template <typename Run>
auto timedEpisode(const sim::SceneSpec& scene, std::uint64_t seed, double& wall_s, int& episodes, Run run) {
  const auto t0 = std::chrono::steady_clock::now();
  sim::World world(scene, seed);
  sim::SimRobotOptions options;
  options.render = false;
  sim::SimRobot robot(world, options);
  auto result = run(world, robot);
  wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ++episodes;
  return result;
}

// One block per episode in a fresh world (scattered scenes): the success rate per block.
bool expertSeparate(const sim::SceneSpec& scene, const std::vector<std::string>& objects, std::uint64_t first,
                    std::uint64_t seeds, bool verbose, double& wall_s, int& episodes) {
  bool all_good = true;
  for (const auto& o : objects) {
    int ok = 0;
    for (std::uint64_t s = first; s < first + seeds; ++s) {
      const sim::EpisodeResult r = timedEpisode(scene, s, wall_s, episodes, [&](sim::World&, sim::SimRobot& robot) {
        return sim::Expert(robot, o).run();
      });
      ok += r.success;
      if (!r.success && verbose) std::cout << "  seed " << s << " " << o << ": " << r.failure << "\n";
    }
    all_good = all_good && 100.0 * ok / seeds >= 95.0;
    printRate(o, ok, seeds);
    std::cout << "\n";
  }
  return all_good;
}

// Every block in one episode per seed, taken top-down (the tower scene): the success rate per
// block, per position in the stack and per episode (every block inserted).
bool expertUnstack(const sim::SceneSpec& scene, std::uint64_t first, std::uint64_t seeds, bool verbose, double& wall_s,
                   int& episodes) {
  const int n = static_cast<int>(scene.blocks.size());
  std::vector<int> per_block(n, 0), per_position(n, 0);
  int all_in = 0;
  for (std::uint64_t s = first; s < first + seeds; ++s) {
    const sim::SequenceResult r = timedEpisode(scene, s, wall_s, episodes, [](sim::World& world, sim::SimRobot& robot) {
      return sim::runSequence(robot, sim::topDownOrder(world));
    });
    all_in += r.success;
    for (int k = 0; k < n; ++k) {
      per_block[scene.blockIndex(r.blocks[k])] += r.results[k].success;
      per_position[k] += r.results[k].success;
      if (!r.results[k].success && verbose)
        std::cout << "  seed " << s << " " << r.blocks[k] << " (" << k + 1 << " of " << n << "): " << r.results[k].failure
                  << "\n";
    }
  }
  bool all_good = true;
  for (int b = 0; b < n; ++b) {
    printRate(scene.blocks[b].name, per_block[b], seeds);
    std::cout << "\n";
    all_good = all_good && 100.0 * per_block[b] / seeds >= 95.0;
  }
  for (int k = 0; k < n; ++k) {
    printRate("taken " + std::to_string(k + 1), per_position[k], seeds);
    std::cout << (k == 0 ? "  highest block at the start\n" : k == n - 1 ? "  lowest block\n" : "\n");
  }
  printRate("episode", all_in, seeds);
  std::cout << "  every block inserted\n";
  return all_good && 100.0 * all_in / seeds >= 95.0;
}

int expert(const std::vector<std::string>& args) {
  std::string scene_name = "shape_sorting", seeds_text = "100", first_text = "0";
  std::vector<std::string> objects;
  bool verbose = false, unstack = false, separate = false;
  ArgParser parser("servotree sim expert [options]",
                   "Runs the scripted expert (physics only, no rendering) over a range of seeds and prints\n"
                   "its success rate per block.\n"
                   "  separate (default for scattered scenes): each block in a fresh world per seed.\n"
                   "  unstack (default for tower scenes): all blocks in one world per seed, taken top-down\n"
                   "    by their true heights; also prints the rate per position in the stack and per\n"
                   "    episode (every block inserted).\n"
                   "Exit status 0 when every block (and, unstacking, the episode) reaches 95 %, 1 otherwise.");
  parser.option("--scene", &scene_name, "NAME|FILE", "scene (default shape_sorting)");
  parser.option("--seeds", &seeds_text, "N", "number of seeds (default 100)");
  parser.option("--first-seed", &first_text, "S", "first seed (default 0)");
  parser.repeated("--object", &objects, "NAME", "only these blocks (default all; separate mode only)");
  parser.flag("--unstack", &unstack, "all blocks in one episode, top-down (default for tower scenes)");
  parser.flag("--separate", &separate, "one block per episode (default for scattered scenes)");
  parser.flag("--verbose", &verbose, "print every failure");
  if (auto exit_code = parser.parseOrExit(args, "servotree sim expert")) return *exit_code;
  std::uint64_t seeds = 0, first = 0;
  if (!sim_util::parseSeed(seeds_text, seeds) || seeds == 0 || !sim_util::parseSeed(first_text, first)) {
    std::cerr << "servotree sim expert: --seeds must be a positive integer and --first-seed a non-negative one\n";
    return kInvalidInput;
  }
  if (unstack && separate) {
    std::cerr << "servotree sim expert: --unstack and --separate exclude each other\n";
    return kInvalidInput;
  }
  try {
    const sim::SceneSpec scene = sim::loadScene(sim::resolveScenePath(scene_name));
    if (!unstack && !separate) unstack = scene.placement.mode == sim::PlacementMode::kTower;
    if (unstack && !objects.empty()) {
      // Leaving a block out of a stack would leave the ones below it covered.
      std::cerr << "servotree sim expert: --object needs --separate; unstacking takes every block\n";
      return kInvalidInput;
    }
    if (objects.empty())
      for (const auto& b : scene.blocks) objects.push_back(b.name);
    for (const auto& o : objects) scene.blockIndex(o);
    double wall_s = 0;
    int episodes = 0;
    const bool all_good = unstack ? expertUnstack(scene, first, seeds, verbose, wall_s, episodes)
                                  : expertSeparate(scene, objects, first, seeds, verbose, wall_s, episodes);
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
