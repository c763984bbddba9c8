#include "servotree/sim/scene.hpp"

#include "scene_reader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>

namespace servotree::sim {
namespace {

using detail::json;
using detail::Reader;

Eigen::Vector3d color(const Reader& r, const char* f, const Eigen::Vector3d& fallback) {
  const Eigen::Vector3d c = r.vec<3>(f, fallback);
  for (int i = 0; i < 3; ++i)
    if (c[i] < 0 || c[i] > 1) r.fail(f, "colour components must lie in [0, 1]");
  return c;
}

Material material(const Reader& r, const Material& fallback) {
  r.only({"color", "texture", "texture_scale_m", "texture_contrast"});
  Material m = fallback;
  m.color = color(r, "color", fallback.color);
  const std::string tex = r.text("texture", "");
  if (tex == "plain") m.texture = TextureKind::kPlain;
  else if (tex == "checker") m.texture = TextureKind::kChecker;
  else if (tex == "noise") m.texture = TextureKind::kNoise;
  else if (!tex.empty()) r.fail("texture", "unknown texture '" + tex + "' (plain, checker, noise)");
  m.texture_scale_m = r.positive("texture_scale_m", fallback.texture_scale_m);
  m.texture_contrast = r.number("texture_contrast", fallback.texture_contrast, 0.0, 1.0);
  return m;
}

ShapeKind shape(const Reader& r) {
  const std::string s = r.text("shape", "", true);
  try {
    return shapeKindFromString(s);
  } catch (const std::invalid_argument& e) {
    r.fail("shape", e.what());
  }
}

template <typename F>
void eachObject(const Reader& parent, const json& root, const char* field, F&& f) {
  if (!root.contains(field)) parent.fail(field, "missing");
  const json& arr = root.at(field);
  if (!arr.is_array()) parent.fail(field, "expected an array");
  for (std::size_t i = 0; i < arr.size(); ++i)
    f(Reader(arr[i], parent.source(), parent.childPath(field) + "[" + std::to_string(i) + "]"));
}

// Smallest gap (metres) a block needs around it to pass a hole: below this it jams in practice,
// and a zero-clearance hole is a scene mistake, not a press fit.
constexpr double kMinFitGap_m = 0.0002;

// Signed distance of a footprint vertex inside a convex polygon: the smallest distance to an
// edge line, negative outside.
double insideDistance(const Polygon2& poly, const Eigen::Vector2d& x) {
  double d = INFINITY;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d e = (poly[(i + 1) % poly.size()] - poly[i]).normalized();
    d = std::min(d, e.x() * (x.y() - poly[i].y()) - e.y() * (x.x() - poly[i].x()));
  }
  return d;
}

// A block's footprint for the fit check: a circle block is taken as a 128-gon circumscribing
// it, so a fit is never overstated.
double blockFitGap(const BlockSpec& block, const HoleSpec& hole) {
  const Polygon2 footprint = shapeOutline(block.shape, block.size_m, 0.0, 128);
  return bestFitGap(footprint, hole, block.shape == ShapeKind::kCircle ? 1 : 720);
}

void validateGeometry(const SceneSpec& s, const Reader& root) {
  const BoxSpec& b = s.box;
  if (2 * b.wall_thickness_m >= std::min(b.outer_size_m.x(), b.outer_size_m.y()))
    root.fail("box.wall_thickness_m", "walls leave no inside");
  if (b.lid_thickness_m >= b.outer_size_m.z() - 0.01) root.fail("box.lid_thickness_m", "lid fills the box");
  // Each hole must fit in its cell of the lid (the lid is cut into one cell per hole along x).
  std::vector<HoleSpec> holes = b.holes;
  for (std::size_t i = 0; i < holes.size(); ++i) {
    const Polygon2 outline = shapeOutline(holes[i].shape, holes[i].size_m, holes[i].clearance_m);
    const double inner_x = b.outer_size_m.x() / 2 - b.wall_thickness_m;
    const double inner_y = b.outer_size_m.y() / 2 - b.wall_thickness_m;
    for (const auto& v0 : outline) {
      const Eigen::Vector2d v = Eigen::Rotation2Dd(holes[i].yaw_rad) * v0 + holes[i].center_m;
      if (std::abs(v.x()) > inner_x - 0.002 || std::abs(v.y()) > inner_y - 0.002)
        root.fail("box.holes[" + std::to_string(i) + "]", "hole reaches the box walls");
    }
    for (std::size_t k = 0; k < holes.size(); ++k)
      if (k != i && holes[k].name == holes[i].name)
        root.fail("box.holes[" + std::to_string(i) + "].name", "duplicate hole name '" + holes[i].name + "'");
  }
  for (std::size_t i = 0; i < s.blocks.size(); ++i) {
    const std::string f = "blocks[" + std::to_string(i) + "]";
    const int h = s.holeIndex(s.blocks[i].hole);
    if (h < 0) root.fail(f + ".hole", "no hole named '" + s.blocks[i].hole + "'");
    const double gap_m = blockFitGap(s.blocks[i], b.holes[h]);
    if (gap_m < kMinFitGap_m) {
      std::ostringstream m;
      m << "the " << toString(s.blocks[i].shape) << " block (size_m " << s.blocks[i].size_m
        << ") cannot pass through hole '" << b.holes[h].name << "' (" << toString(b.holes[h].shape) << ", size_m "
        << b.holes[h].size_m << ", clearance_m " << b.holes[h].clearance_m << "): at its best yaw it "
        << (gap_m < 0 ? "overlaps the hole's edge by " : "leaves only ") << std::abs(gap_m) * 1000
        << " mm (at least " << kMinFitGap_m * 1000 << " mm needed)";
      root.fail(f, m.str());
    }
    for (std::size_t k = 0; k < i; ++k)
      if (s.blocks[k].name == s.blocks[i].name) root.fail(f + ".name", "duplicate block name '" + s.blocks[i].name + "'");
  }
}

}  // namespace

