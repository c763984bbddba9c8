// `servotree record`: runs the scripted expert in the simulation and saves the episode as one
// demonstration folder (docs/demo-format.md), optionally with a video for a person to watch; with
// --seeds it records a pool of them (record_pool.hpp). In a tower scene the blocks above the one
// recorded are taken off first, unrecorded.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <opencv2/videoio.hpp>

#include "args.hpp"
#include "command.hpp"
#include "record_pool.hpp"
#include "recording_to_demo.hpp"
#include "servotree/sim/camera.hpp"
#include "servotree/sim/recorder.hpp"
#include "servotree/sim/variations.hpp"
#include "sim_cli_util.hpp"

namespace servotree::cli {
namespace {

struct PoolOptions {
  std::string seeds, objects, jobs;
  bool dry_run = false;
  bool depth_noise = false;
};

// "WxH", or the scene's wrist camera size when none was given. False when malformed.
bool resolutionFor(const sim::SceneSpec& scene, const std::string& text, int& width, int& height) {
  if (text.empty()) {
    width = scene.wrist_camera.width_px;
    height = scene.wrist_camera.height_px;
    return true;
  }
  return sim_util::parseResolution(text, width, height);
}

// Whether this machine can render at all, tried in a child process: the pool forks its workers
// and an EGL context does not survive fork(), so the parent must stay free of GL. Without a
// device the set-up is invalid (exit 2), which no amount of expert episodes can fix.
bool canRender(const sim::SceneSpec& scene, std::string& error) {
  int fds[2];
  if (::pipe(fds) != 0) return true;  // cannot tell: let the workers find out
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return true;
  }
  if (pid == 0) {
    ::close(fds[0]);
    int code = 0;
    try {
      sim::World world(scene, 0);
      sim::Renderer renderer(world);
    } catch (const std::exception& e) {
      const std::string what = e.what();
      [[maybe_unused]] const ssize_t written = ::write(fds[1], what.data(), what.size());
      code = 3;
    }
    ::close(fds[1]);
    ::_exit(code);
  }
  ::close(fds[1]);
  char buffer[1024];
  ssize_t n = 0;
  while ((n = ::read(fds[0], buffer, sizeof buffer)) > 0) error.append(buffer, static_cast<std::size_t>(n));
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

int runPool(const std::string& scene_name, const std::string& out, const std::string& resolution, bool seeds_given,
            const PoolOptions& pool_options) {
  if (out.empty()) {
    std::cerr << "servotree record: --out is required\n";
    return kInvalidInput;
  }
  if (!seeds_given) {
    std::cerr << "servotree record: --objects needs --seeds (e.g. --seeds 0-9)\n";
    return kInvalidInput;
  }
  pool::PoolRequest request;
  request.dir = out;
  request.dry_run = pool_options.dry_run;
  std::vector<std::uint64_t> seeds;
  std::string error;
  if (!pool::parseSeedList(pool_options.seeds, seeds, error)) {
    std::cerr << "servotree record: --seeds '" << pool_options.seeds << "': " << error << "\n";
    return kInvalidInput;
  }
  long workers = 1;
  if (!pool_options.jobs.empty() && (!parseLong(pool_options.jobs, workers) || workers < 1 || workers > 256)) {
    std::cerr << "servotree record: -j '" << pool_options.jobs << "' is not a number of workers from 1 to 256\n";
    return kInvalidInput;
  }
  request.workers = static_cast<int>(workers);
  try {
    const sim::SceneSpec scene = sim::loadScene(sim::resolveScenePath(scene_name));
    // A pool's index does not record variations, so a rerun could not tell varied demos from
    // nominal ones: pools are recorded in the nominal scene.
    if (!scene.variations.empty()) {
      std::cerr << "servotree record: " << scene.source << " has variations; a pool is recorded in the nominal scene "
                << "(record one varied demo with --object and --seed)\n";
      return kInvalidInput;
    }
    if (!resolutionFor(scene, resolution, request.settings.width_px, request.settings.height_px)) {
      std::cerr << "servotree record: --resolution '" << resolution << "' is not WxH with 16..4096 pixels\n";
      return kInvalidInput;
    }
    request.settings.depth_noise = pool_options.depth_noise;
    std::string render_error;
    if (!pool_options.dry_run && !canRender(scene, render_error)) {
      std::cerr << "servotree record: " << render_error << "\n";
      return kInvalidInput;
    }
    std::vector<std::string> objects;
    const std::string objects_text = pool_options.objects.empty() ? "all" : pool_options.objects;
    if (!pool::parseObjectList(objects_text, scene, objects, error)) {
      std::cerr << "servotree record: --objects '" << objects_text << "': " << error << "\n";
      return kInvalidInput;
    }
    request.settings.scene = scene.name;
    request.jobs = pool::makeJobs(seeds, objects);
    return pool::recordPool(scene, request);
  } catch (const sim::SceneError& e) {
    std::cerr << "servotree record: " << e.what() << "\n";
    return kInvalidInput;
  } catch (const std::exception& e) {
    std::cerr << "servotree record: " << e.what() << "\n";
    return kFailure;
  }
}

int runRecord(const std::vector<std::string>& raw_args) {
  // `-j N` is how everyone spells a worker count; the parser knows long options only.
  std::vector<std::string> args;
  for (const std::string& a : raw_args) {
    if (a == "-j") {
      args.push_back("--jobs");
    } else if (a.size() > 2 && a.compare(0, 2, "-j") == 0) {
      args.push_back("--jobs");
      args.push_back(a.substr(2));
    } else {
      args.push_back(a);
    }
  }
  std::string scene_name = "shape_sorting", object, seed_text = "0", out, resolution, video, depth_noise = "off";
  std::vector<std::string> vary;
  bool overwrite = false, keep_failed = false;
  PoolOptions pool_options;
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
  parser.option("--scene", &scene_name, "NAME|FILE", "scene name in sim/scenes or a scene file (default shape_sorting)");
  parser.option("--object", &object, "NAME", "block to pick and insert (e.g. square, circle, triangle)");
  parser.option("--seed", &seed_text, "N", "scene seed (default 0)");
  parser.option("--out", &out, "DIR", "demonstration folder to create (a pool: the pool's folder)");
  parser.option("--resolution", &resolution, "WxH", "wrist camera resolution (default: the scene's wrist_camera size)");
  parser.option("--depth-noise", &depth_noise, "off|d435",
                "depth as rendered (off, the default) or with the D435-like noise model (d435)");
  parser.option("--video", &video, "FILE.mp4", "also write a video: scene camera and wrist camera side by side");
  parser.repeated("--vary", &vary, "NAME[:STRENGTH]", "one demo: a variation of the scene (docs/robustness.md)");
  parser.flag("--overwrite", &overwrite, "replace an existing demonstration folder");
  parser.flag("--keep-failed", &keep_failed, "save the episode even when the expert failed");
  parser.option("--seeds", &pool_options.seeds, "LIST", "pool: scene seeds, A-B, A,B,C or a mix (0-4,7)");
  parser.option("--objects", &pool_options.objects, "LIST", "pool: 'all' (default) or blocks, e.g. square,circle");
  parser.option("--jobs", &pool_options.jobs, "N", "pool: worker processes, also -j N (default 1)");
  parser.flag("--dry-run", &pool_options.dry_run, "pool: list what would be recorded or kept, record nothing");
  if (auto exit_code = parser.parseOrExit(args, "servotree record")) return *exit_code;
  sim::DepthNoiseSpec noise;
  try {
    noise = sim::parseDepthNoise(depth_noise);
  } catch (const std::invalid_argument& e) {
    std::cerr << "servotree record: --depth-noise: " << e.what() << "\n";
    return kInvalidInput;
  }
  pool_options.depth_noise = noise.enabled;
  // Whether an option was given at all: `--seeds ''` is a pool with a bad seed list.
  auto given = [&args](const std::string& name) {
    return std::any_of(args.begin(), args.end(), [&name](const std::string& a) {
      return a == name || a.compare(0, name.size() + 1, name + "=") == 0;
    });
  };
  const bool seed_given = given("--seed");
  if (given("--seeds") || given("--objects")) {
    const char* single_only = !object.empty()      ? "--object"
                              : seed_given         ? "--seed"
                              : !vary.empty()      ? "--vary"
                              : !video.empty()     ? "--video"
                              : overwrite          ? "--overwrite"
                              : keep_failed        ? "--keep-failed"
                                                   : nullptr;
    if (single_only) {
      std::cerr << "servotree record: " << single_only
                << " is for one demo; a pool takes --seeds and --objects and never overwrites or keeps failed "
                   "episodes\n";
      return kInvalidInput;
    }
    return runPool(scene_name, out, resolution, given("--seeds"), pool_options);
  }
  if (!pool_options.jobs.empty() || pool_options.dry_run) {
    std::cerr << "servotree record: " << (pool_options.dry_run ? "--dry-run" : "-j") << " needs --seeds (a pool)\n";
    return kInvalidInput;
  }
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
  if (!resolution.empty() && !sim_util::parseResolution(resolution, width, height)) {
    std::cerr << "servotree record: --resolution '" << resolution << "' is not WxH with 16..4096 pixels\n";
    return kInvalidInput;
  }
  if (std::filesystem::exists(out) && !overwrite) {
    std::cerr << "servotree record: " << out << " already exists (pass --overwrite to replace it)\n";
    return kInvalidInput;
  }
  try {
    sim::SceneSpec scene = sim::loadVariedScene(scene_name, vary);
    scene.blockIndex(object);  // unknown object: SceneError listing the blocks
    resolutionFor(scene, resolution, width, height);
    sim::RecordOptions options;
    options.width_px = width;
    options.height_px = height;
    options.depth_noise = noise;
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
    const std::vector<std::string> above = pool::takeBlocksAboveOffFirst(options, scene, seed, object);
    if (!above.empty()) {
      std::cout << "taking off first (unrecorded):";
      for (const std::string& b : above) std::cout << " " << b;
      std::cout << "\n" << std::flush;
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
  } catch (const std::invalid_argument& e) {
    std::cerr << "servotree record: " << e.what() << "\n";  // a bad --vary
    return kInvalidInput;
  } catch (const sim::RenderError& e) {
    // No GL device is a set-up problem, not an expert failure.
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
