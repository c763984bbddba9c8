// The robustness variations: how each one changes a scene for a seed (variations.hpp), and how
// the scene file's "variations" object and --vary are read.
#include "servotree/sim/variations.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "scene_reader.hpp"
#include "servotree/robot/pose.hpp"
#include "servotree/sim/camera.hpp"
#include "servotree/sim/placement.hpp"
#include "servotree/sim/rng.hpp"
#include "servotree/util/seed_mix.hpp"

namespace servotree::sim {
namespace {

struct Kind {
  const char* name;
  bool has_strength;
  bool appearance;
  bool takes_block;  // the optional "block" field
};

// In the order they are applied: the unseen block changes a footprint before props are placed
// around the blocks.
const Kind kKinds[] = {
    {"same_colour", false, true, true}, {"recolour", true, true, false},     {"texture", true, true, false},
    {"light", true, true, false},       {"unseen_block", false, false, true}, {"distractors", true, false, false},
    {"occluder", true, false, true},    {"depth_noise", false, true, false},  {"rgb_noise", true, true, false},
    {"blur", true, true, false},        {"mounting", true, true, false},
};

const Kind* findKind(const std::string& name) {
  for (const Kind& k : kKinds)
    if (name == k.name) return &k;
  return nullptr;
}

// Each variation draws from its own stream of the episode seed (FNV-1a of its name mixed in),
// so turning one on does not change what another draws, nor the block layout.
Rng variationRng(std::uint64_t seed, const std::string& name) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : name) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return Rng(util::spreadSeed(seed) ^ h);
}

[[noreturn]] void fail(const SceneSpec& s, const std::string& name, const std::string& what) {
  throw SceneError(s.source + ": variations." + name + ": " + what);
}

// --- colours ---------------------------------------------------------------------------

Eigen::Vector3d rgbToHsv(const Eigen::Vector3d& c) {
  const double mx = c.maxCoeff(), mn = c.minCoeff(), d = mx - mn;
  double h = 0;
  if (d > 1e-12) {
    if (mx == c.x()) h = std::fmod((c.y() - c.z()) / d, 6.0);
    else if (mx == c.y()) h = (c.z() - c.x()) / d + 2;
    else h = (c.x() - c.y()) / d + 4;
    h /= 6;
    if (h < 0) h += 1;
  }
  return {h, mx > 0 ? d / mx : 0, mx};
}

Eigen::Vector3d hsvToRgb(const Eigen::Vector3d& hsv) {
  const double h = (hsv.x() - std::floor(hsv.x())) * 6, s = hsv.y(), v = hsv.z();
  const int i = static_cast<int>(std::floor(h)) % 6;
  const double f = h - std::floor(h), p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  switch (i) {
    case 0: return {v, t, p};
    case 1: return {q, v, p};
    case 2: return {p, v, t};
    case 3: return {p, q, v};
    case 4: return {t, p, v};
    default: return {v, p, q};
  }
}

int targetBlock(const SceneSpec& s, const VariationSpec& v, Rng& rng) {
  return v.block.empty() ? static_cast<int>(rng.index(s.blocks.size())) : s.blockIndex(v.block);
}

// All blocks take the colour of one of them (its texture stays): which block is drawn.
void sameColour(SceneSpec& s, const VariationSpec& v, Rng& rng) {
  const Eigen::Vector3d colour = s.blocks[targetBlock(s, v, rng)].material.color;
  for (BlockSpec& b : s.blocks) b.material.color = colour;
}

// Each block's hue turns by strength x 180 degrees (x 0.85-1.15, drawn), the way drawn per
// block; saturation and value stay, so a strength of 1 gives the opposite hues.
void recolour(SceneSpec& s, const VariationSpec& v, Rng& rng) {
  for (BlockSpec& b : s.blocks) {
    const double turn = 0.5 * v.strength * rng.uniform(0.85, 1.15) * (rng.bernoulli(0.5) ? 1 : -1);
    Eigen::Vector3d hsv = rgbToHsv(b.material.color);
    hsv.x() += turn;
    b.material.color = hsvToRgb(hsv);
  }
}

