#include "demo_manifest.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace servotree::servo::detail {

using nlohmann::json;

namespace {

constexpr const char* kFormatName = "servotree-demo";

[[noreturn]] void fail(const std::string& prefix, const std::string& what) {
  throw DemoFormatError(prefix + what);
}

const json& field(const json& object, const char* key, const std::string& prefix) {
  auto it = object.find(key);
  if (it == object.end()) fail(prefix, std::string("missing field '") + key + "'");
  return *it;
}

double numberField(const json& object, const char* key, const std::string& prefix) {
  const json& value = field(object, key, prefix);
  if (!value.is_number()) fail(prefix, std::string("field '") + key + "' must be a number");
  const double number = value.get<double>();
  if (!std::isfinite(number)) fail(prefix, std::string("field '") + key + "' must be finite");
  return number;
}

std::string stringField(const json& object, const char* key, const std::string& prefix) {
  const json& value = field(object, key, prefix);
  if (!value.is_string()) fail(prefix, std::string("field '") + key + "' must be a string");
  return value.get<std::string>();
}

std::int64_t integerField(const json& object, const char* key, const std::string& prefix) {
  const json& value = field(object, key, prefix);
  if (!value.is_number_integer())
    fail(prefix, std::string("field '") + key + "' must be an integer");
  return value.get<std::int64_t>();
}

Eigen::Isometry3d poseField(const json& object, const char* key, const std::string& prefix) {
  const json& value = field(object, key, prefix);
  const std::string name = std::string("field '") + key + "'";
  if (!value.is_array() || value.size() != 4)
    fail(prefix, name + " must be a 4x4 matrix (4 rows of 4 numbers)");
  Eigen::Matrix4d M;
  for (int r = 0; r < 4; ++r) {
    const json& row = value[r];
    if (!row.is_array() || row.size() != 4)
      fail(prefix, name + " must be a 4x4 matrix (4 rows of 4 numbers)");
    for (int c = 0; c < 4; ++c) {
      if (!row[c].is_number()) fail(prefix, name + " must hold numbers only");
      M(r, c) = row[c].get<double>();
    }
  }
  if (!M.allFinite()) fail(prefix, name + " must hold finite numbers");
  if ((M.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-9)
    fail(prefix, name + " last row must be [0, 0, 0, 1]");
  Eigen::Isometry3d T;
  T.matrix() = M;
  const std::string problem = rigidTransformProblem(T);
  if (!problem.empty()) fail(prefix, name + " " + problem);
  return T;
}

json poseToJson(const Eigen::Isometry3d& T) {
  json rows = json::array();
  for (int r = 0; r < 4; ++r) {
    json row = json::array();
    for (int c = 0; c < 4; ++c) row.push_back(T.matrix()(r, c));
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

std::string demoErrorPrefix(const std::string& where, std::optional<std::size_t> frame,
                            const std::string& file) {
  std::ostringstream out;
  out << "demo '" << where << "'";
  if (frame) out << " frame " << *frame;
  if (!file.empty()) out << " (" << file << ")";
  out << ": ";
  return out.str();
}

std::string rigidTransformProblem(const Eigen::Isometry3d& T) {
  if (!T.matrix().allFinite()) return "is not finite";
  if ((T.matrix().row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-9)
    return "last row is not [0, 0, 0, 1]";
  const Eigen::Matrix3d R = T.linear();
  // 1e-5 admits rotations computed in single precision by a renderer or a robot driver.
  const double orthonormality = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (orthonormality > 1e-5) return "rotation part is not orthonormal";
  if (R.determinant() < 0.0) return "rotation part is a reflection (determinant -1)";
  return {};
}

std::string framePath(const char* kind, std::size_t frame_index) {
  char name[32];
  std::snprintf(name, sizeof name, "%06zu.png", frame_index);
  return std::string(kind) + "/" + name;
}

void parseManifest(const json& doc, const std::string& where, Demonstration& demo) {
  const std::string top = demoErrorPrefix(where, {}, "demo.json");
  if (!doc.is_object()) fail(top, "the document must be a JSON object");
  if (stringField(doc, "format", top) != kFormatName)
    fail(top, std::string("field 'format' must be \"") + kFormatName + "\"");
  const std::int64_t version = integerField(doc, "format_version", top);
  if (version < 1 || version > kDemoFormatVersion)
    fail(top, "format_version " + std::to_string(version) + " is not supported (this build reads 1.." +
                  std::to_string(kDemoFormatVersion) + ")");
  demo.format_version = static_cast<int>(version);
  demo.task = stringField(doc, "task", top);
  {
    const json& seed = field(doc, "scene_seed", top);
    if (!seed.is_number_unsigned() && !(seed.is_number_integer() && seed.get<std::int64_t>() >= 0))
      fail(top, "field 'scene_seed' must be a non-negative integer");
    demo.scene_seed = seed.get<std::uint64_t>();
  }
  demo.target_object = stringField(doc, "target_object", top);

  const json& camera = field(doc, "camera", top);
  if (!camera.is_object()) fail(top, "field 'camera' must be an object");
  const std::string cam = demoErrorPrefix(where, {}, "demo.json camera");
  demo.intrinsics.fx = numberField(camera, "fx", cam);
  demo.intrinsics.fy = numberField(camera, "fy", cam);
  demo.intrinsics.cx = numberField(camera, "cx", cam);
  demo.intrinsics.cy = numberField(camera, "cy", cam);
  demo.intrinsics.width = static_cast<int>(integerField(camera, "width", cam));
  demo.intrinsics.height = static_cast<int>(integerField(camera, "height", cam));
  const std::string camera_problem = demo.intrinsics.problem();
  if (!camera_problem.empty()) fail(cam, camera_problem);

  demo.T_tcp_cam = poseField(doc, "T_tcp_cam", top);
  demo.depth_unit_m = numberField(doc, "depth_unit_m", top);
  if (demo.depth_unit_m <= 0.0) fail(top, "field 'depth_unit_m' must be positive");

  const json& frames = field(doc, "frames", top);
  if (!frames.is_array()) fail(top, "field 'frames' must be an array");
  if (frames.empty()) fail(top, "field 'frames' is empty; a demo needs at least one frame");
  demo.frames.clear();
  demo.frames.reserve(frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const std::string at = demoErrorPrefix(where, i, "demo.json");
    const json& f = frames[i];
    if (!f.is_object()) fail(at, "frame entry must be an object");
    const std::int64_t index = integerField(f, "index", at);
    if (index != static_cast<std::int64_t>(i))
      fail(at, "field 'index' is " + std::to_string(index) + ", expected " + std::to_string(i) +
                   " (frames must be listed in order from 0)");
    DemoFrame frame;
    frame.T_base_tcp = poseField(f, "T_base_tcp", at);
    const std::string command = stringField(f, "gripper_command", at);
    if (command == "open") frame.gripper_command = GripperCommand::kOpen;
    else if (command == "close") frame.gripper_command = GripperCommand::kClose;
    else fail(at, "field 'gripper_command' is \"" + command + "\", expected \"open\" or \"close\"");
    frame.gripper_width_m = numberField(f, "gripper_width_m", at);
    if (frame.gripper_width_m < 0.0) fail(at, "field 'gripper_width_m' must not be negative");
    const json& keyframe = field(f, "keyframe", at);
    if (!keyframe.is_boolean()) fail(at, "field 'keyframe' must be true or false");
    frame.keyframe = keyframe.get<bool>();
    frame.part = stringField(f, "part", at);
    if (frame.part.empty()) fail(at, "field 'part' must not be empty");
    if (version >= 2) {
      const std::string anchor = stringField(f, "mask_anchor", at);
      if (anchor == "object") frame.mask_anchor = MaskAnchor::Object;
      else if (anchor == "place") frame.mask_anchor = MaskAnchor::Place;
      else fail(at, "field 'mask_anchor' is \"" + anchor + "\", expected \"object\" or \"place\"");
      const json& servo_target = field(f, "servo_target", at);
      if (!servo_target.is_boolean()) fail(at, "field 'servo_target' must be true or false");
      frame.servo_target = servo_target.get<bool>();
    }
    // Version 1 recorded the object to pick in every frame's mask and no servo targets: the
    // defaults (anchor "object", no target) say exactly that.
    demo.frames.push_back(std::move(frame));
  }
}

json writeManifest(const Demonstration& demo) {
  json doc;
  doc["format"] = kFormatName;
  doc["format_version"] = kDemoFormatVersion;
  doc["task"] = demo.task;
  doc["scene_seed"] = demo.scene_seed;
  doc["target_object"] = demo.target_object;
  doc["camera"] = {{"fx", demo.intrinsics.fx},       {"fy", demo.intrinsics.fy},
                   {"cx", demo.intrinsics.cx},       {"cy", demo.intrinsics.cy},
                   {"width", demo.intrinsics.width}, {"height", demo.intrinsics.height}};
  doc["T_tcp_cam"] = poseToJson(demo.T_tcp_cam);
  doc["depth_unit_m"] = demo.depth_unit_m;
  json frames = json::array();
  for (std::size_t i = 0; i < demo.frames.size(); ++i) {
    const DemoFrame& f = demo.frames[i];
    frames.push_back({{"index", i},
                      {"T_base_tcp", poseToJson(f.T_base_tcp)},
                      {"gripper_command", toString(f.gripper_command)},
                      {"gripper_width_m", f.gripper_width_m},
                      {"keyframe", f.keyframe},
                      {"part", f.part},
                      {"mask_anchor", toString(f.mask_anchor)},
                      {"servo_target", f.servo_target}});
  }
  doc["frames"] = std::move(frames);
  return doc;
}

}  // namespace servotree::servo::detail
