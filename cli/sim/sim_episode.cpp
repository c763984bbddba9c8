// The simulated episode behind `servotree run --sim`: the scene's world at the episode's seed,
// the simulated Panda handed to the task nodes, the demonstration pool (the default one is
// recorded once into a cache folder), a video if asked, and the simulator's verdict per block
// once the tree has ended. The nodes never see this file's ground truth; it only scores the run.
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "../eval/episode_steps.hpp"
#include "record_pool.hpp"
#include "servotree/servo/colour_balance.hpp"
#include "servotree/servo/ranking.hpp"
#include "servotree/servo/stage_clock.hpp"
#include "servotree/sim/camera.hpp"
#include "servotree/sim/sim_robot.hpp"
#include "servotree/sim/variations.hpp"
#include "servotree/sim/world.hpp"
#include "sim_host.hpp"

namespace servotree::cli {
namespace {

namespace fs = std::filesystem;

// The pool `run --sim` uses when none is given: every block of scenes 0-9 (development seeds),
// recorded once per scene into the user's cache.
constexpr std::uint64_t kDefaultPoolSeeds = 10;

fs::path cacheRoot() {
  if (const char* own = std::getenv("SERVOTREE_CACHE"); own && *own) return own;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return fs::path(xdg) / "servotree";
  if (const char* home = std::getenv("HOME"); home && *home) return fs::path(home) / ".cache" / "servotree";
  return fs::temp_directory_path() / "servotree-cache";
}

fs::path defaultPool(const sim::SceneSpec& scene) {
  const fs::path dir = cacheRoot() / "pools" / (scene.name + "-seeds-0-" + std::to_string(kDefaultPoolSeeds - 1));
  pool::PoolRequest request;
  request.dir = dir;
  request.settings.scene = scene.name;
  request.settings.width_px = scene.wrist_camera.width_px;
  request.settings.height_px = scene.wrist_camera.height_px;
  std::vector<std::uint64_t> seeds;
  for (std::uint64_t s = 0; s < kDefaultPoolSeeds; ++s) seeds.push_back(s);
  std::vector<std::string> objects;
  for (const sim::BlockSpec& b : scene.blocks) objects.push_back(b.name);
  request.jobs = pool::makeJobs(seeds, objects);
  bool complete = true;
  for (const pool::PoolJob& job : request.jobs)
    complete = complete && pool::inspectDemoFolder(dir / job.name, job, request.settings).state ==
                               pool::FolderState::kComplete;
  if (complete) return dir;
  std::cerr << "servotree run: recording the default demonstration pool (" << request.jobs.size()
            << " demos, once) into " << dir.string() << "\n";
  request.workers = 2;
  const int status = pool::recordPool(scene, request);
  if (status == 2) throw std::invalid_argument("the default pool at " + dir.string() + " cannot be recorded");
  if (status != 0) std::cerr << "servotree run: some demonstrations of the default pool failed; using the others\n";
  return dir;
}

// How a block fared, from what the simulator saw during and after the episode.
struct BlockWatch {
  Eigen::Vector3d start = Eigen::Vector3d::Zero();
  bool lifted = false;  // rose 2 cm above where it lay
  bool moved = false;   // displaced by more than 5 mm
};

class Episode : public SimEpisode {
 public:
  explicit Episode(const SimRunOptions& options) : options_(options) {
    servo::resetStageTimes();
    scene_ = sim::loadVariedScene(options.scene, options.vary);  // a bad --vary: exit 2
    // Demonstrations show the nominal scene: the default pool is recorded without variations.
    const fs::path pool_dir = options.demos.empty() ? defaultPool(sim::nominalScene(scene_)) : fs::path(options.demos);
    if (!fs::is_directory(pool_dir))
      throw std::invalid_argument("--demos " + pool_dir.string() + ": no such folder (record one with "
                                  "servotree record --seeds 0-9 --objects all --out " + pool_dir.string() + ")");
    context_ = std::make_shared<nodes::TaskContext>();
    context_->pool = servo::DemoSet::load(pool_dir);
    context_->flow = servo::makeOpticalFlow(options.flow);
    const bool balance = servo::parseColourBalance(options.colour_balance);  // std::invalid_argument: exit 2
    context_->selection.match.balance_colours = balance;
    context_->sequence.servo.match.balance_colours = balance;
    context_->seed = options.seed;
    world_ = std::make_unique<sim::World>(scene_, options.seed);
    if (!options.fault.empty()) {
      sim::FaultSpec fault = sim::parseFaultSpec(options.fault);
      fault.seed = fault.seed * 0x9E3779B97F4A7C15ull + options.seed;  // each episode its own drops
      world_->setFault(fault);
    }
    sim::SimRobotOptions robot_options;
    robot_options.image_width_px = context_->pool[0].demo.intrinsics.width;
    robot_options.image_height_px = context_->pool[0].demo.intrinsics.height;
    robot_options.depth_noise = sim::parseDepthNoise(options.depth_noise);  // std::invalid_argument: exit 2
    if (robot_options.depth_noise.enabled && world_->scene().wrist_camera.image_noise.depth_d435)
      throw std::invalid_argument("--depth-noise d435 and the depth_noise variation are the same noise: give one");
    robot_ = std::make_unique<sim::SimRobot>(*world_, robot_options);
    context_->robot = robot_.get();
    // Every report also goes to the step log the evaluation reads from --result.
    steps_ = std::make_unique<eval::EpisodeSteps>(*world_);
    context_->report = [this](const nodes::StepEvent& e) {
      if (options_.features && e.kind == "select") steps_->setFeatures(candidateFeatures(e));
      steps_->onEvent(e);
      if (options_.quiet) return;
      std::cout << "[" << std::fixed << std::setprecision(1) << std::setw(5) << world_->time() << " s] "
                << std::defaultfloat << e.node << ": " << e.message << std::endl;
    };
    for (int b = 0; b < world_->blockCount(); ++b) watch_.push_back({world_->blockPose(b).translation()});
    if (!options.video.empty()) {
      video_.open(options.video, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), scene_.physics.control_rate_hz,
                  cv::Size(480 + 360, 360));
      if (!video_.isOpened()) throw std::invalid_argument("--video " + options.video + ": cannot open for writing");
    }
    setup_s_ = secondsSince(started_);
  }

