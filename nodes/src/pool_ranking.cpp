#include "servotree/nodes/pool_ranking.hpp"

#include <cmath>
#include <stdexcept>

namespace servotree::nodes {

std::filesystem::path shippedWeightFile() { return std::filesystem::path(SERVOTREE_WEIGHTS_DIR) / "selector.mlp"; }

bt::PortsList rankingPorts() {
  return {bt::InputPort<std::string>("distance", "reprojection",
                                     "selection distance: point_quality, colour_quality, reprojection, robust, learned or random"),
          bt::InputPort<std::string>("weights", "",
                                     "MLP weight file of the learned distance (servo Mlp::save format); "
                                     "empty: the shipped weights/selector.mlp; read for distance 'learned' only"),
          bt::InputPort<std::string>("objects", "",
                                     "';'-separated target objects the candidates must have; empty: every object"),
          bt::InputPort<std::string>("part", "grasp",
                                     "demo part whose first frame is compared with the live view"),
          bt::InputPort<std::string>("demos", "", "';'-separated demo names to choose from; empty: the whole pool")};
}

void PoolRanker::prepare(const TaskContext& context, const RankingRequest& request) {
  servo::SelectionParams params = context.selection;
  params.distance = servo::parseDistanceKind(request.distance);
  params.filter.objects = request.objects;
  params.filter.names = request.names;
  params.filter.part = request.part;
  params.keep_diagnostics = false;  // the nodes report scores only; flow fields and images are costly
  params.mlp = nullptr;
  if (params.distance == servo::DistanceKind::Learned) {
    const std::filesystem::path file =
        request.weights.empty() ? shippedWeightFile() : std::filesystem::path(request.weights);
    if (!mlp_ || file != weights_file_) {
      mlp_.reset();
      std::error_code ec;
      if (!std::filesystem::is_regular_file(file, ec))
        throw std::invalid_argument("weight file '" + file.string() + "' not found" +
                                    (request.weights.empty() ? " (the shipped weights of the learned distance; "
                                                               "set the port 'weights' to use another file)"
                                                             : ""));
      try {
        servo::Mlp mlp = servo::Mlp::load(file);
        servo::checkLearnedNetwork(mlp);
        mlp_.emplace(std::move(mlp));
      } catch (const std::exception& e) {
        throw std::invalid_argument("weight file '" + file.string() + "': " + e.what());
      }
      weights_file_ = file;
    }
    params.mlp = &*mlp_;
  }
  if (context.pool.empty()) throw std::invalid_argument("the task context's demonstration pool is empty");
  servo::filterCandidates(context.pool, params.filter);
  params_ = std::move(params);
}

servo::Ranking PoolRanker::rank(TaskContext& context, const servo::Observation& live, std::uint64_t draw) const {
  if (!context.flow) throw std::invalid_argument("the task context has no optical flow");
  servo::SelectionParams params = params_;
  params.random_seed = context.seed;
  params.random_draw = draw;
  return servo::rankDemonstrations(live, context.pool, *context.flow, params);
}

JsonObject rankingJson(const servo::Ranking& ranking, const servo::DemoSet& pool, servo::DistanceKind distance,
                       const std::string& part) {
  std::string candidates = "[";
  for (std::size_t k = 0; k < ranking.candidates.size(); ++k) {
    const servo::CandidateScore& c = ranking.candidates[k];
    JsonObject o;
    o.add("name", c.name).add("object", pool[c.index].demo.target_object).add("score", c.score);
    if (!c.note.empty()) o.add("note", c.note);
    if (c.left_out) o.add("left_out", true);
    candidates += (k ? "," : "") + o.str();
  }
  candidates += "]";
  JsonObject json;
  json.add("distance", servo::toString(distance)).add("part", part).addRaw("candidates", candidates);
  if (ranking.best) json.add("best", ranking.candidates[*ranking.best].name);
  else json.addRaw("best", "null");
  return json;
}

std::string rankingSummary(const servo::Ranking& ranking, servo::DistanceKind distance) {
  const std::vector<std::size_t> order = ranking.order();
  if (!ranking.best || order.empty()) return "no candidate";
  const servo::CandidateScore& best = ranking.candidates[order[0]];
  std::string out = best.name + " (" + servo::toString(distance) + " " + formatShort(best.score);
  if (order.size() > 1) {
    const servo::CandidateScore& next = ranking.candidates[order[1]];
    out += "; next " + next.name + " " + formatShort(next.score);
  }
  return out + ")";
}

}  // namespace servotree::nodes
