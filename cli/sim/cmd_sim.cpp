// `servotree sim`: looking at and measuring the simulation, and `sim snapshot`: one picture of a
// scene (scene camera, or the wrist camera at the start pose). `sim expert` and `sim servo-check`
// are commands of their own (cmd_sim_expert.cpp, cmd_servo_check.cpp).
#include <iostream>

#include "args.hpp"
#include "command.hpp"
#include "servotree/sim/renderer.hpp"
#include "servotree/sim/snapshot.hpp"
#include "servotree/sim/variations.hpp"
#include "sim_cli_util.hpp"

namespace servotree::cli {
namespace {

const char* kSimUsage =
    "usage: servotree sim snapshot --scene NAME --seed N --out FILE.png [--resolution WxH] [--wrist]\n"
    "                             [--vary NAME[:STRENGTH]]... [--beside-nominal] [--tcp X,Y,Z] [--mask|--depth]\n"
    "       servotree sim expert [--scene NAME] [--seeds N] [--first-seed S] [--object NAME]... [--unstack|--separate]\n"
    "       servotree sim servo-check --object NAME [--trials N] [--seed N] [--flow SPEC] ...\n";

int snapshot(const std::vector<std::string>& args) {
  const std::string command = "servotree sim snapshot";
  std::string scene_name = "shape_sorting", seed_text = "0", out, resolution, tcp_text;
  std::vector<std::string> vary;
  bool mask = false, depth = false;
  sim::SnapshotOptions options;
  ArgParser parser(command + " --scene NAME --seed N --out FILE.png [options]",
                   "Renders one picture of a scene as it starts for a seed.");
  parser.option("--scene", &scene_name, "NAME|FILE", "scene name in sim/scenes or a scene file (default shape_sorting)");
  parser.option("--seed", &seed_text, "N", "scene seed (default 0)");
  parser.option("--out", &out, "FILE.png", "image to write");
  parser.option("--resolution", &resolution, "WxH",
                "image size (default 640x480; with --wrist the scene's wrist_camera size)");
  parser.flag("--wrist", &options.wrist, "the wrist camera instead of the scene camera");
  parser.flag("--mask", &mask, "write the object-id mask (ids scaled for viewing) instead of colour");
  parser.flag("--depth", &depth, "write the depth (0.1 m white to 0.6 m black, no reading red) instead of colour");
  parser.repeated("--vary", &vary, "NAME[:STRENGTH]", "a variation on top of the scene's own (docs/robustness.md)");
  parser.flag("--beside-nominal", &options.beside_nominal,
              "the scene without its variations on the left, with them on the right (same seed)");
  parser.option("--tcp", &tcp_text, "X,Y,Z", "with --wrist: the arm put (by IK) at this gripper-down TCP position, metres");
  if (auto exit_code = parser.parseOrExit(args, command)) return *exit_code;
  std::uint64_t seed = 0;
  if (out.empty()) return sim_util::complain(command, "--out is required");
  if (!sim_util::parseSeed(seed_text, seed))
    return sim_util::complain(command, "--seed '" + seed_text + "' is not a non-negative integer");
  if (!resolution.empty() && !sim_util::parseResolution(resolution, options.width_px, options.height_px))
    return sim_util::complain(command, "--resolution '" + resolution + "' is not WxH with 16..4096 pixels");
  if (!tcp_text.empty()) {
    Eigen::Vector3d p;
    char c1 = 0, c2 = 0, rest = 0;
    if (!options.wrist ||
        std::sscanf(tcp_text.c_str(), "%lf%c%lf%c%lf%c", &p.x(), &c1, &p.y(), &c2, &p.z(), &rest) != 5 || c1 != ',' ||
        c2 != ',')
      return sim_util::complain(command, "--tcp '" + tcp_text + "' is not X,Y,Z in metres (with --wrist)");
    options.p_tcp_m = p;
  }
  options.image = depth ? sim::SnapshotImage::kDepth : mask ? sim::SnapshotImage::kMask : sim::SnapshotImage::kColour;
  try {
    const sim::Snapshot picture = sim::takeSnapshot(sim::loadVariedScene(scene_name, vary), seed, options);
    sim_util::writeRgb(out, picture.rgb);
    std::cout << "wrote " << out << " (" << picture.rgb.cols << "x" << picture.rgb.rows << ", " << picture.gl_renderer
              << ")\n";
    return kSuccess;
  } catch (const std::exception& e) {
    // No such scene, a bad --vary or --tcp, no GL device: the set-up, exit 2.
    const bool setup = dynamic_cast<const sim::SceneError*>(&e) || dynamic_cast<const std::invalid_argument*>(&e) ||
                       dynamic_cast<const sim::RenderError*>(&e);
    const bool tcp = dynamic_cast<const sim::UnreachableTcpError*>(&e);
    return sim_util::complain(command, (tcp ? "--tcp: " : "") + std::string(e.what()), setup ? kInvalidInput : kFailure);
  }
}

int runSim(const std::vector<std::string>& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    (args.empty() ? std::cerr : std::cout) << kSimUsage;
    return args.empty() ? kInvalidInput : kSuccess;
  }
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  if (args[0] == "snapshot") return snapshot(rest);
  std::cerr << "servotree sim: unknown subcommand '" << args[0] << "'\n" << kSimUsage;
  return kInvalidInput;
}

const bool registered =
    registerCommand({"sim", "simulation tools: scene snapshots, expert success rates, servo checks", &runSim});

}  // namespace
}  // namespace servotree::cli
