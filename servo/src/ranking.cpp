#include "servotree/servo/ranking.hpp"

#include <algorithm>
#include <numeric>
#include <random>
#include <limits>
#include <stdexcept>

#include "servotree/servo/flow_image.hpp"

namespace servotree::servo {

DistanceKind parseDistanceKind(const std::string& name) {
  if (name == "point_quality") return DistanceKind::PointQuality;
  if (name == "colour_quality" || name == "color_quality") return DistanceKind::ColourQuality;
  if (name == "reprojection") return DistanceKind::Reprojection;
  if (name == "random") return DistanceKind::Random;
  if (name == "learned") return DistanceKind::Learned;
  throw std::invalid_argument("unknown selection distance '" + name +
                              "' (known: point_quality, colour_quality, reprojection, random, learned)");
}

const char* toString(DistanceKind kind) {
  switch (kind) {
    case DistanceKind::PointQuality: return "point_quality";
    case DistanceKind::ColourQuality: return "colour_quality";
    case DistanceKind::Reprojection: return "reprojection";
    case DistanceKind::Random: return "random";
    case DistanceKind::Learned: return "learned";
  }
  return "unknown";
}

Eigen::Vector3d learnedInputs(const DistanceValue& pq, const DistanceValue& cq, const DistanceValue& rp, double outlier_m) {
  constexpr double kMaxColour = 441.67295593006372;  // |(255, 255, 255)|
  return {pq.finite() ? pq.value : outlier_m, cq.finite() ? cq.value : kMaxColour, rp.finite() ? rp.value : kMaxColour};
}

std::vector<std::size_t> Ranking::order() const {
  std::vector<std::size_t> idx(candidates.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return candidates[a].score < candidates[b].score; });
  return idx;
}

Ranking rankDemonstrations(const Observation& live, const DemoSet& demos, OpticalFlow& flow, const SelectionParams& params) {
  if (params.distance == DistanceKind::Learned) {
    if (!params.mlp) throw std::invalid_argument("rankDemonstrations: the learned distance needs a network (SelectionParams::mlp)");
    if (params.mlp->inputCount() != 3)
      throw std::invalid_argument("rankDemonstrations: the learned distance's network must take 3 inputs, this one takes " +
                                  std::to_string(params.mlp->inputCount()));
  }
  Ranking ranking;
  std::mt19937_64 rng(params.random_seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const bool needs_fit = params.distance == DistanceKind::PointQuality || params.distance == DistanceKind::ColourQuality ||
                         params.distance == DistanceKind::Learned;
  const bool needs_reprojection = params.distance == DistanceKind::Reprojection || params.distance == DistanceKind::Learned;

  const cv::Mat live_gray = params.distance == DistanceKind::Random ? cv::Mat() : flowInputGray(live.rgb);
  for (std::size_t i = 0; i < demos.size(); ++i) {
    const DemoSetEntry& entry = demos[i];
    CandidateScore c;
    c.index = i;
    c.name = entry.demo.name;
    if (params.distance == DistanceKind::Random) {
      c.score = uniform(rng);  // nothing else to compute: the baseline ignores the images
      ranking.candidates.push_back(std::move(c));
      continue;
    }
    const DemoKeyframe target = DemoKeyframe::fromDemo(entry.demo, 0, entry.first_gray);
    FrameMatch match;
    if (needs_fit) {
      match = matchFrame(target, live, flow, params.match);
    } else {
      match.flow = demoToLiveFlow(target.gray, target.mask, live_gray, flow, params.match);
    }
    if (needs_fit) {
      c.point_quality = pointQualityDistance(match, params.outlier_m);
      c.colour_quality = colourQualityDistance(match, params.outlier_m);
    }
    if (needs_reprojection)
      c.reprojection = reprojectionDistance(target, live, match.flow, params.keep_diagnostics ? &c.reprojection_image : nullptr);
    switch (params.distance) {
      case DistanceKind::PointQuality:
        c.score = c.point_quality.value;
        c.note = c.point_quality.note;
        break;
      case DistanceKind::ColourQuality:
        c.score = c.colour_quality.value;
        c.note = c.colour_quality.note;
        break;
      case DistanceKind::Reprojection:
        c.score = c.reprojection.value;
        c.note = c.reprojection.note;
        break;
      case DistanceKind::Learned: {
        const Eigen::Vector3d x = learnedInputs(c.point_quality, c.colour_quality, c.reprojection, params.outlier_m);
        c.score = 1.0 - params.mlp->predict(Eigen::VectorXd(x));
        break;
      }
      case DistanceKind::Random: break;
    }
    if (params.keep_diagnostics) c.match = std::move(match);
    ranking.candidates.push_back(std::move(c));
  }
  for (const CandidateScore& c : ranking.candidates)
    if (c.score < std::numeric_limits<double>::infinity() &&
        (!ranking.best || c.score < ranking.candidates[*ranking.best].score))
      ranking.best = c.index;
  return ranking;
}

}  // namespace servotree::servo
