// A scene description loaded from a JSON data file (sim/scenes/*.json, documented in docs/sim.md):
// table, shape-sorter box and holes, blocks, how block poses are drawn for a seed, lights,
// background and the wrist camera. Change a scene by editing its file, no recompiling.
#pragma once

#include <Eigen/Geometry>
#include <stdexcept>
#include <string>
#include <vector>

#include "servotree/sim/shapes.hpp"

namespace servotree::sim {

/// Thrown for an unreadable or invalid scene file; what() names the file and the field,
/// e.g. "scenes/x.json: blocks[1].mass_kg: expected a number > 0, got -1".
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class TextureKind { kPlain, kChecker, kNoise };

struct Material {
  Eigen::Vector3d color{0.7, 0.7, 0.7};  ///< linear RGB in 0..1
  TextureKind texture = TextureKind::kPlain;
  double texture_scale_m = 0.05;  ///< checker square size / noise cell size
  double texture_contrast = 0.15;  ///< 0 = plain colour
};

struct TableSpec {
  Eigen::Vector2d center_m{0.45, 0.0};  ///< in the robot base frame (the table top is z = 0)
  Eigen::Vector2d size_m{1.2, 1.2};
  double thickness_m = 0.04;
  double friction = 0.6;
  Material material;
};

struct HoleSpec {
  std::string name;         ///< also the name of the block shape that fits it
  ShapeKind shape = ShapeKind::kSquare;
  double size_m = 0.04;      ///< nominal block size the hole is cut for
  double clearance_m = 0.003;  ///< gap on every side
  Eigen::Vector2d center_m{0, 0};  ///< in the box frame
  double yaw_rad = 0.0;      ///< in the box frame
};

struct BoxSpec {
  Eigen::Vector2d center_m{0.5, 0.2};  ///< base frame
  double yaw_rad = 0.0;
  Eigen::Vector3d outer_size_m{0.30, 0.12, 0.12};  ///< x (along the holes), y, height
  double wall_thickness_m = 0.008;
  double lid_thickness_m = 0.010;
  double friction = 0.5;
  Material material;
  std::vector<HoleSpec> holes;
};

struct BlockSpec {
  std::string name;
  ShapeKind shape = ShapeKind::kSquare;
  double size_m = 0.04;    ///< square side, circle diameter, triangle side
  double height_m = 0.04;
  double mass_kg = 0.05;
  double friction = 0.8;
  std::string hole;        ///< name of the hole it belongs in
  Material material;
};

enum class PlacementMode { kScatter, kTower };

/// How block poses are drawn for a seed (base frame). Scatter: independent uniform positions,
/// at least min_separation_m apart and clear of the box. Tower: stacked in a random order at one
/// drawn position, each block with its own drawn yaw and shifted from that position by up to
/// tower_offset_m along x and y, as a person stacking them by hand would leave them.
struct PlacementSpec {
  PlacementMode mode = PlacementMode::kScatter;
  Eigen::Vector2d x_range_m{0.35, 0.60};
  Eigen::Vector2d y_range_m{-0.30, -0.05};
  Eigen::Vector2d yaw_range_rad{-3.14159, 3.14159};
  double min_separation_m = 0.10;
  double tower_offset_m = 0.003;  ///< tower only: largest shift of a block along x and y
};

struct LightSpec {
  Eigen::Vector3d direction{-0.3, 0.2, -1.0};  ///< direction the light travels, base frame
  Eigen::Vector3d color{1.0, 1.0, 1.0};
  double intensity = 0.8;
};

/// What the wrist camera's images suffer besides the exact rendering (the camera variations;
/// zero = none). Applied by the renderer to every view made by wristView().
struct ImageNoiseSpec {
  double rgb_sigma = 0;     ///< Gaussian noise per channel, in 8-bit levels
  double blur_sigma_px = 0;  ///< Gaussian blur of the RGB image (the depth stays sharp)
  bool depth_d435 = false;   ///< the D435-like depth noise of --depth-noise d435 (camera.hpp)
};

struct CameraSpec {
  int width_px = 256;
  int height_px = 256;
  double fx_per_width = 0.961;  ///< D435 colour camera: fx = 615 px at 640 wide
  double near_m = 0.02;
  double far_m = 4.0;
  Eigen::Vector3d p_tcp_cam_m{0.08, 0.0, -0.08};  ///< wrist camera position in the TCP frame
  double pitch_rad = -0.50;  ///< tilt of the optical axis towards the fingers (about TCP y)
  /// Set by the variations, not read from wrist_camera: where the camera really is in the frame
  /// the robot reports (T_tcp_cam from p_tcp_cam_m and pitch_rad). Identity unless the mounting
  /// variation is on: then images are rendered from T_tcp_cam * T_camreported_cam while the
  /// Observation still says T_tcp_cam, as after a poor hand-eye calibration.
  Eigen::Isometry3d T_camreported_cam = Eigen::Isometry3d::Identity();
  ImageNoiseSpec image_noise;  ///< set by the variations, not read from wrist_camera
};

/// Where an episode starts: the arm is put (by IK, before the first step) at this gripper-down
/// TCP pose. The wrist camera should see every place a block can be drawn from here, because
/// a demonstration's first frame and the live view demo selection compares it with are taken
/// at this pose. Without one in the file the arm starts at Franka's "ready" joint pose.
struct HomeSpec {
  bool given = false;
  Eigen::Vector3d p_tcp_m{0.46, 0.0, 0.40};
  double yaw_rad = 0.0;
};

/// One nuisance variation of the live scene (the robustness experiments, docs/robustness.md),
/// as the scene file's "variations" object or `--vary NAME[:STRENGTH]` give it. Each is drawn
/// from the episode's seed (variations.hpp): the same seed gives the same variation.
struct VariationSpec {
  std::string name;        ///< same_colour, recolour, distractors, ... (variationNames())
  double strength = 1.0;   ///< in [0, 1]; 0 is the nominal scene; ignored by those without one
  std::string block;       ///< same_colour, unseen_block, occluder: which block (empty: drawn)
  /// occluder only: stand on the home camera's line of sight to a block, 6 cm from its centre,
  /// movable (the hand may push or tip it), instead of out of the hand's reach.
  bool within_reach = false;
};

/// An object on the table that is not a block: a distractor or an occluder, added by the
/// variations. A real Bullet body (static when mass_kg is 0), never counted as a block.
struct PropSpec {
  enum class Role { kDistractor, kOccluder };
  std::string name;       ///< "distractor 1", "occluder"
  Role role = Role::kDistractor;
  bool round = false;     ///< a Z cylinder of diameter_m, else the prism of footprint
  Polygon2 footprint;     ///< convex, counter-clockwise, centred in the prop frame
  double diameter_m = 0;
  double height_m = 0.03;
  double mass_kg = 0.0;   ///< 0: fixed to the table
  double friction = 0.6;
  Material material;
  Eigen::Isometry3d T_base_prop = Eigen::Isometry3d::Identity();  ///< centre, resting on the table
};

struct PhysicsSpec {
  double rate_hz = 240.0;
  double gravity_mps2 = 9.81;
  int solver_iterations = 50;
  double control_rate_hz = 20.0;  ///< Robot::advance() period
};

struct SceneSpec {
  std::string name;
  std::string source;  ///< file it was loaded from (for messages)
  PhysicsSpec physics;
  TableSpec table;
  BoxSpec box;
  std::vector<BlockSpec> blocks;
  PlacementSpec placement;
  std::vector<LightSpec> lights;
  double ambient = 0.35;
  Eigen::Vector3d background{0.55, 0.62, 0.70};
  CameraSpec wrist_camera;
  HomeSpec home;
  /// The scene file's "variations" (and --vary overlays), as given; World applies them for its
  /// seed (applyVariations), so a World's scene() holds their effect and these stay as given.
  std::vector<VariationSpec> variations;
  /// Distractors and occluders: empty in a scene file, filled by applyVariations.
  std::vector<PropSpec> props;
  bool variations_applied = false;  ///< set by applyVariations: applying again changes nothing

