#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>
#include <system_error>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <unistd.h>

#include "demo_manifest.hpp"
#include "servotree/servo/demo.hpp"

namespace servotree::servo {

namespace fs = std::filesystem;
using detail::demoErrorPrefix;
using detail::framePath;

const char* toString(MaskAnchor anchor) {
  return anchor == MaskAnchor::Place ? "place" : "object";
}

std::vector<std::size_t> Demonstration::keyframeIndices() const {
  std::vector<std::size_t> indices;
  for (std::size_t i = 0; i < frames.size(); ++i)
    if (frames[i].keyframe) indices.push_back(i);
  return indices;
}

namespace {

std::string sizeText(const cv::Mat& image) {
  return std::to_string(image.cols) + "x" + std::to_string(image.rows);
}

std::string typeText(const cv::Mat& image) {
  const int depth = image.depth();
  const char* name = depth == CV_8U ? "8-bit" : depth == CV_16U ? "16-bit" : depth == CV_32F ? "32-bit float"
                   : "other-type";
  return std::string(name) + " " + std::to_string(image.channels()) + "-channel";
}

void checkSize(const cv::Mat& image, const CameraIntrinsics& K, const std::string& prefix,
               const char* kind) {
  if (image.cols != K.width || image.rows != K.height)
    throw DemoFormatError(prefix + kind + " image is " + sizeText(image) + ", expected " +
                          std::to_string(K.width) + "x" + std::to_string(K.height));
}

void checkMaskValues(const cv::Mat& mask, const std::string& prefix) {
  for (int v = 0; v < mask.rows; ++v) {
    const std::uint8_t* row = mask.ptr<std::uint8_t>(v);
    for (int u = 0; u < mask.cols; ++u)
      if (row[u] != 0 && row[u] != 255)
        throw DemoFormatError(prefix + "mask pixel (" + std::to_string(u) + ", " + std::to_string(v) +
                              ") is " + std::to_string(row[u]) + "; a mask holds only 0 and 255");
  }
}

cv::Mat readImage(const fs::path& dir, const std::string& relative, const std::string& prefix) {
  const fs::path file = dir / relative;
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) throw DemoFormatError(prefix + "file is missing");
  cv::Mat image = cv::imread(file.string(), cv::IMREAD_UNCHANGED);
  if (image.empty()) throw DemoFormatError(prefix + "file is not a readable PNG image");
  return image;
}

std::string makeTempName(const fs::path& dir, const char* tag) {
  const auto ticks = std::chrono::steady_clock::now().time_since_epoch().count();
  std::ostringstream name;
  name << "." << dir.filename().string() << "." << tag << "-" << ::getpid() << "-" << ticks;
  return name.str();
}

void writePng(const fs::path& file, const cv::Mat& image) {
  if (!cv::imwrite(file.string(), image))
    throw std::runtime_error("saveDemonstration: cannot write '" + file.string() + "'");
}

cv::Mat quantiseDepth(const cv::Mat& depth_m, double unit_m) {
  cv::Mat counts(depth_m.size(), CV_16UC1);
  for (int v = 0; v < depth_m.rows; ++v) {
    const float* in = depth_m.ptr<float>(v);
    std::uint16_t* out = counts.ptr<std::uint16_t>(v);
    for (int u = 0; u < depth_m.cols; ++u) {
      const double d = in[u];
      const double q = std::isfinite(d) && d > 0.0 ? std::round(d / unit_m) : 0.0;
      out[u] = q > 65535.0 ? 0 : static_cast<std::uint16_t>(q);
    }
  }
  return counts;
}

}  // namespace

void validateDemonstration(const Demonstration& demo, const std::string& where) {
  const std::string top = demoErrorPrefix(where);
  const std::string camera_problem = demo.intrinsics.problem();
  if (!camera_problem.empty()) throw DemoFormatError(top + "camera " + camera_problem);
  const std::string cam_problem = detail::rigidTransformProblem(demo.T_tcp_cam);
  if (!cam_problem.empty()) throw DemoFormatError(top + "T_tcp_cam " + cam_problem);
  if (!(std::isfinite(demo.depth_unit_m) && demo.depth_unit_m > 0.0))
    throw DemoFormatError(top + "depth_unit_m must be positive");
  if (demo.frames.empty()) throw DemoFormatError(top + "has no frames");
  for (std::size_t i = 0; i < demo.frames.size(); ++i) {
    const DemoFrame& f = demo.frames[i];
    const std::string at = demoErrorPrefix(where, i);
    const std::string pose_problem = detail::rigidTransformProblem(f.T_base_tcp);
    if (!pose_problem.empty()) throw DemoFormatError(at + "T_base_tcp " + pose_problem);
    if (!(std::isfinite(f.gripper_width_m) && f.gripper_width_m >= 0.0))
      throw DemoFormatError(at + "gripper_width_m must be a non-negative number");
    if (f.part.empty()) throw DemoFormatError(at + "part must not be empty");
    if (f.rgb.type() != CV_8UC3)
      throw DemoFormatError(at + "rgb image must be 8-bit 3-channel, got " + typeText(f.rgb));
    if (f.depth_m.type() != CV_32FC1)
      throw DemoFormatError(at + "depth image must be 32-bit float 1-channel metres, got " +
                            typeText(f.depth_m));
    if (f.mask.type() != CV_8UC1)
      throw DemoFormatError(at + "mask image must be 8-bit 1-channel, got " + typeText(f.mask));
    checkSize(f.rgb, demo.intrinsics, at, "rgb");
    checkSize(f.depth_m, demo.intrinsics, at, "depth");
    checkSize(f.mask, demo.intrinsics, at, "mask");
    checkMaskValues(f.mask, at);
  }
}