// A table and a background never seen in the demonstrations: a drawn texture (checker or noise,
// 1-6 cm, its own colour) and background colour, blended with the nominal ones by strength.
void texture(SceneSpec& s, const VariationSpec& v, Rng& rng) {
  Material& m = s.table.material;
  const Eigen::Vector3d table = hsvToRgb({rng.uniform(), rng.uniform(0.25, 0.6), rng.uniform(0.45, 0.8)});
  m.texture = rng.bernoulli(0.5) ? TextureKind::kChecker : TextureKind::kNoise;
  m.texture_scale_m = rng.uniform(0.01, 0.06);
  m.texture_contrast = (1 - v.strength) * m.texture_contrast + v.strength * rng.uniform(0.25, 0.45);
  m.color = (1 - v.strength) * m.color + v.strength * table;
  const Eigen::Vector3d background = hsvToRgb({rng.uniform(), rng.uniform(0.2, 0.7), rng.uniform(0.3, 0.9)});
  s.background = (1 - v.strength) * s.background + v.strength * background;
}

// Every light turned by strength x 60 degrees about a drawn horizontal axis, its intensity
// scaled by 1 +- strength x 0.3-0.6 and tinted towards a drawn hue (saturation 0.6 x strength).
void light(SceneSpec& s, const VariationSpec& v, Rng& rng) {
  const double azimuth = rng.uniform(0, 2 * M_PI);
  const Eigen::Vector3d axis(std::cos(azimuth), std::sin(azimuth), 0);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(v.strength * M_PI / 3, axis).toRotationMatrix();
  const double scale = 1 + v.strength * rng.uniform(0.3, 0.6) * (rng.bernoulli(0.5) ? 1 : -1);
  const Eigen::Vector3d tint = hsvToRgb({rng.uniform(), 0.6 * v.strength, 1.0});
  for (LightSpec& l : s.lights) {
    l.direction = R * l.direction;
    l.intensity *= scale;
    l.color = l.color.cwiseProduct(tint);
  }
}

// One block (drawn, or "block") becomes a hexagonal prism the demonstrations never showed, as
// wide as still passes its hole with the spare the block itself had.
void unseenBlock(SceneSpec& s, const VariationSpec& v, Rng& rng) {
  BlockSpec& b = s.blocks[targetBlock(s, v, rng)];
  const HoleSpec& hole = s.box.holes[s.holeIndex(b.hole)];
  const double spare_m =
      bestFitGap(shapeOutline(b.shape, b.size_m, 0.0, 128), hole, b.shape == ShapeKind::kCircle ? 1 : 720);
  double lo = 0.005, hi = 0.075;  // widths across flats that pass, and that do not or are too wide
  if (bestFitGap(shapeOutline(ShapeKind::kHexagon, lo, 0.0), hole) < spare_m)
    fail(s, "unseen_block", "no hexagon fits hole '" + hole.name + "'");
  for (int k = 0; k < 30; ++k) {
    const double mid = 0.5 * (lo + hi);
    (bestFitGap(shapeOutline(ShapeKind::kHexagon, mid, 0.0), hole) >= spare_m ? lo : hi) = mid;
  }
  b.shape = ShapeKind::kHexagon;
  b.size_m = lo;
}

// Distance from a point to the box footprint (0 inside), base frame.
double distanceToBox(const BoxSpec& box, const Eigen::Vector2d& p) {
  const Eigen::Vector2d local = Eigen::Rotation2Dd(-box.yaw_rad) * (p - box.center_m);
  return (local.cwiseAbs() - box.outer_size_m.head<2>() / 2).cwiseMax(0.0).norm();
}

double propRadius(const PropSpec& p) {
  if (p.round) return p.diameter_m / 2;
  double r = 0;
  for (const auto& v : p.footprint) r = std::max(r, v.norm());
  return r;
}

// The open gripper's pads reach 5 cm from its centre: a prop this far from a block centre (plus
// its own radius) leaves room to grasp the block from any side.
constexpr double kGraspRoom_m = 0.06;

Polygon2 rectangle(double length_m, double width_m) {
  return {{-length_m / 2, -width_m / 2}, {length_m / 2, -width_m / 2}, {length_m / 2, width_m / 2}, {-length_m / 2, width_m / 2}};
}

