#include "servotree/sim_servo/episode.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "servotree/servo/colour_balance.hpp"
#include "servotree/servo/ranking.hpp"
#include "servotree/servo/stage_clock.hpp"
#include "servotree/sim/camera.hpp"
#include "servotree/sim/sim_robot.hpp"
#include "servotree/sim/variations.hpp"
#include "servotree/sim/world.hpp"
#include "servotree/sim_servo/episode_steps.hpp"
#include "servotree/sim_servo/episode_video.hpp"
#include "servotree/util/json_text.hpp"
#include "servotree/util/seed_mix.hpp"

namespace servotree::sim_servo {
namespace fs = std::filesystem;

namespace {
double secondsSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}
}  // namespace

std::string EpisodeResult::toJson() const {
  std::ostringstream json;
  json << "{\n  \"scene\": " << util::jsonString(scene) << ",\n  \"seed\": " << seed << ",\n  \"tree_status\": \""
       << bt::toString(tree_status) << "\",\n  \"sim_time_s\": " << sim_time_s << ",\n  \"faults_fired\": "
       << faults_fired << ",\n  \"blocks\": {";
  for (std::size_t b = 0; b < blocks.size(); ++b)
    json << (b ? "," : "") << "\n    " << util::jsonString(blocks[b].block) << ": \"" << sim::toString(blocks[b].verdict)
         << "\"";
  json << "\n  },\n  \"inserted\": " << inserted << ",\n  \"time_split_s\": " << time_split.dump()
       << ",\n  \"steps\": " << steps.dump() << "\n}\n";
  return json.str();
}

void checkEpisodeSettings(const std::string& scene, const std::string& depth_noise, const std::string& colour_balance,
                          const std::vector<std::string>& vary) {
  try {
    (void)sim::loadScene(sim::resolveScenePath(scene));
  } catch (const std::exception& e) {
    throw std::invalid_argument("--scene " + scene + ": " + e.what());
  }
  (void)sim::parseDepthNoise(depth_noise);
  (void)servo::parseColourBalance(colour_balance);
  for (const std::string& v : vary) (void)sim::parseVariationOverlay(v);
}

SimulatedEpisode::SimulatedEpisode(const sim::SceneSpec& scene, const fs::path& pool_dir, const EpisodeOptions& options,
                                   EventSink on_event)
    : options_(options), scene_(scene) {
  servo::resetStageTimes();
  if (!fs::is_directory(pool_dir))
    throw std::invalid_argument("--demos " + pool_dir.string() + ": no such folder (record one with "
                                "servotree record --seeds 0-9 --objects all --out " + pool_dir.string() + ")");
  context_ = std::make_shared<nodes::TaskContext>();
  context_->pool = servo::DemoSet::load(pool_dir);
  context_->flow = servo::makeOpticalFlow(options.flow);
  const bool balance = servo::parseColourBalance(options.colour_balance);  // std::invalid_argument
  context_->selection.match.balance_colours = balance;
  context_->sequence.servo.match.balance_colours = balance;
  context_->seed = options.seed;
  world_ = std::make_unique<sim::World>(scene_, options.seed);
  if (!options.fault.empty()) {
    sim::FaultSpec fault = sim::parseFaultSpec(options.fault);
    fault.seed = util::spreadSeed(fault.seed) + options.seed;  // each episode its own drops
    world_->setFault(fault);
  }
  sim::SimRobotOptions robot_options;
  robot_options.image_width_px = context_->pool[0].demo.intrinsics.width;
  robot_options.image_height_px = context_->pool[0].demo.intrinsics.height;
  robot_options.depth_noise = sim::parseDepthNoise(options.depth_noise);  // std::invalid_argument
  if (robot_options.depth_noise.enabled && world_->scene().wrist_camera.image_noise.depth_d435)
    throw std::invalid_argument("--depth-noise d435 and the depth_noise variation are the same noise: give one");
  robot_ = std::make_unique<sim::SimRobot>(*world_, robot_options);
  context_->robot = robot_.get();
  // Every report also goes to the step log the result carries.
  steps_ = std::make_unique<EpisodeSteps>(*world_);
  context_->report = [this, on_event = std::move(on_event)](const nodes::StepEvent& e) {
    if (options_.features && e.kind == "select") steps_->setFeatures(candidateFeatures(e));
    steps_->onEvent(e);
    if (on_event) on_event(e, world_->time());
  };
  for (int b = 0; b < world_->blockCount(); ++b) watch_.push_back({world_->blockPose(b).translation()});
  if (!options.video.empty()) video_ = std::make_unique<EpisodeRecorder>(options.video, scene_.physics.control_rate_hz);
  setup_s_ = secondsSince(started_);
}

SimulatedEpisode::~SimulatedEpisode() = default;

void SimulatedEpisode::afterTick() {
  steps_->afterTick();
  for (int b = 0; b < world_->blockCount(); ++b) {
    const Eigen::Vector3d p = world_->blockPose(b).translation();
    watch_[b].lifted = watch_[b].lifted || p.z() > watch_[b].start.z() + 0.02;
    watch_[b].moved = watch_[b].moved || (p - watch_[b].start).norm() > 0.005;
  }
  if (video_) video_->afterTick(*world_, *robot_);
}

EpisodeResult SimulatedEpisode::finish(bt::NodeStatus status) {
  world_->stepFor(1.5);  // let the last block settle before judging
  afterTick();
  EpisodeResult result;
  result.scene = scene_.name;
  result.seed = options_.seed;
  result.tree_status = status;
  result.sim_time_s = world_->time();
  result.faults_fired = world_->faultsFired();
  for (int b = 0; b < world_->blockCount(); ++b) {
    sim::BlockHistory history;
    history.dropped = watch_[b].lifted;
    history.not_grasped = watch_[b].moved;
    const sim::BlockVerdict verdict = sim::judgeBlock(world_->blockStatus(b), history);
    result.inserted += verdict == sim::BlockVerdict::kInserted;
    result.blocks.push_back({scene_.blocks[b].name, verdict});
  }
  result.time_split = timeSplit();
  result.steps = steps_->finish();
  return result;
}

// Where the episode's wall time went. The stages do not overlap; "other" is the rest (the
// tree and its nodes, the servo's own arithmetic, the final settling and judging). With
// features the extra rankings count as ranking, their renders as rendering.
nlohmann::json SimulatedEpisode::timeSplit() const {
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
nlohmann::json SimulatedEpisode::candidateFeatures(const nodes::StepEvent& e) {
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

}  // namespace servotree::sim_servo
