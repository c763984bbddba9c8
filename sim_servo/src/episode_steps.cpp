#include "servotree/sim_servo/episode_steps.hpp"

#include "servotree/sim/block_verdict.hpp"

namespace servotree::sim_servo {
namespace {

// A block counts as carried when it is this far above where it lay and this close to the TCP
// (a block of the scene is at most 6 cm across, so a held one is within a few cm of the TCP).
constexpr double kLiftedM = 0.02;
constexpr double kNearTcpM = 0.10;

// Conditions fail to steer a tree (no block left, no demo matches): that is not a step failing.
bool isCondition(const std::string& type) {
  return type == "ObjectsOnTable" || type == "AnyDemoMatches" || type == "IsHolding";
}

double secondsSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// `key`'s text, or "" when it is missing or null (a selection where no candidate scored has
// "best": null).
std::string textOf(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : std::string();
}

}  // namespace

EpisodeSteps::EpisodeSteps(const sim::World& world) : world_(world) {
  for (int b = 0; b < world.blockCount(); ++b) rest_z_m_.push_back(world.blockPose(b).translation().z());
  step_.started = std::chrono::steady_clock::now();
}

void EpisodeSteps::onEvent(const nodes::StepEvent& event) {
  nlohmann::json j = nlohmann::json::parse(event.json, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object()) return;
  const std::string type = j.value("type", "");
  if (event.kind == "select" && type == "SelectDemo") {
    if (open_) close();
    open(j);
    return;
  }
  if (event.kind == "failure" && !isCondition(type)) {
    if (!open_) {
      pending_failures_.push_back(j);
      return;
    }
    if (step_.failed_node.empty()) {
      step_.failed_node = event.node;
      step_.failed_type = type;
      step_.reason = j.value("reason", event.message);
    }
    return;
  }
  if (open_ && (event.kind == "servo" || event.kind == "insert")) step_.servo_steps += j.value("steps", 0);
}

void EpisodeSteps::afterTick() {
  if (open_) ++step_.ticks;
  const Eigen::Vector3d p_tcp = world_.T_base_tcp().translation();
  for (int b = 0; b < world_.blockCount(); ++b) {
    const Eigen::Vector3d p = world_.blockPose(b).translation();
    if (world_.gripperClosedCommand() && p.z() > rest_z_m_[b] + kLiftedM && (p - p_tcp).norm() < kNearTcpM)
      step_.in_hand = world_.scene().blocks[b].name;
  }
}

void EpisodeSteps::open(const nlohmann::json& select) {
  step_ = Step();
  step_.select = select;
  step_.features = std::move(next_features_);
  next_features_ = nullptr;
  step_.started = std::chrono::steady_clock::now();
  step_.sim_started_s = world_.time();
  open_ = true;
}

std::string EpisodeSteps::verdictOf(const Step& step) const {
  sim::BlockHistory history;
  history.out_of_time = step.reason.find("timeout") != std::string::npos;
  // The block the step carried was held, so it was dropped unless it went in; a step that
  // carried none did not grasp one.
  for (int b = 0; b < world_.blockCount(); ++b) {
    if (world_.scene().blocks[b].name != step.in_hand) continue;
    history.dropped = true;
    return sim::toString(sim::judgeBlock(world_.blockStatus(b), history));
  }
  history.not_grasped = true;
  return sim::toString(sim::judgeBlock(sim::BlockStatus{}, history));
}

void EpisodeSteps::close() {
  nlohmann::json row;
  row["step"] = steps_.size() + 1;
  row["in_hand"] = step_.in_hand;
  row["selected_demo"] = textOf(step_.select, "best");
  row["selected_block"] = "";
  row["distance"] = textOf(step_.select, "distance");
  nlohmann::json candidates = nlohmann::json::array();
  if (step_.select.contains("candidates"))
    for (const nlohmann::json& c : step_.select["candidates"]) {
      nlohmann::json out = {{"name", c.value("name", "")}, {"object", c.value("object", "")},
                            {"score", c.contains("score") ? c["score"] : nlohmann::json()}};
      if (c.value("left_out", false)) out["left_out"] = true;  // failed earlier in this step
      if (out["name"] == row["selected_demo"]) row["selected_block"] = out["object"];
      candidates.push_back(out);
    }
  row["candidates"] = candidates;
  if (!step_.features.is_null()) row["features"] = step_.features;
  row["servo_steps"] = step_.servo_steps;
  row["ticks"] = step_.ticks;
  row["failed_node"] = step_.failed_node;
  row["failed_type"] = step_.failed_type;
  row["reason"] = step_.reason;
  row["verdict"] = verdictOf(step_);
  row["sim_start_s"] = step_.sim_started_s;
  row["select_wall_s"] = step_.select.value("selection_s", 0.0);
  row["wall_s"] = secondsSince(step_.started);
  steps_.push_back(row);
  open_ = false;
}

nlohmann::json EpisodeSteps::finish() {
  if (!open_ && steps_.empty()) {
    // No selection at all (the first action failed before one): still one step, so that every
    // episode has a row and counts.
    open(nlohmann::json::object());
    if (!pending_failures_.empty()) {
      step_.failed_node = pending_failures_.front().value("node", "");
      step_.failed_type = pending_failures_.front().value("type", "");
      step_.reason = pending_failures_.front().value("reason", "");
    }
  }
  if (open_) close();
  return steps_;
}

}  // namespace servotree::sim_servo