// Objects that belong in no hole: a hexagonal or pentagonal prism, a disc or a bar, each too
// wide for every hole at every yaw as it stands; ceil(4 x strength) of them, placed on the table
// in and around the blocks' area with room to grasp every block, apart from each other and the
// box. Movable (80 g): a block pushed against one pushes it.
void distractors(SceneSpec& s, const VariationSpec& v, Rng& rng, const std::vector<Eigen::Isometry3d>& blocks,
                 std::uint64_t seed) {
  const int count = static_cast<int>(std::ceil(4 * v.strength - 1e-9));
  const PlacementSpec& area = s.placement;
  for (int n = 0; n < count; ++n) {
    PropSpec p;
    p.name = "distractor " + std::to_string(n + 1);
    p.role = PropSpec::Role::kDistractor;
    p.height_m = rng.uniform(0.025, 0.045);
    p.mass_kg = 0.08;
    p.friction = 0.8;
    switch (rng.index(4)) {
      case 0: p.footprint = regularPolygon(6, rng.uniform(0.054, 0.060) / 2); break;
      case 1: p.footprint = regularPolygon(5, rng.uniform(0.027, 0.030)); break;
      case 2: p.footprint = rectangle(rng.uniform(0.08, 0.10), rng.uniform(0.022, 0.028)); break;
      default:
        p.round = true;
        p.diameter_m = rng.uniform(0.054, 0.060);
        p.footprint = regularPolygon(128, p.diameter_m / 2 / std::cos(M_PI / 128));
    }
    for (const HoleSpec& hole : s.box.holes)
      if (bestFitGap(p.footprint, hole) >= 0)
        fail(s, "distractors", p.name + " would fit hole '" + hole.name + "'");  // a mistake in the sizes above
    p.material.color = hsvToRgb({rng.uniform(), rng.uniform(0.6, 0.9), rng.uniform(0.6, 0.9)});
    p.material.texture = TextureKind::kNoise;
    p.material.texture_scale_m = 0.01;
    p.material.texture_contrast = 0.2;
    const double r = propRadius(p);
    bool placed = false;
    for (int attempt = 0; attempt < 4000 && !placed; ++attempt) {
      const Eigen::Vector2d xy(rng.uniform(area.x_range_m[0] - 0.05, area.x_range_m[1] + 0.05),
                               rng.uniform(area.y_range_m[0] - 0.06, area.y_range_m[1] + 0.03));
      const double yaw = rng.uniform(-M_PI, M_PI);
      bool ok = distanceToBox(s.box, xy) > r + 0.04 && xy.norm() > 0.25;  // clear of the box and the arm's base
      for (const auto& T : blocks) ok = ok && (T.translation().head<2>() - xy).norm() > kGraspRoom_m + r;
      for (const PropSpec& q : s.props)
        ok = ok && (q.T_base_prop.translation().head<2>() - xy).norm() > r + propRadius(q) + 0.02;
      if (!ok) continue;
      p.T_base_prop = Eigen::Isometry3d::Identity();
      p.T_base_prop.translation() = Eigen::Vector3d(xy.x(), xy.y(), p.height_m / 2 + 0.0005);
      p.T_base_prop.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      placed = true;
    }
    if (!placed) {
      std::ostringstream m;
      m << "no room on the table for " << p.name << " of " << count << " at seed " << seed << " (lower the strength)";
      fail(s, "distractors", m.str());
    }
    s.props.push_back(p);
  }
}

