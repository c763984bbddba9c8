#include "servotree/servo/ranking.hpp"

#include <algorithm>
#include <cstdint>
#include <iterator>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "servotree/servo/colour_balance.hpp"
#include "servotree/servo/flow_image.hpp"
#include "servotree/servo/stage_clock.hpp"
#include "servotree/util/seed_mix.hpp"

namespace servotree::servo {

DistanceKind parseDistanceKind(const std::string& name) {
  if (name == "point_quality") return DistanceKind::PointQuality;
  if (name == "colour_quality" || name == "color_quality") return DistanceKind::ColourQuality;
  if (name == "reprojection") return DistanceKind::Reprojection;
  if (name == "random") return DistanceKind::Random;
  if (name == "learned") return DistanceKind::Learned;
  if (name == "robust") return DistanceKind::Robust;
  throw std::invalid_argument("unknown selection distance '" + name +
                              "' (known: point_quality, colour_quality, reprojection, random, learned, robust)");
}

const char* toString(DistanceKind kind) {
  switch (kind) {
    case DistanceKind::PointQuality: return "point_quality";
    case DistanceKind::ColourQuality: return "colour_quality";
    case DistanceKind::Reprojection: return "reprojection";
    case DistanceKind::Random: return "random";
    case DistanceKind::Learned: return "learned";
    case DistanceKind::Robust: return "robust";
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
  std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) {
    if (candidates[a].left_out != candidates[b].left_out) return candidates[b].left_out;
    return candidates[a].score < candidates[b].score;
  });
  return idx;
}

bool Ranking::leaveOut(const std::vector<std::string>& names, double within_ratio) {
  chooseBest();
  if (!best) return false;
  const double best_of_all = candidates[*best].score;
  bool any = false;
  for (CandidateScore& c : candidates)
    if (std::find(names.begin(), names.end(), c.name) != names.end()) any = c.left_out = true;
  if (!any) return false;
  chooseBest();
  if (best && candidates[*best].score <= within_ratio * best_of_all) return true;
  for (CandidateScore& c : candidates) c.left_out = false;
  chooseBest();
  return false;
}

void Ranking::chooseBest() {
  best.reset();
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    const double score = candidates[k].score;
    if (!candidates[k].left_out && score < std::numeric_limits<double>::infinity() &&
        (!best || score < candidates[*best].score))
      best = k;
  }
}