double bestFitGap(const Polygon2& footprint, const HoleSpec& hole, int yaw_steps) {
  const Polygon2 outline = shapeOutline(hole.shape, hole.size_m, hole.clearance_m);
  double best = -INFINITY;
  for (int k = 0; k < yaw_steps; ++k) {
    const Eigen::Rotation2Dd R(hole.yaw_rad + k * M_PI / 360);
    double gap = INFINITY;
    for (const auto& v : footprint) gap = std::min(gap, insideDistance(outline, R * v));
    best = std::max(best, gap);
  }
  return best;
}

int SceneSpec::blockIndex(const std::string& n) const {
  for (std::size_t i = 0; i < blocks.size(); ++i)
    if (blocks[i].name == n) return static_cast<int>(i);
  std::string names;
  for (const auto& b : blocks) names += (names.empty() ? "" : ", ") + b.name;
  throw SceneError("scene '" + name + "' has no block '" + n + "' (blocks: " + names + ")");
}

int SceneSpec::holeIndex(const std::string& n) const {
  for (std::size_t i = 0; i < box.holes.size(); ++i)
    if (box.holes[i].name == n) return static_cast<int>(i);
  return -1;
}

SceneSpec parseScene(const std::string& text, const std::string& source) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    throw SceneError(source + ": not valid JSON: " + e.what());
  }
  const Reader root(j, source, "");
  // A variation scene: another scene with variations on top, e.g.
  // {"base": "shape_sorting", "variations": {"recolour": {"strength": 0.5}}}.
  if (root.has("base")) {
    root.only({"base", "variations"});
    namespace fs = std::filesystem;
    std::string base = root.text("base", "", true);
    const fs::path beside = fs::path(source).parent_path() / base;
    std::error_code ec;
    // A relative file is looked for beside this one first, then as --scene would take it.
    if (fs::path(base).is_relative() && fs::is_regular_file(beside, ec)) base = beside.string();
    SceneSpec s;
    try {
      s = loadScene(resolveScenePath(base));
    } catch (const SceneError& e) {
      root.fail("base", e.what());
    }
    if (!s.variations.empty()) root.fail("base", "the base scene has variations of its own; give them all here");
    s.source = source;
    if (root.has("variations")) s.variations = detail::readVariations(root.child("variations"), s.blocks);
    return s;
  }
  SceneSpec s;
  s.source = source;
  root.only({"name", "physics", "table", "box", "blocks", "placement", "lights", "ambient", "background", "home",
             "wrist_camera", "variations"});
  s.name = root.text("name", "", true);

  if (root.has("physics")) {
    const Reader p = root.child("physics");
    p.only({"rate_hz", "gravity_mps2", "solver_iterations", "control_rate_hz"});
    s.physics.rate_hz = p.number("rate_hz", 240.0, 60.0, 2000.0);
    s.physics.gravity_mps2 = p.number("gravity_mps2", 9.81, 0.0, 50.0);
    s.physics.solver_iterations = static_cast<int>(p.number("solver_iterations", 50, 1, 1000));
    s.physics.control_rate_hz = p.number("control_rate_hz", 20.0, 1.0, s.physics.rate_hz);
  }
  {
    const Reader t = root.child("table");
    t.only({"center_m", "size_m", "thickness_m", "friction", "material"});
    s.table.center_m = t.vec<2>("center_m", s.table.center_m);
    s.table.size_m = t.vec<2>("size_m", s.table.size_m);
    if (s.table.size_m.minCoeff() <= 0) t.fail("size_m", "sizes must be > 0");
    s.table.thickness_m = t.positive("thickness_m", s.table.thickness_m);
    s.table.friction = t.number("friction", s.table.friction, 0.0, 5.0);
    if (t.has("material")) s.table.material = material(t.child("material"), s.table.material);
  }
  {
    const Reader b = root.child("box");
    b.only({"center_m", "yaw_rad", "outer_size_m", "wall_thickness_m", "lid_thickness_m", "friction", "material",
            "holes"});
    s.box.center_m = b.vec<2>("center_m", s.box.center_m, true);
    s.box.yaw_rad = b.number("yaw_rad", 0.0);
    s.box.outer_size_m = b.vec<3>("outer_size_m", s.box.outer_size_m, true);
    if (s.box.outer_size_m.minCoeff() <= 0) b.fail("outer_size_m", "sizes must be > 0");
    s.box.wall_thickness_m = b.positive("wall_thickness_m", s.box.wall_thickness_m);
    s.box.lid_thickness_m = b.positive("lid_thickness_m", s.box.lid_thickness_m);
    s.box.friction = b.number("friction", s.box.friction, 0.0, 5.0);
    if (b.has("material")) s.box.material = material(b.child("material"), s.box.material);
    eachObject(b, j.at("box"), "holes", [&](const Reader& h) {
      h.only({"name", "shape", "size_m", "clearance_m", "center_m", "yaw_rad"});
      HoleSpec hole;
      hole.name = h.text("name", "", true);
      hole.shape = shape(h);
      hole.size_m = h.positive("size_m", 0, true);
      hole.clearance_m = h.number("clearance_m", 0.003, 0.0, 0.05);
      hole.center_m = h.vec<2>("center_m", hole.center_m, true);
      hole.yaw_rad = h.number("yaw_rad", 0.0);
      s.box.holes.push_back(hole);
    });
  }
  eachObject(root, j, "blocks", [&](const Reader& r) {
    r.only({"name", "shape", "size_m", "height_m", "mass_kg", "friction", "hole", "material"});
    BlockSpec b;
    b.name = r.text("name", "", true);
    b.shape = shape(r);
    b.size_m = r.positive("size_m", 0, true);
    b.height_m = r.positive("height_m", 0, true);
    b.mass_kg = r.positive("mass_kg", 0, true);
    b.friction = r.number("friction", b.friction, 0.0, 5.0);
    b.hole = r.text("hole", b.name);
    if (r.has("material")) b.material = material(r.child("material"), b.material);
    if (b.size_m > 0.075) r.fail("size_m", "wider than the gripper opens (0.075 m max)");
    s.blocks.push_back(b);
  });
  if (s.blocks.empty()) root.fail("blocks", "at least one block is needed");
  {
    const Reader p = root.child("placement");
    p.only({"mode", "x_range_m", "y_range_m", "yaw_range_rad", "min_separation_m", "tower_offset_m"});
    const std::string mode = p.text("mode", "scatter");
    if (mode == "scatter") s.placement.mode = PlacementMode::kScatter;
    else if (mode == "tower") s.placement.mode = PlacementMode::kTower;
    else p.fail("mode", "unknown mode '" + mode + "' (scatter, tower)");
    s.placement.x_range_m = p.range("x_range_m", s.placement.x_range_m);
    s.placement.y_range_m = p.range("y_range_m", s.placement.y_range_m);
    s.placement.yaw_range_rad = p.range("yaw_range_rad", s.placement.yaw_range_rad);
    s.placement.min_separation_m = p.number("min_separation_m", s.placement.min_separation_m, 0.0, 1.0);
    s.placement.tower_offset_m = p.number("tower_offset_m", s.placement.tower_offset_m, 0.0, 0.01);
  }
  if (j.contains("lights")) {
    eachObject(root, j, "lights", [&](const Reader& r) {
      r.only({"direction", "color", "intensity"});
      LightSpec l;
      l.direction = r.vec<3>("direction", l.direction, true);
      if (l.direction.norm() < 1e-9) r.fail("direction", "must not be zero");
      l.color = color(r, "color", l.color);
      l.intensity = r.number("intensity", l.intensity, 0.0, 10.0);
      s.lights.push_back(l);
    });
  } else {
    s.lights.push_back(LightSpec{});
  }
  s.ambient = root.number("ambient", s.ambient, 0.0, 1.0);
  s.background = color(root, "background", s.background);
  if (root.has("wrist_camera")) {
    const Reader c = root.child("wrist_camera");
    c.only({"width_px", "height_px", "fx_per_width", "near_m", "far_m", "p_tcp_cam_m", "pitch_rad"});
    s.wrist_camera.width_px = static_cast<int>(c.number("width_px", 256, 16, 4096));
    s.wrist_camera.height_px = static_cast<int>(c.number("height_px", 256, 16, 4096));
    s.wrist_camera.fx_per_width = c.number("fx_per_width", s.wrist_camera.fx_per_width, 0.1, 10.0);
    s.wrist_camera.near_m = c.number("near_m", s.wrist_camera.near_m, 0.001, 1.0);
    s.wrist_camera.far_m = c.number("far_m", s.wrist_camera.far_m, s.wrist_camera.near_m * 2, 100.0);
    s.wrist_camera.p_tcp_cam_m = c.vec<3>("p_tcp_cam_m", s.wrist_camera.p_tcp_cam_m);
    s.wrist_camera.pitch_rad = c.number("pitch_rad", s.wrist_camera.pitch_rad, -1.5, 1.5);
  }
  if (root.has("home")) {
    const Reader h = root.child("home");
    h.only({"p_tcp_m", "yaw_rad"});
    s.home.given = true;
    s.home.p_tcp_m = h.vec<3>("p_tcp_m", s.home.p_tcp_m, true);
    s.home.yaw_rad = h.number("yaw_rad", s.home.yaw_rad, -3.15, 3.15);
    if (s.home.p_tcp_m.z() < 0.05) h.fail("p_tcp_m", "the TCP would start less than 5 cm above the table");
  }
  if (root.has("variations")) s.variations = detail::readVariations(root.child("variations"), s.blocks);
  validateGeometry(s, root);
  return s;
}