// Smallest distance from a point to a polygon's outline (a segment when it has two points).
double distanceToPolygon(const Polygon2& poly, const Eigen::Vector2d& x) {
  double d = INFINITY;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d a = poly[i], e = poly[(i + 1) % poly.size()] - a;
    const double t = std::clamp((x - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
    d = std::min(d, (a + t * e - x).norm());
  }
  return d;
}

// A thin post fixed to the table, 1 cm thick at strength 0 and 3 cm at 1, where it cannot stop
// the task: at least 11.5 cm (plus its radius) from every block centre and from the straight
// line each block is carried along to its hole (seen from above), beyond the hand's reach (10 cm
// along the fingers) at any grasp yaw; 3 cm below the fingertips wherever it is within that reach
// of the way from home to 16 cm above a block; clear of the box; at most 24 cm tall (6 cm below
// the home TCP). It stands, if that leaves room, on the line of sight from the home pose's wrist
// camera to a block (the block drawn, or "block", then the others), or beside it by up to 1.5 cm
// as seen at the block, as tall as the line there plus 1 cm, hiding a strip of the block from
// home; else 15 cm tall at a drawn free place in and around the blocks' area (5 cm around it,
// else 12 cm), in view from home. In the shipped scene the line of sight always falls within
// the hand's reach of the way down (the camera rides 8 cm behind the fingers and looks down
// steeply), so the post stands at a drawn place: docs/robustness.md says what that means.
// With "within_reach" the post stands on such a line of sight with only the open fingers' room
// (6 cm plus its radius) from every block centre and weighs 60 g: it hides part of a block, and
// the hand may push or tip it over.
void occluder(SceneSpec& s, const VariationSpec& v, Rng& rng, const std::vector<Eigen::Isometry3d>& blocks) {
  const int first = targetBlock(s, v, rng);
  PropSpec p;
  p.name = "occluder";
  p.role = PropSpec::Role::kOccluder;
  p.round = true;
  p.diameter_m = 0.01 + 0.02 * v.strength;
  p.footprint = regularPolygon(32, p.diameter_m / 2);
  p.mass_kg = v.within_reach ? 0.06 : 0.0;
  p.friction = 0.5;
  p.material.color = Eigen::Vector3d(0.45, 0.45, 0.47) * rng.uniform(0.8, 1.2);
  const double r = p.diameter_m / 2;
  const Eigen::Vector3d p_cam =
      (robot::gripperDownPose(s.home.p_tcp_m, s.home.yaw_rad) * wristCameraPose(s.wrist_camera)).translation();
  const double reach_m = (v.within_reach ? kGraspRoom_m : 0.115) + r, max_height_m = 0.24;
  // Where the blocks are carried: from where each lies to its hole, in a straight line seen from above.
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> carries;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const HoleSpec& hole = s.box.holes[s.holeIndex(s.blocks[b].hole)];
    const Eigen::Vector2d p_hole = s.box.center_m + Eigen::Rotation2Dd(s.box.yaw_rad) * hole.center_m;
    carries.emplace_back(blocks[b].translation().head<2>(), p_hole);
  }
  // The way from home to 16 cm above each block (the expert's approach; a servo from home goes
  // much the same way): within the hand's reach of it, the post's top stays 3 cm below the
  // fingertips there.
  auto clearOfApproaches = [&](const Eigen::Vector2d& xy, double height_m) {
    const Eigen::Vector3d home = s.home.p_tcp_m;
    for (const auto& T : blocks) {
      const Eigen::Vector3d above = T.translation() + Eigen::Vector3d(0, 0, 0.16);
      for (int k = 0; k <= 100; ++k) {
        const Eigen::Vector3d p_tcp = home + (k / 100.0) * (above - home);
        if ((p_tcp.head<2>() - xy).norm() < reach_m && height_m > p_tcp.z() - 0.03) return false;
      }
    }
    return true;
  };
  auto room = [&](const Eigen::Vector2d& xy, double height_m) {
    bool ok = distanceToBox(s.box, xy) > r + 0.03 && (v.within_reach || clearOfApproaches(xy, height_m));
    for (const auto& T : blocks) ok = ok && (T.translation().head<2>() - xy).norm() >= reach_m;
    for (const auto& [a, b] : carries) ok = ok && (v.within_reach || distanceToPolygon({a, b}, xy) >= reach_m);
    for (const PropSpec& q : s.props) ok = ok && (q.T_base_prop.translation().head<2>() - xy).norm() > r + propRadius(q) + 0.02;
    return ok;
  };
  auto place = [&](const Eigen::Vector2d& xy, double height_m) {
    p.height_m = height_m;
    p.T_base_prop = Eigen::Isometry3d::Identity();
    p.T_base_prop.translation() = Eigen::Vector3d(xy.x(), xy.y(), height_m / 2 + (p.mass_kg > 0 ? 0.0005 : 0.0));
    s.props.push_back(p);
  };
  for (int k = 0; k < static_cast<int>(blocks.size()); ++k) {
    const Eigen::Vector3d p_block = blocks[(first + k) % static_cast<int>(blocks.size())].translation();
    const double range_m = (p_cam.head<2>() - p_block.head<2>()).norm();
    const Eigen::Vector2d towards = (p_cam.head<2>() - p_block.head<2>()) / range_m;
    const Eigen::Vector2d side(-towards.y(), towards.x());
    for (double t = reach_m; t < range_m - 0.05; t += 0.005) {
      const double height_m = p_block.z() + t / range_m * (p_cam.z() - p_block.z()) + 0.01;
      if (height_m > max_height_m) break;
      // Off the line by up to 1.5 cm at the block, seen from the camera: still over the block.
      for (double offset : {0.0, 0.5, -0.5, 1.0, -1.0}) {
        const Eigen::Vector2d xy = p_block.head<2>() + t * towards + offset * 0.015 * (1 - t / range_m) * side;
        if (!room(xy, height_m)) continue;
        place(xy, height_m);
        return;
      }
    }
  }
  const PlacementSpec& area = s.placement;
  for (int attempt = 0; attempt < 4000; ++attempt) {
    const double widen_m = attempt < 2000 ? 0.05 : 0.12;  // further out only if nothing nearer is free
    const Eigen::Vector2d xy(rng.uniform(area.x_range_m[0] - widen_m, area.x_range_m[1] + widen_m),
                             rng.uniform(area.y_range_m[0] - widen_m, area.y_range_m[1] + widen_m));
    if (!room(xy, 0.15)) continue;
    place(xy, 0.15);
    return;
  }
  fail(s, "occluder", "no room for the post on the table");
}