void saveDemonstration(const Demonstration& demo, const fs::path& dir_as_given, bool overwrite) {
  // "demos/tri_7/" names the same folder as "demos/tri_7".
  const fs::path dir = dir_as_given.filename().empty() ? dir_as_given.parent_path() : dir_as_given;
  if (dir.empty()) throw std::runtime_error("saveDemonstration: empty folder name");
  validateDemonstration(demo, dir.string());
  std::error_code ec;
  const bool exists = fs::exists(dir, ec);
  if (exists && !overwrite)
    throw std::runtime_error("saveDemonstration: '" + dir.string() +
                             "' already exists (pass overwrite = true to replace it)");
  fs::path parent = dir.parent_path();
  if (parent.empty()) parent = ".";
  fs::create_directories(parent);
  const fs::path temp = parent / makeTempName(dir, "tmp");
  try {
    fs::create_directories(temp / "rgb");
    fs::create_directories(temp / "depth");
    fs::create_directories(temp / "mask");
    {
      std::ofstream out(temp / "demo.json");
      out << detail::writeManifest(demo).dump(2) << "\n";
      if (!out) throw std::runtime_error("saveDemonstration: cannot write demo.json in '" + temp.string() + "'");
    }
    for (std::size_t i = 0; i < demo.frames.size(); ++i) {
      const DemoFrame& f = demo.frames[i];
      cv::Mat bgr;
      cv::cvtColor(f.rgb, bgr, cv::COLOR_RGB2BGR);
      writePng(temp / framePath("rgb", i), bgr);
      writePng(temp / framePath("depth", i), quantiseDepth(f.depth_m, demo.depth_unit_m));
      writePng(temp / framePath("mask", i), f.mask);
    }
    if (exists) {
      // Move the old demo aside first so that `dir` always names a complete demo.
      const fs::path old = parent / makeTempName(dir, "old");
      fs::rename(dir, old);
      fs::rename(temp, dir);
      fs::remove_all(old, ec);
    } else {
      fs::rename(temp, dir);
    }
  } catch (...) {
    fs::remove_all(temp, ec);
    throw;
  }
}

Demonstration loadDemonstrationManifest(const fs::path& dir) {
  const std::string where = dir.string();
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw DemoFormatError(demoErrorPrefix(where) + "is not a folder");
  const fs::path manifest = dir / "demo.json";
  if (!fs::is_regular_file(manifest, ec))
    throw DemoFormatError(demoErrorPrefix(where, {}, "demo.json") + "file is missing");
  std::ifstream in(manifest);
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw DemoFormatError(demoErrorPrefix(where, {}, "demo.json") + "is not valid JSON: " + e.what());
  }
  Demonstration demo;
  detail::parseManifest(doc, where, demo);
  demo.name = dir.filename().empty() ? dir.parent_path().filename().string() : dir.filename().string();
  return demo;
}

void loadDemoFrameImages(const fs::path& dir, Demonstration& demo, std::size_t frame_index) {
  const std::string where = dir.string();
  if (frame_index >= demo.frames.size())
    throw DemoFormatError(demoErrorPrefix(where, frame_index) + "no such frame (the demo has " +
                          std::to_string(demo.frames.size()) + ")");
  DemoFrame& f = demo.frames[frame_index];
  const CameraIntrinsics& K = demo.intrinsics;

  const std::string rgb_file = framePath("rgb", frame_index);
  const std::string rgb_at = demoErrorPrefix(where, frame_index, rgb_file);
  cv::Mat bgr = readImage(dir, rgb_file, rgb_at);
  if (bgr.type() != CV_8UC3)
    throw DemoFormatError(rgb_at + "rgb image must be 8-bit 3-channel, got " + typeText(bgr));
  checkSize(bgr, K, rgb_at, "rgb");

  const std::string depth_file = framePath("depth", frame_index);
  const std::string depth_at = demoErrorPrefix(where, frame_index, depth_file);
  cv::Mat counts = readImage(dir, depth_file, depth_at);
  if (counts.type() != CV_16UC1)
    throw DemoFormatError(depth_at + "depth image must be 16-bit 1-channel, got " + typeText(counts));
  checkSize(counts, K, depth_at, "depth");

  const std::string mask_file = framePath("mask", frame_index);
  const std::string mask_at = demoErrorPrefix(where, frame_index, mask_file);
  cv::Mat mask = readImage(dir, mask_file, mask_at);
  if (mask.type() != CV_8UC1)
    throw DemoFormatError(mask_at + "mask image must be 8-bit 1-channel, got " + typeText(mask));
  checkSize(mask, K, mask_at, "mask");
  checkMaskValues(mask, mask_at);

  cv::cvtColor(bgr, f.rgb, cv::COLOR_BGR2RGB);
  counts.convertTo(f.depth_m, CV_32F, demo.depth_unit_m);
  f.mask = mask;
}

Demonstration loadDemonstration(const fs::path& dir) {
  Demonstration demo = loadDemonstrationManifest(dir);
  for (std::size_t i = 0; i < demo.frames.size(); ++i) loadDemoFrameImages(dir, demo, i);
  return demo;
}

}  // namespace servotree::servo