  nodes::TaskContextPtr context() override { return context_; }

  void afterTick() override {
    steps_->afterTick();
    for (int b = 0; b < world_->blockCount(); ++b) {
      const Eigen::Vector3d p = world_->blockPose(b).translation();
      watch_[b].lifted = watch_[b].lifted || p.z() > watch_[b].start.z() + 0.02;
      watch_[b].moved = watch_[b].moved || (p - watch_[b].start).norm() > 0.005;
    }
    if (video_.isOpened() && world_->time() > last_frame_s_ + 0.5 / scene_.physics.control_rate_hz) {
      last_frame_s_ = world_->time();
      writeVideoFrame();
    }
  }

  bool finish(bt::NodeStatus status) override {
    world_->stepFor(1.5);  // let the last block settle before judging
    afterTick();
    std::ostringstream json;
    json << "{\n  \"scene\": \"" << scene_.name << "\",\n  \"seed\": " << options_.seed << ",\n  \"tree_status\": \""
         << bt::toString(status) << "\",\n  \"sim_time_s\": " << world_->time() << ",\n  \"faults_fired\": "
         << world_->faultsFired() << ",\n  \"blocks\": {";
    int inserted = 0;
    std::cout << "result:";
    for (int b = 0; b < world_->blockCount(); ++b) {
      const sim::BlockStatus s = world_->blockStatus(b);
      const std::string verdict = s.inserted     ? "inserted"
                                  : s.inside_box ? "wrong_hole"
                                  : watch_[b].lifted ? "dropped"
                                  : watch_[b].moved  ? "not_grasped"
                                                     : "on_table";
      inserted += s.inserted;
      std::cout << " " << scene_.blocks[b].name << " " << verdict;
      json << (b ? "," : "") << "\n    \"" << scene_.blocks[b].name << "\": \"" << verdict << "\"";
    }
    std::cout << " (" << inserted << "/" << world_->blockCount() << " inserted, " << std::fixed << std::setprecision(1)
              << world_->time() << " s simulated)" << std::defaultfloat << "\n";
    json << "\n  },\n  \"inserted\": " << inserted << ",\n  \"time_split_s\": " << timeSplit().dump()
         << ",\n  \"steps\": " << steps_->finish().dump() << "\n}\n";
    if (options_.result.empty()) return true;
    std::ofstream out(options_.result);
    out << json.str();
    out.close();
    if (!out) {
      std::cerr << "servotree run: --result " << options_.result << ": cannot write\n";
      return false;
    }
    return true;
  }

 private:
  using Clock = std::chrono::steady_clock;
  static double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