namespace {

std::string join(const std::vector<std::string>& items, std::size_t max_items = 20) {
  std::string out = "[";
  for (std::size_t i = 0; i < items.size() && i < max_items; ++i) out += (i ? ", " : "") + items[i];
  if (items.size() > max_items) out += ", ... " + std::to_string(items.size() - max_items) + " more";
  return out + "]";
}

bool contains(const std::vector<std::string>& items, const std::string& value) {
  return std::find(items.begin(), items.end(), value) != items.end();
}

// What was asked and what the set holds, so a misconfigured tree can be fixed from the message.
std::string describe(const CandidateFilter& filter, const DemoSet& demos) {
  std::vector<std::string> asked;
  if (!filter.objects.empty()) asked.push_back("objects " + join(filter.objects));
  if (!filter.names.empty()) asked.push_back("names " + join(filter.names));
  if (!filter.part.empty()) asked.push_back("part '" + filter.part + "'");
  std::string out = "asked for ";
  for (std::size_t i = 0; i < asked.size(); ++i) out += (i ? ", " : "") + asked[i];
  if (asked.empty()) out += "any demo";
  out += "; the set holds " + std::to_string(demos.size()) + " demos with objects " + join(demos.objects()) +
         " and parts " + join(demos.parts());
  if (!filter.names.empty()) {
    std::vector<std::string> names;
    for (const DemoSetEntry& e : demos.entries()) names.push_back(e.demo.name);
    out += ", named " + join(names);
  }
  return out;
}

// splitmix64's finaliser: a cheap, well-mixed, platform-independent hash step, so a (seed, draw)
// pair picks the same demo with every compiler and standard library.
std::uint64_t mix(std::uint64_t x) { return util::splitMixNext(x); }

// Hashing the demo-set index (not the candidate's position) keeps a demo's score independent of
// which other demos the filter drops.
double randomScore(std::uint64_t seed, std::uint64_t draw, std::size_t index) {
  const std::uint64_t h = mix(mix(mix(seed) ^ draw) ^ static_cast<std::uint64_t>(index));
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

// The robust distance found the demo's object on something of another shape, or on the bare
// table (same-coloured blocks, a recoloured block the colour search cannot find): the flow is
// started again from the live object whose footprint matches the demo's best, and that match
// stands when it scores better.
void relocateByShape(const DemoKeyframe& target, const Observation& live, OpticalFlow& flow, const MatchParams& params,
                     const RobustDistanceParams& robust, const std::vector<LiveObject>& live_objects, RobustDistance& scored,
                     FrameMatch& match) {
  if (robust.relocate_below_similarity <= 0.0 || !scored.footprint_similarity ||
      *scored.footprint_similarity >= robust.relocate_below_similarity)
    return;
  const std::optional<Footprint> demo_footprint = demoFootprint(target, robust.footprint);
  if (!demo_footprint) return;
  const std::optional<ShapeLocation> where =
      locateByShape(target, *demo_footprint, live_objects, live, robust.relocate_min_similarity, robust.footprint);
  // Only an object clearly more like the demo's than where the fit landed is worth a new flow.
  if (!where || where->match.similarity() < *scored.footprint_similarity + robust.relocate_min_gain) return;
  FrameMatch moved = matchFrameFrom(target, live, flow, where->location, params);
  RobustDistance rescored = robustDistance(target, live, moved, robust, &live_objects);
  if (!(rescored.value.value < scored.value.value)) return;
  rescored.relocated = true;
  scored = std::move(rescored);
  match = std::move(moved);
}

}  // namespace

void checkLearnedNetwork(const Mlp& mlp) {
  const std::vector<std::string>& names = mlp.inputNames();
  const std::vector<std::string> expected(std::begin(kLearnedInputNames), std::end(kLearnedInputNames));
  if (names == expected) return;
  throw std::invalid_argument("learned selection distance: the network takes " + std::to_string(names.size()) +
                              " inputs named " + join(names) + " but selection feeds " + join(expected) +
                              ", in this order; train it on a CSV whose columns are these names");
}

std::vector<std::size_t> filterCandidates(const DemoSet& demos, const CandidateFilter& filter) {
  if (demos.empty()) throw std::invalid_argument("demo selection: the demo set is empty");
  std::vector<std::string> unknown;
  const std::vector<std::string> objects = demos.objects();
  for (const std::string& o : filter.objects)
    if (!contains(objects, o)) unknown.push_back("object '" + o + "'");
  for (const std::string& n : filter.names)
    if (!demos.find(n)) unknown.push_back("name '" + n + "'");
  if (!filter.part.empty() && !contains(demos.parts(), filter.part)) unknown.push_back("part '" + filter.part + "'");
  if (!unknown.empty()) {
    std::string what;
    for (std::size_t i = 0; i < unknown.size(); ++i) what += (i ? ", " : "") + unknown[i];
    throw std::invalid_argument("demo selection: no demo has " + what + " (" + describe(filter, demos) + ")");
  }
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < demos.size(); ++i) {
    const Demonstration& d = demos[i].demo;
    if (!filter.objects.empty() && !contains(filter.objects, d.target_object)) continue;
    if (!filter.names.empty() && !contains(filter.names, d.name)) continue;
    if (!filter.part.empty() && !demos.partStart(i, filter.part)) continue;
    kept.push_back(i);
  }
  if (kept.empty())
    throw std::invalid_argument("demo selection: no demo passes the whole filter (" + describe(filter, demos) + ")");
  return kept;
}

