#include "servotree/nodes/select_demo.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "servotree/servo/camera_mounting.hpp"


namespace servotree::nodes {

bt::PortsList SelectDemo::providedPorts() {
  bt::PortsList ports = rankingPorts();
  // Selection defaults to the robust distance (servo::robustDistance): reprojection compares raw
  // RGB and picks wrong demos under a new light, new object colours or same-coloured blocks
  // (docs/robustness.md). AnyDemoMatches and Recover keep reprojection, whose limits they carry.
  ports.erase("distance");
  ports.insert(bt::InputPort<std::string>(
      "distance", "robust", "selection distance: robust, reprojection, point_quality, colour_quality, learned or random"));
  ports.insert(bt::InputPort<double>("max_score", std::numeric_limits<double>::infinity(),
                                     "FAILURE when the best candidate scores above this (default: no limit)"));
  ports.insert(bt::OutputPort<std::string>("demo", "{demo}", "name of the selected demonstration"));
  ports.insert(bt::OutputPort<std::string>("object", "{object}", "target object of the selected demonstration"));
  ports.insert(bt::OutputPort<double>("score", "{score}", "the selected demonstration's distance (lower is better)"));
  ports.insert(bt::InputPort<bool>("check_mounting", true,
                                   "FAILURE when the fingers in the wrist view are not where the pool's demonstrations "
                                   "saw them (the camera moved on the hand; servo/camera_mounting.hpp)"));
  ports.insert(bt::InputPort<std::string>(
      "exclude", "", "';'-separated demo names ranked but not chosen (those that already failed in this step), "
                     "while another scores within exclude_within times the best; names not in the pool are ignored"));
  ports.insert(bt::InputPort<double>(
      "exclude_within", 2.0, "the excluded demos give way only to one scoring at most this many times the best score "
                             "of all; when none does, the best of all is chosen, excluded or not"));
  ports.insert(reasonPort());
  return ports;
}

namespace {

// What is wrong with the wrist camera's mounting against the pool's first demonstration, if the
// fingers are as open in both and anything is; empty otherwise.
std::string mountingProblem(const servo::DemoSet& pool, const servo::Observation& live) {
  constexpr double kSameOpening_m = 0.002;
  if (pool.empty()) return {};
  const servo::DemoFrame& first = pool[0].first();
  if (first.depth_m.empty() || first.depth_m.size() != live.depth_m.size() || live.depth_m.type() != CV_32FC1 ||
      std::abs(first.gripper_width_m - live.gripper_width_m) > kSameOpening_m)
    return {};
  return servo::checkCameraMounting(first.depth_m, live.depth_m).problem;
}

}  // namespace

bt::NodeStatus SelectDemo::tick() {
  const double max_score = prepareRanking();

  TaskContext& ctx = context();
  const auto started = std::chrono::steady_clock::now();
  const servo::Observation live = arm().observe();
  if (input<bool>("check_mounting"))
    if (const std::string problem = mountingProblem(ctx.pool, live); !problem.empty()) {
      emitStep("select", "refused: " + problem, JsonObject().add("mounting", problem));
      return fail(problem);
    }
  servo::Ranking ranking;
  try {
    ranking = ranker_.rank(ctx, live, ctx.selections++);
  } catch (const std::exception& e) {
    invalid(e.what());
  }
  const std::vector<std::string> excluded = splitList(input<std::string>("exclude"));
  const double within = input<double>("exclude_within");
  if (!(within >= 1.0)) invalid("exclude_within must be a number >= 1, got " + formatShort(within));
  const bool left_out = ranking.leaveOut(excluded, within);

  const std::string distance = servo::toString(ranker_.distance());
  JsonObject json = rankingJson(ranking, ctx.pool, ranker_.distance(), ranker_.part());
  json.add("max_score", max_score);
  // What choosing cost (the view and the ranking), for the evaluation's pool-size experiment.
  json.add("selection_s", std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
  if (!ranking.best) {
    // leaveOut never leaves a finite candidate out alone: no best means no finite score at all.
    emitStep("select", "no candidate has a finite " + distance + " score", json);
    std::string why;
    for (const servo::CandidateScore& c : ranking.candidates)
      why += (why.empty() ? "" : "; ") + c.name + (c.note.empty() ? "" : ": " + c.note);
    return fail("no candidate has a finite " + distance + " score (" + why + ")");
  }
  const servo::CandidateScore& best = ranking.candidates[*ranking.best];
  if (best.score > max_score) {
    emitStep("select", "nothing under max_score " + formatShort(max_score) + ": best " + rankingSummary(ranking, ranker_.distance()), json);
    return fail("the best candidate " + best.name + " scores " + formatShort(best.score) + " (" + distance +
                "), above max_score " + formatShort(max_score));
  }
  const bool taken_again = !left_out && std::find(excluded.begin(), excluded.end(), best.name) != excluded.end();
  emitStep("select",
           "selected " + rankingSummary(ranking, ranker_.distance()) +
               (taken_again ? ", again: no other demo scores within " + formatShort(within) + " times it" : ""),
           json);
  ctx.selected_object.reset();
  if (best.robust && best.robust->live_footprint)
    ctx.selected_object = TaskContext::SelectedObject{best.name, ranker_.part(), *best.robust->live_footprint};
  output("demo", best.name);
  output("object", ctx.pool[best.index].demo.target_object);
  output("score", best.score);
  return bt::NodeStatus::SUCCESS;
}

}  // namespace servotree::nodes
