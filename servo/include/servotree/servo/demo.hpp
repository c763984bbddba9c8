// A recorded demonstration (manifest + per-frame RGB, depth and mask) and its on-disk format:
// one folder with demo.json and rgb/, depth/, mask/ PNGs, described in docs/demo-format.md.
// Loading checks everything and throws DemoFormatError naming the folder, frame and field.
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "servotree/servo/camera.hpp"
#include "servotree/types/gripper.hpp"

namespace servotree::servo {

// The demo format version this library writes; it reads versions 1..kDemoFormatVersion.
// Version 2 added each frame's mask anchor and servo-target flag (docs/demo-format.md says how
// version 1 demos are read).
inline constexpr int kDemoFormatVersion = 2;
// Depth unit written by saveDemonstration: 16-bit PNG value 1 = 0.1 mm (range 0..6.5535 m).
inline constexpr double kDefaultDepthUnit_m = 1e-4;

// A demonstration that is malformed, on disk or in memory. what() names the demo folder, the
// frame and the file or field, e.g.
// "demo 'demos/tri_7' frame 12 (depth/000012.png): depth image is 320x240, expected 256x256".
class DemoFormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The gripper command a frame records: the robot's own type (types/), "open" / "close" on disk.
using types::GripperCommand;
using types::toString;

// What a frame's foreground mask shows: the object to pick (grasping), or the place it goes
// (the box lid around the target hole while inserting: FlowControl's "servo anchor"). A mask
// must show something fixed in the world, never the object held in the fingers.
enum class MaskAnchor { Object, Place };
const char* toString(MaskAnchor anchor);  // "object" / "place"

struct DemoFrame {
  Eigen::Isometry3d T_base_tcp = Eigen::Isometry3d::Identity();  // TCP pose in the robot base
  GripperCommand gripper_command = GripperCommand::kOpen;         // command given at this frame
  double gripper_width_m = 0.0;                                  // measured finger opening
  bool keyframe = false;      // servo target (see keyframes.hpp); false if never extracted
  std::string part;           // sub-skill this frame belongs to: "grasp", "insert", ...
  MaskAnchor mask_anchor = MaskAnchor::Object;  // what `mask` shows
  // Servoed to when the part is replayed (a keyframe where precision matters: above the object,
  // just before a grasp or a release). Set by the recorder; when no frame of a part has it, the
  // part's first frame and the frames before gripper changes are servoed (keyframes.hpp).
  bool servo_target = false;
  cv::Mat rgb;                // CV_8UC3, channels in R, G, B order (not OpenCV's BGR)
  cv::Mat depth_m;            // CV_32FC1, metres along the optical axis, 0 = no reading
  cv::Mat mask;               // CV_8UC1, 255 = foreground object of this frame, 0 = other
};

struct Demonstration {
  std::string name;                   // folder name; not stored in demo.json
  int format_version = kDemoFormatVersion;
  std::string task;                   // e.g. "shape_sorting"
  std::uint64_t scene_seed = 0;       // seed of the scene it was recorded in
  std::string target_object;          // e.g. "triangle_yellow"
  CameraIntrinsics intrinsics;        // of every frame's rgb/depth/mask
  Eigen::Isometry3d T_tcp_cam = Eigen::Isometry3d::Identity();  // camera pose in the TCP frame
  double depth_unit_m = kDefaultDepthUnit_m;  // metres per 16-bit depth PNG count
  std::vector<DemoFrame> frames;

  // Indices of the frames with keyframe == true, in order.
  std::vector<std::size_t> keyframeIndices() const;
};

// Writes `demo` as a demo folder at `dir`. The folder is first written under a temporary
// sibling name and renamed into place, so a reader never sees a half-written demo. Throws
// DemoFormatError if the demo is malformed (same checks as loading) and std::runtime_error if
// `dir` exists and `overwrite` is false, or on an I/O failure.
// Depth is quantised to demo.depth_unit_m; depth beyond the 16-bit range, negative or NaN is
// written as 0 (no reading).
void saveDemonstration(const Demonstration& demo, const std::filesystem::path& dir,
                       bool overwrite = false);

// Reads and checks the demo folder at `dir` (manifest and every image). name = dir's last
// component. Throws DemoFormatError on anything malformed or missing.
Demonstration loadDemonstration(const std::filesystem::path& dir);

// Reads and checks demo.json only: every frame has its metadata but empty images. Use with
// loadDemoFrameImages to read single frames of large demos.
Demonstration loadDemonstrationManifest(const std::filesystem::path& dir);

// Reads and checks the images of frame `frame_index` of a demo whose manifest was loaded from
// `dir`, storing them into demo.frames[frame_index].
void loadDemoFrameImages(const std::filesystem::path& dir, Demonstration& demo,
                         std::size_t frame_index);

// Throws DemoFormatError if the in-memory demo is malformed (what saveDemonstration checks).
// `where` names the demo in the message (a folder or the demo's name).
void validateDemonstration(const Demonstration& demo, const std::string& where);

}  // namespace servotree::servo