Ranking rankDemonstrations(const Observation& live, const DemoSet& demos, OpticalFlow& flow, const SelectionParams& params) {
  const ScopedStage timed(Stage::kRanking);
  if (params.distance == DistanceKind::Learned) {
    if (!params.mlp) throw std::invalid_argument("rankDemonstrations: the learned distance needs a network (SelectionParams::mlp)");
    checkLearnedNetwork(*params.mlp);
  }
  const std::vector<std::size_t> kept = filterCandidates(demos, params.filter);
  const bool needs_fit = params.distance == DistanceKind::PointQuality || params.distance == DistanceKind::ColourQuality ||
                         params.distance == DistanceKind::Learned || params.distance == DistanceKind::Robust;
  const bool needs_reprojection = params.distance == DistanceKind::Reprojection || params.distance == DistanceKind::Learned;

  const cv::Mat live_gray = params.distance == DistanceKind::Random ? cv::Mat() : flowInputGray(live.rgb);
  // The robust distance's footprint term compares each demo's object with the objects on the
  // live table: segmented once for all candidates.
  const std::vector<LiveObject> live_objects =
      params.distance == DistanceKind::Robust ? liveObjects(live, params.robust.footprint) : std::vector<LiveObject>();
  // One pass over the candidates with these match parameters; `all_lost` says whether every
  // candidate's flow was lost (followedColourError above lost_colour_error, or the check dropped).
  const auto rankWith = [&](const MatchParams& match_params, bool& all_lost) {
    all_lost = true;
    // Each candidate's view is balanced once, below; the fit takes it as it is.
    MatchParams fit_params = match_params;
    fit_params.balance_colours = false;
    Ranking ranking;
    for (const std::size_t i : kept) {
      const DemoSetEntry& entry = demos[i];
      CandidateScore c;
      c.index = i;
      c.frame = params.filter.part.empty() ? 0 : *demos.partStart(i, params.filter.part);
      c.name = entry.demo.name;
      if (params.distance == DistanceKind::Random) {
        c.score = randomScore(params.random_seed, params.random_draw, i);  // the baseline ignores the images
        ranking.candidates.push_back(std::move(c));
        continue;
      }
      const DemoKeyframe target = demos.target(i, c.frame);
      // Balanced to each candidate's own view: every demo was recorded in its own light.
      const bool balance = match_params.balance_colours && !target.view.rgb.empty();
      const Observation seen = balance ? balancedTo(live, target.view.rgb) : live;
      FrameMatch match;
      if (needs_fit) {
        match = matchFrame(target, seen, flow, fit_params);
      } else {
        const cv::Mat seen_gray = balance ? flowInputGray(seen.rgb) : live_gray;
        const DemoLiveFlow f = demoToLiveFlow(target, target.gray, seen.rgb, seen_gray, flow, match_params);
        match.flow = f.flow;
        match.flow_valid = f.valid;
        match.consistency_dropped = f.consistency_dropped;
        match.followed_colour_error = f.followed_colour_error;
        match.followed_lost = f.followed_lost;
      }
      // Lost, or worth a look elsewhere: as for the servo (demoToLiveFlow), raw colours that
      // disagree count too, since the flow onto the bare table where a demo's block lay passes
      // the invariant test. Without it, a demo of a block already in the box won the plain pass
      // on the nominal development scenes where the located pass picked a block on the table.
      const FollowedVerdict verdict =
          followedVerdict(target, seen.rgb, match.flow, match.flow_valid, match.consistency_dropped, match_params);
      all_lost = all_lost && (verdict.lost || verdict.raw_colour_error > match_params.lost_colour_error);
      if (needs_fit) {
        c.point_quality = pointQualityDistance(match, params.outlier_m);
        c.colour_quality = colourQualityDistance(match, params.outlier_m);
      }
      if (needs_reprojection)
        c.reprojection = reprojectionDistance(target, seen, match.flow, params.keep_diagnostics ? &c.reprojection_image : nullptr);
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
        case DistanceKind::Robust:
          c.robust = robustDistance(target, seen, match, params.robust, &live_objects);
          relocateByShape(target, seen, flow, fit_params, params.robust, live_objects, *c.robust, match);
          c.score = c.robust->value.value;
          c.note = c.robust->value.finite() ? c.robust->summary() : c.robust->value.note;
          break;
        case DistanceKind::Random: break;
      }
      if (params.keep_diagnostics) c.match = std::move(match);
      ranking.candidates.push_back(std::move(c));
    }
    return ranking;
  };
  // Candidates are compared as their flow finds them; only when every one is lost (no demo
  // shows its block near where the live view does) are they compared again after locating
  // their objects (locate_when_lost), which costs a template search per candidate.
  MatchParams plain = params.match;
  plain.locate_when_lost = false;
  bool all_lost = false;
  Ranking ranking = rankWith(plain, all_lost);
  if (all_lost && params.match.locate_when_lost && params.distance != DistanceKind::Random)
    ranking = rankWith(params.match, all_lost);
  ranking.chooseBest();
  return ranking;
}

}  // namespace servotree::servo