// The camera is mounted off by strength x 6 mm along a drawn direction and turned by
// strength x 2 degrees about a drawn axis; the robot still reports the nominal T_tcp_cam.
void mounting(SceneSpec& s, const VariationSpec& v, Rng& rng) {
  auto direction = [&rng] {
    Eigen::Vector3d d(rng.normal(), rng.normal(), rng.normal());
    return d.norm() > 1e-9 ? Eigen::Vector3d(d.normalized()) : Eigen::Vector3d::UnitX();
  };
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = 0.006 * v.strength * direction();
  T.linear() = Eigen::AngleAxisd(v.strength * 2 * M_PI / 180, direction()).toRotationMatrix();
  s.wrist_camera.T_camreported_cam = T;
}

}  // namespace

const std::vector<std::string>& variationNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const Kind& k : kKinds) n.push_back(k.name);
    return n;
  }();
  return names;
}

bool variationHasStrength(const std::string& name) {
  const Kind* k = findKind(name);
  return k && k->has_strength;
}

bool variationIsAppearance(const std::string& name) {
  const Kind* k = findKind(name);
  return k && k->appearance;
}

VariationSpec parseVariationOverlay(const std::string& text) {
  const auto colon = text.find(':');
  VariationSpec v;
  v.name = text.substr(0, colon);
  const Kind* kind = findKind(v.name);
  if (!kind)
    throw std::invalid_argument("--vary '" + text + "': " +
                                detail::unknownNameMessage("unknown variation '" + v.name + "'", v.name, variationNames()));
  if (colon == std::string::npos) return v;
  const std::string strength = text.substr(colon + 1);
  if (!kind->has_strength)
    throw std::invalid_argument("--vary '" + text + "': " + v.name + " has no strength (give it as '" + v.name + "')");
  std::size_t used = 0;
  double x = NAN;
  try {
    x = std::stod(strength, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != strength.size() || strength.empty() || !(x >= 0 && x <= 1))
    throw std::invalid_argument("--vary '" + text + "': the strength must be a number in [0, 1], got '" + strength + "'");
  v.strength = x;
  return v;
}

void overlayVariations(SceneSpec& scene, const std::vector<VariationSpec>& overlays) {
  for (const VariationSpec& o : overlays) {
    if (!o.block.empty()) scene.blockIndex(o.block);  // SceneError listing the blocks
    auto same = std::find_if(scene.variations.begin(), scene.variations.end(),
                             [&o](const VariationSpec& v) { return v.name == o.name; });
    if (same == scene.variations.end()) {
      scene.variations.push_back(o);
      continue;
    }
    // The file's own choices (block, within_reach) stay unless the overlay makes its own.
    same->strength = o.strength;
    if (!o.block.empty()) same->block = o.block;
    same->within_reach = same->within_reach || o.within_reach;
  }
}

SceneSpec loadVariedScene(const std::string& name_or_path, const std::vector<std::string>& vary) {
  SceneSpec scene = loadScene(resolveScenePath(name_or_path));
  std::vector<VariationSpec> overlays;
  for (const std::string& text : vary) overlays.push_back(parseVariationOverlay(text));
  overlayVariations(scene, overlays);
  return scene;
}

SceneSpec nominalScene(const SceneSpec& scene) {
  SceneSpec s = scene;
  s.variations.clear();
  return s;
}

SceneSpec applyVariations(const SceneSpec& nominal, std::uint64_t seed) {
  if (nominal.variations_applied || nominal.variations.empty()) return nominal;
  SceneSpec s = nominal;
  s.variations_applied = true;
  // The layout is the nominal scene's: props are placed around the blocks where they will lie.
  const std::vector<Eigen::Isometry3d> blocks = drawBlockPoses(nominal, seed);
  for (const Kind& kind : kKinds) {
    auto it = std::find_if(nominal.variations.begin(), nominal.variations.end(),
                           [&kind](const VariationSpec& v) { return v.name == kind.name; });
    if (it == nominal.variations.end()) continue;
    const VariationSpec& v = *it;
    if (kind.has_strength && v.strength <= 0) continue;  // strength 0 is the nominal scene
    Rng rng = variationRng(seed, v.name);
    const std::string n = v.name;
    if (n == "same_colour") sameColour(s, v, rng);
    else if (n == "recolour") recolour(s, v, rng);
    else if (n == "texture") texture(s, v, rng);
    else if (n == "light") light(s, v, rng);
    else if (n == "unseen_block") unseenBlock(s, v, rng);
    else if (n == "distractors") distractors(s, v, rng, blocks, seed);
    else if (n == "occluder") occluder(s, v, rng, blocks);
    else if (n == "depth_noise") s.wrist_camera.image_noise.depth_d435 = true;
    else if (n == "rgb_noise") s.wrist_camera.image_noise.rgb_sigma = 12.0 * v.strength;
    else if (n == "blur") s.wrist_camera.image_noise.blur_sigma_px = 2.0 * v.strength;
    else if (n == "mounting") mounting(s, v, rng);
  }
  return s;
}

namespace detail {

std::vector<VariationSpec> readVariations(const Reader& r, const std::vector<BlockSpec>& blocks) {
  std::vector<VariationSpec> out;
  const json& j = r.json_value();
  for (const auto& item : j.items()) {
    const Kind* kind = findKind(item.key());
    if (!kind) r.fail(item.key(), unknownNameMessage("unknown variation", item.key(), variationNames()));
    const Reader v = r.child(item.key().c_str());
    std::vector<const char*> known;
    if (kind->has_strength) known.push_back("strength");
    if (kind->takes_block) known.push_back("block");
    if (item.key() == "occluder") known.push_back("within_reach");
    if (!kind->has_strength && v.has("strength")) v.fail("strength", item.key() + " has no strength");
    v.onlyOf(known);
    VariationSpec spec;
    spec.name = item.key();
    spec.strength = v.number("strength", 1.0, 0.0, 1.0);
    spec.block = v.text("block", "");
    if (v.has("within_reach")) {
      if (!v.raw("within_reach").is_boolean()) v.fail("within_reach", "expected true or false, got " + v.raw("within_reach").dump());
      spec.within_reach = v.raw("within_reach").get<bool>();
    }
    if (!spec.block.empty() &&
        std::none_of(blocks.begin(), blocks.end(), [&spec](const BlockSpec& b) { return b.name == spec.block; })) {
      std::string names;
      for (const BlockSpec& b : blocks) names += (names.empty() ? "" : ", ") + b.name;
      v.fail("block", "no block named '" + spec.block + "' (blocks: " + names + ")");
    }
    out.push_back(spec);
  }
  return out;
}

}  // namespace detail
}  // namespace servotree::sim