  // Where the episode's wall time went. The stages do not overlap; "other" is the rest (the
  // tree and its nodes, the servo's own arithmetic, the final settling and judging). With
  // --features the extra rankings count as ranking, their renders as rendering.
  nlohmann::json timeSplit() const {
    const double total_s = secondsSince(started_);
    const sim::SimRobot::TimeSpent robot = robot_->timeSpent();
    const servo::StageTimes servo = servo::stageTimes();
    const double known_s = setup_s_ + robot.physics_s + robot.rendering_s + servo.flow_s + servo.fit_s + servo.ranking_s;
    return {{"total", total_s},          {"setup", setup_s_},    {"physics", robot.physics_s},
            {"rendering", robot.rendering_s}, {"flow", servo.flow_s}, {"fit", servo.fit_s},
            {"ranking", servo.ranking_s}, {"other", std::max(0.0, total_s - known_s)}};
  }

  // Every candidate's three distances at this selection, as the learned distance takes them
  // (servo::learnedInputs): ranked once more with the learned distance, which computes all
  // three, on the view the selection just saw (the robot has not moved since). The network is
  // a placeholder; only the distances are kept.
  nlohmann::json candidateFeatures(const nodes::StepEvent& e) {
    const nlohmann::json select = nlohmann::json::parse(e.json, nullptr, false);
    if (select.is_discarded() || select.value("type", "") != "SelectDemo") return nullptr;
    static const servo::Mlp placeholder = [] {
      servo::Mlp mlp({3, 2, 1}, 0);
      mlp.setInputNames({servo::kLearnedInputNames[0], servo::kLearnedInputNames[1], servo::kLearnedInputNames[2]});
      return mlp;
    }();
    servo::SelectionParams params = context_->selection;
    params.distance = servo::DistanceKind::Learned;
    params.mlp = &placeholder;
    params.keep_diagnostics = false;
    params.filter.part = select.value("part", "grasp");
    const servo::Observation live = robot_->observe();
    const servo::Ranking ranking = servo::rankDemonstrations(live, context_->pool, *context_->flow, params);
    nlohmann::json features = nlohmann::json::array();
    for (const servo::CandidateScore& c : ranking.candidates) {
      const Eigen::Vector3d x = servo::learnedInputs(c.point_quality, c.colour_quality, c.reprojection, params.outlier_m);
      features.push_back({{"name", c.name}, {servo::kLearnedInputNames[0], x[0]}, {servo::kLearnedInputNames[1], x[1]},
                          {servo::kLearnedInputNames[2], std::isfinite(x[2]) ? nlohmann::json(x[2]) : nlohmann::json()}});
    }
    return features;
  }

  void writeVideoFrame() {
    const int side = 360;
    const sim::RenderedImages view = robot_->renderer().render(*world_, sim::sceneView(scene_, 480, side));
    const sim::RenderedImages wrist_images = robot_->renderWrist();
    cv::Mat wrist, canvas(side, 480 + side, CV_8UC3);
    cv::resize(wrist_images.rgb, wrist, cv::Size(side, side), 0, 0, cv::INTER_NEAREST);
    view.rgb.copyTo(canvas(cv::Rect(0, 0, 480, side)));
    wrist.copyTo(canvas(cv::Rect(480, 0, side, side)));
    cv::cvtColor(canvas, canvas, cv::COLOR_RGB2BGR);
    video_.write(canvas);
  }

  SimRunOptions options_;
  Clock::time_point started_ = Clock::now();  // the episode was made: the constructor body runs after
  double setup_s_ = 0;  // loading the scene and the pool, making the world and the robot
  sim::SceneSpec scene_;
  std::unique_ptr<sim::World> world_;
  std::unique_ptr<sim::SimRobot> robot_;
  nodes::TaskContextPtr context_;
  std::vector<BlockWatch> watch_;
  std::unique_ptr<eval::EpisodeSteps> steps_;
  cv::VideoWriter video_;
  double last_frame_s_ = -1;
};

// Bad scenes and pools are the user's input: std::invalid_argument, exit status 2.
const bool registered = registerSimEpisodeFactory([](const SimRunOptions& options) -> std::unique_ptr<SimEpisode> {
  try {
    return std::make_unique<Episode>(options);
  } catch (const sim::SceneError& e) {
    throw std::invalid_argument(std::string("--sim: ") + e.what());
  } catch (const servo::DemoFormatError& e) {
    throw std::invalid_argument(std::string("--demos: ") + e.what());
  }
});

}  // namespace
}  // namespace servotree::cli