SceneSpec loadScene(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw SceneError(path + ": cannot open scene file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parseScene(buffer.str(), path);
}

std::string shippedSceneDir() { return SERVOTREE_SIM_SCENE_DIR; }

std::string resolveScenePath(const std::string& name_or_path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  auto isFile = [&ec](const std::string& p) { return fs::is_regular_file(p, ec); };
  const bool looks_like_path = name_or_path.find('/') != std::string::npos ||
                               (name_or_path.size() > 5 && name_or_path.compare(name_or_path.size() - 5, 5, ".json") == 0);
  // A path is a path: taken as given, or with ".json" added; never looked up as a name.
  if (isFile(name_or_path)) return name_or_path;
  if (!looks_like_path) {
    const std::string shipped = shippedSceneDir() + "/" + name_or_path + ".json";
    if (isFile(shipped)) return shipped;
  }
  if (isFile(name_or_path + ".json")) return name_or_path + ".json";
  std::string names;
  for (const auto& entry : fs::directory_iterator(shippedSceneDir(), ec))
    if (entry.path().extension() == ".json") names += (names.empty() ? "" : ", ") + entry.path().stem().string();
  if (looks_like_path)
    throw SceneError(name_or_path + ": no such scene file (nor " + name_or_path + ".json)");
  throw SceneError("no scene '" + name_or_path + "': neither a shipped scene (" + names + ") nor a file " +
                   name_or_path + " or " + name_or_path + ".json");
}

}  // namespace servotree::sim