  /// Index of the block called `name`; throws SceneError listing the names when there is none.
  int blockIndex(const std::string& name) const;
  int holeIndex(const std::string& name) const;
};

/// Parses and validates a scene file; throws SceneError naming the file and the field. A field
/// the format does not know is an error (with the nearest known name), and so is a block whose
/// footprint cannot pass through its hole at any yaw (less than 0.2 mm to spare).
SceneSpec loadScene(const std::string& path);
/// Same, from JSON text; `source` names it in messages.
SceneSpec parseScene(const std::string& json_text, const std::string& source);

/// Widest gap (metres) between a footprint and a hole's outline, both centred, over the
/// footprint's yaws (the hole's own yaw, then `yaw_steps` half-degree steps): negative when it
/// passes the hole at no yaw. The loader's "block fits its hole" check (at least 0.2 mm).
double bestFitGap(const Polygon2& footprint, const HoleSpec& hole, int yaw_steps = 720);

/// The folder holding the shipped scenes (sim/scenes in the source tree).
std::string shippedSceneDir();
/// The scene file `name_or_path` stands for: an existing file as given; else a bare name (no
/// '/', not ending in .json) as shippedSceneDir()/NAME.json; else the path with ".json" added.
/// Throws SceneError saying what was tried (and, for a name, which scenes ship) when none exists.
std::string resolveScenePath(const std::string& name_or_path);

}  // namespace servotree::sim
