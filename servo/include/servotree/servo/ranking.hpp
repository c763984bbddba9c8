// Demo selection: scores every demonstration's first frame against the live view with one of
// the paper's distances and picks the lowest, keeping per-candidate diagnostics (flow, fit,
// inliers, reprojection image) for reports.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "servotree/servo/demo_set.hpp"
#include "servotree/servo/flow.hpp"
#include "servotree/servo/frame_match.hpp"
#include "servotree/servo/mlp.hpp"
#include "servotree/servo/observation.hpp"
#include "servotree/servo/selection_distances.hpp"

namespace servotree::servo {

enum class DistanceKind { PointQuality, ColourQuality, Reprojection, Random, Learned };
// "point_quality", "colour_quality" (or "color_quality"), "reprojection", "random", "learned".
DistanceKind parseDistanceKind(const std::string& name);  // throws std::invalid_argument
const char* toString(DistanceKind kind);

// The learned distance's inputs, in this order: D_PQ (m), D_CQ, D_RP. An infinite D_PQ / D_CQ
// (no fit) enters as its largest possible value: 0.005 m (the outlier limit) and 441.7.
inline constexpr const char* kLearnedInputNames[3] = {"point_quality_m", "colour_quality", "reprojection"};
Eigen::Vector3d learnedInputs(const DistanceValue& point_quality, const DistanceValue& colour_quality,
                              const DistanceValue& reprojection, double outlier_m = 0.005);

struct SelectionParams {
  DistanceKind distance = DistanceKind::Reprojection;
  MatchParams match;                  // flow consistency, correspondences, RANSAC (as servoing)
  double outlier_m = 0.005;           // D_PQ / D_CQ outlier distance
  std::uint64_t random_seed = 0;      // the random distance's draw
  const Mlp* mlp = nullptr;           // the learned distance's network (3 inputs, see above)
  bool keep_diagnostics = true;       // keep flow, match and reprojection image per candidate

  SelectionParams() { match.ransac.dof = FitDof::XyzYaw; }
};

struct CandidateScore {
  std::size_t index = 0;      // in the demo set
  std::string name;
  double score = 0.0;         // the chosen distance; +inf when it cannot be computed
  std::string note;           // why the score is infinite
  // Every distance computed for this candidate (those the chosen one needs, all three for
  // the learned one); unset ones are infinite with an empty note.
  DistanceValue point_quality, colour_quality, reprojection;
  std::optional<FrameMatch> match;   // diagnostics, when kept
  cv::Mat reprojection_image;        // live warped into the demo view, when kept
};

struct Ranking {
  std::vector<CandidateScore> candidates;  // in demo-set order
  std::optional<std::size_t> best;         // index of the lowest finite score; none if all infinite
  // Candidate indices by ascending score (infinite last, ties by set order).
  std::vector<std::size_t> order() const;
};

// Scores every demo of `demos` (its first frame) against `live`. Throws std::invalid_argument for
// the learned distance without a 3-input network, or when the live view does not fit a demo.
Ranking rankDemonstrations(const Observation& live, const DemoSet& demos, OpticalFlow& flow,
                           const SelectionParams& params = {});

}  // namespace servotree::servo
