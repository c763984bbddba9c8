#include "servotree/nodes/any_demo_matches.hpp"

#include <cmath>


namespace servotree::nodes {

bt::PortsList AnyDemoMatches::providedPorts() {
  bt::PortsList ports = rankingPorts();
  ports.insert(bt::InputPort<double>("max_score", kDefaultMaxScore,
                                     "a candidate matches when it scores below this (the default suits "
                                     "'reprojection'; give one for other distances)"));
  ports.insert(bt::OutputPort<std::string>("best", "{best_demo}", "the best-scoring candidate, matching or not"));
  ports.insert(reasonPort());
  return ports;
}

bt::NodeStatus AnyDemoMatches::tick() {
  const double max_score = prepareRanking();
  TaskContext& ctx = context();
  const servo::Observation live = arm().observe();
  servo::Ranking ranking;
  try {
    ranking = ranker_.rank(ctx, live, ctx.selections);
  } catch (const std::exception& e) {
    invalid(e.what());
  }
  JsonObject json = rankingJson(ranking, ctx.pool, ranker_.distance(), ranker_.part());
  json.add("max_score", max_score);
  const std::string summary = rankingSummary(ranking, ranker_.distance());
  if (ranking.best) output("best", ranking.candidates[*ranking.best].name);
  const bool match = ranking.best && ranking.candidates[*ranking.best].score < max_score;
  json.add("match", match);
  if (match) {
    emitStep("check", "a demo matches: " + summary + " < " + formatShort(max_score), json);
    return bt::NodeStatus::SUCCESS;
  }
  emitStep("check", "no demo matches: " + summary + ", limit " + formatShort(max_score), json);
  return fail("no demo scores below max_score " + formatShort(max_score) + " (best: " + summary + ")", false);
}

}  // namespace servotree::nodes
