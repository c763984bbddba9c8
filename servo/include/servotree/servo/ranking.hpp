// Demo selection: scores the candidate demonstrations (all, or those a CandidateFilter keeps)
// against the live view with one of the paper's distances and picks the lowest, keeping
// per-candidate diagnostics (flow, fit, inliers, reprojection image) for reports.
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

enum class DistanceKind { PointQuality, ColourQuality, Reprojection, Random, Learned, Robust };
// "point_quality", "colour_quality" (or "color_quality"), "reprojection", "random", "learned",
// "robust" (D_RB, robustDistance: colour-mapped reprojection, texture and shape).
DistanceKind parseDistanceKind(const std::string& name);  // throws std::invalid_argument
const char* toString(DistanceKind kind);

// The learned distance's inputs, in this order: D_PQ (m), D_CQ, D_RP. An infinite D_PQ / D_CQ
// (no fit) enters as its largest possible value: 0.005 m (the outlier limit) and 441.7.
inline constexpr const char* kLearnedInputNames[3] = {"point_quality_m", "colour_quality", "reprojection"};
Eigen::Vector3d learnedInputs(const DistanceValue& point_quality, const DistanceValue& colour_quality,
                              const DistanceValue& reprojection, double outlier_m = 0.005);

// Throws std::invalid_argument unless the network's input names (from its weight file, see
// Mlp::inputNames) are exactly kLearnedInputNames in that order: a network trained on the same
// numbers in another order would load fine and silently rank nonsense. The message lists both.
void checkLearnedNetwork(const Mlp& mlp);

// Which demos are candidates. Every non-empty field restricts; a demo must pass all of them.
struct CandidateFilter {
  std::vector<std::string> objects;  // Demonstration::target_object is one of these
  std::vector<std::string> names;    // Demonstration::name is one of these
  // The demo has a frame of this part (DemoFrame::part, e.g. "grasp", "insert"), and the part's
  // first frame is what is compared against the live view. Empty: every demo, its frame 0.
  std::string part;

  bool empty() const { return objects.empty() && names.empty() && part.empty(); }
};

// The demo-set indices the filter keeps, in set order. Throws std::invalid_argument when a
// filter value matches no demo of the set (an unknown object, name or part) or the combination
// keeps none (or the set is empty); the message lists what was asked and what the set holds
// (its objects and parts, and its demo names when names were asked for).
std::vector<std::size_t> filterCandidates(const DemoSet& demos, const CandidateFilter& filter);

struct SelectionParams {
  DistanceKind distance = DistanceKind::Reprojection;
  CandidateFilter filter;             // which demos are ranked, and which frame of them
  MatchParams match;                  // flow consistency, correspondences, RANSAC (as servoing)
  double outlier_m = 0.005;           // D_PQ / D_CQ outlier distance
  // The random distance: each candidate's score is a hash of (random_seed, random_draw, its index
  // in the demo set), uniform in [0, 1), so the pick is uniform over the candidates and the same
  // (seed, draw) always picks the same demo. A caller that selects repeatedly must advance the
  // draw, or it picks the same demo every time: a tree node passes its tree's seed and the number
  // of selections made so far in the episode.
  std::uint64_t random_seed = 0;
  std::uint64_t random_draw = 0;
  const Mlp* mlp = nullptr;           // the learned distance's network (see checkLearnedNetwork)
  RobustDistanceParams robust;        // the robust distance's weights and tests
  bool keep_diagnostics = true;       // keep flow, match and reprojection image per candidate

  // When every candidate's flow is lost (MatchParams::locate_when_lost: no demo shows its object
  // near where the live view does), all are compared again after locating their objects, as the
  // servo then follows them: without it, a scene where every demo of a block lay centimetres
  // off scored them all worse than the demos of a block no longer on the table (shape sorting,
  // development scenes). When some are not lost, the plain pass stands: it prefers demos that
  // need the least motion, and costs no template search.
  SelectionParams() {
    match.ransac.dof = FitDof::XyzYaw;
    match.locate_when_lost = true;
  }
};

struct CandidateScore {
  std::size_t index = 0;      // in the demo set
  std::size_t frame = 0;      // the demo frame compared: 0, or the first frame of the filter's part
  std::string name;
  double score = 0.0;         // the chosen distance; +inf when it cannot be computed
  std::string note;           // why the score is infinite
  // Every distance computed for this candidate (those the chosen one needs, all three for
  // the learned one); unset ones are infinite with an empty note.
  DistanceValue point_quality, colour_quality, reprojection;
  std::optional<RobustDistance> robust;  // the robust distance's parts, when it was computed
  std::optional<FrameMatch> match;   // diagnostics, when kept
  cv::Mat reprojection_image;        // live warped into the demo view, when kept
  // Scored but not to be chosen (Ranking::leaveOut): a demo that already failed in this step.
  bool left_out = false;
};

struct Ranking {
  // Only the demos params.filter keeps (never empty), in demo-set order; CandidateScore::index
  // maps a candidate back to the set.
  std::vector<CandidateScore> candidates;
  // Position in `candidates` (not the demo-set index) of the lowest finite score among those
  // not left out, ties to the first; none if all are infinite or left out.
  std::optional<std::size_t> best;
  // Positions in `candidates` by ascending score (infinite last, ties by set order); the left
  // out ones after all the others.
  std::vector<std::size_t> order() const;
  // Marks the candidates named in `names` as left out and chooses `best` among the rest, as long
  // as the best of the rest scores at most `within_ratio` times the best score of all (left-out
  // ones included): a demo that failed gives way to another that fits nearly as well, not to one
  // that fits far worse (with few demos per object the next one is often another object's).
  // Otherwise nothing is left out and `best` is the best of all. Returns whether the candidates
  // were left out. The scores stay as ranked, so a trace shows what the left-out demo would have
  // scored. Names that are not candidates are ignored.
  bool leaveOut(const std::vector<std::string>& names, double within_ratio);
  // Sets `best` from the scores and the left-out marks.
  void chooseBest();
};

// Scores the candidates of `demos` (filterCandidates(demos, params.filter)) against `live`.
// Throws std::invalid_argument for a filter that keeps nothing or names something the set lacks,
// for the learned distance without a network or with one whose inputs differ from
// kLearnedInputNames, or when the live view does not fit a demo; DemoFormatError when a part's
// frame read from the folder on demand is malformed. Not thread-safe for one DemoSet (see DemoSet::target).
Ranking rankDemonstrations(const Observation& live, const DemoSet& demos, OpticalFlow& flow,
                           const SelectionParams& params = {});

}  // namespace servotree::servo
