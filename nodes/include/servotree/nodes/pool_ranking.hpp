// What SelectDemo and AnyDemoMatches share: their selection ports (distance, weights, objects,
// part, demos), checking them against the pool before anything moves, the learned network
// loaded once per node, and ranking the pool against one live observation
// (servo::rankDemonstrations with the context's SelectionParams), with the scores as JSON for a
// StepEvent.
#pragma once

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "servotree/bt/ports.hpp"
#include "servotree/nodes/task_context.hpp"
#include "servotree/nodes/task_node.hpp"
#include "servotree/servo/mlp.hpp"
#include "servotree/servo/ranking.hpp"

namespace servotree::nodes {

/// The ports both selection nodes read, as written in the tree.
struct RankingRequest {
  std::string distance = "reprojection";
  std::string weights;                // MLP weight file, for distance "learned"; empty: shippedWeightFile()
  std::vector<std::string> objects;   // empty: every object
  std::string part = "grasp";         // compared frame: the part's first frame
  std::vector<std::string> names;     // empty: every demo
};

/// The learned distance's trained weights as the repository ships them (weights/selector.mlp;
/// weights/README.md says how they were made).
std::filesystem::path shippedWeightFile();

/// distance, weights, objects, part, demos (the rest of a node's ports are its own).
bt::PortsList rankingPorts();

/// One node's ranking state: the parsed distance and the learned network, loaded from its file
/// on first use and kept while the file name stays the same.
class PoolRanker {
 public:
  /// Checks `request` against `context` (the distance name, the weight file and its inputs, a
  /// non-empty pool, the filter keeps some demo). Throws std::invalid_argument saying what is
  /// wrong; the node puts its describe() in front.
  void prepare(const TaskContext& context, const RankingRequest& request);

  /// Ranks the candidates prepare() accepted against `live`; `draw` is the random distance's
  /// draw index. Throws std::invalid_argument when the live view does not fit a demo, and
  /// servo::DemoFormatError for a malformed frame read from disk.
  servo::Ranking rank(TaskContext& context, const servo::Observation& live, std::uint64_t draw) const;

  servo::DistanceKind distance() const { return params_.distance; }
  const std::string& part() const { return params_.filter.part; }

 private:
  servo::SelectionParams params_;
  std::filesystem::path weights_file_;
  std::optional<servo::Mlp> mlp_;
};

/// The ranking as JSON fields: distance, part, candidates [{name, object, score, note}] in pool
/// order, best (name or null).
JsonObject rankingJson(const servo::Ranking& ranking, const servo::DemoSet& pool, servo::DistanceKind distance,
                       const std::string& part);

/// "square_3 (reprojection 21.4; next circle_1 58.0)"; the best candidate and the runner-up.
std::string rankingSummary(const servo::Ranking& ranking, servo::DistanceKind distance);

/// A task node that ranks the pool (SelectDemo, AnyDemoMatches): its ranking ports read,
/// checked and prepared in one place.
template <typename Base>
class RankingNode : public TaskNode<Base> {
 public:
  using TaskNode<Base>::TaskNode;

 protected:
  /// Reads the ranking ports (rankingPorts) and `max_score`, prepares ranker_ for them and
  /// returns max_score; invalid configuration throws naming the node.
  double prepareRanking() {
    RankingRequest request;
    request.distance = this->template input<std::string>("distance");
    request.weights = this->template input<std::string>("weights");
    request.objects = splitList(this->template input<std::string>("objects"));
    request.part = this->template input<std::string>("part");
    request.names = splitList(this->template input<std::string>("demos"));
    const double max_score = this->template input<double>("max_score");
    if (std::isnan(max_score)) this->invalid("max_score is not a number");
    try {
      ranker_.prepare(this->context(), request);
    } catch (const std::exception& e) {
      this->invalid(e.what());
    }
    return max_score;
  }

  PoolRanker ranker_;
};

}  // namespace servotree::nodes
