// Demo store: a saved demo loads back identical, and every malformed folder gives an error
// naming the folder, the frame and the file or field.
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "servotree/servo/demo.hpp"
#include "support/small_demo.hpp"
#include "support/temp_dir.hpp"

namespace servotree::servo {
namespace {

namespace fs = std::filesystem;
using testing::makeSmallDemo;
using testing::TempDir;

std::string loadError(const fs::path& dir) {
  try {
    loadDemonstration(dir);
  } catch (const DemoFormatError& e) {
    return e.what();
  }
  return "no error";
}

nlohmann::json readJson(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

void writeJson(const fs::path& file, const nlohmann::json& doc) {
  std::ofstream out(file);
  out << doc.dump(2);
}

class ServoDemoStore : public ::testing::Test {
 protected:
  ServoDemoStore() : temp_("demo-store"), dir_(temp_.path() / "tri_7"), demo_(makeSmallDemo(7)) {
    saveDemonstration(demo_, dir_);
  }
  TempDir temp_;
  fs::path dir_;
  Demonstration demo_;
};

TEST_F(ServoDemoStore, RoundTripKeepsEveryFieldAndImage) {
  const Demonstration loaded = loadDemonstration(dir_);
  EXPECT_EQ(loaded.name, "tri_7");
  EXPECT_EQ(loaded.format_version, kDemoFormatVersion);
  EXPECT_EQ(loaded.task, demo_.task);
  EXPECT_EQ(loaded.scene_seed, demo_.scene_seed);
  EXPECT_EQ(loaded.target_object, demo_.target_object);
  EXPECT_EQ(loaded.intrinsics, demo_.intrinsics);
  EXPECT_TRUE(loaded.T_tcp_cam.matrix() == demo_.T_tcp_cam.matrix());
  EXPECT_EQ(loaded.depth_unit_m, demo_.depth_unit_m);
  ASSERT_EQ(loaded.frames.size(), demo_.frames.size());
  for (std::size_t i = 0; i < demo_.frames.size(); ++i) {
    const DemoFrame& a = demo_.frames[i];
    const DemoFrame& b = loaded.frames[i];
    SCOPED_TRACE("frame " + std::to_string(i));
    EXPECT_TRUE(a.T_base_tcp.matrix() == b.T_base_tcp.matrix());
    EXPECT_EQ(a.gripper_command, b.gripper_command);
    EXPECT_EQ(a.gripper_width_m, b.gripper_width_m);
    EXPECT_EQ(a.keyframe, b.keyframe);
    EXPECT_EQ(a.part, b.part);
    EXPECT_EQ(cv::norm(a.rgb, b.rgb, cv::NORM_INF), 0.0);
    EXPECT_EQ(cv::norm(a.mask, b.mask, cv::NORM_INF), 0.0);
    ASSERT_EQ(b.depth_m.type(), CV_32FC1);
    // The depth was drawn on the 0.1 mm grid, so it comes back within float rounding.
    EXPECT_LT(cv::norm(a.depth_m, b.depth_m, cv::NORM_INF), 1e-6);
  }
  EXPECT_EQ(loaded.keyframeIndices(), (std::vector<std::size_t>{0, 2}));
}

TEST_F(ServoDemoStore, RgbPngIsStoredInViewerColourOrder) {
  // A viewer must see red as red: the PNG holds B, G, R as OpenCV writes, the Mat holds R, G, B.
  const cv::Mat bgr = cv::imread((dir_ / "rgb/000000.png").string(), cv::IMREAD_UNCHANGED);
  const cv::Vec3b rgb = demo_.frames[0].rgb.at<cv::Vec3b>(3, 5);
  const cv::Vec3b file = bgr.at<cv::Vec3b>(3, 5);
  EXPECT_EQ(file[0], rgb[2]);
  EXPECT_EQ(file[2], rgb[0]);
}

TEST_F(ServoDemoStore, DepthIsQuantisedToTheDocumentedUnit) {
  Demonstration demo = makeSmallDemo(8, 1);
  demo.frames[0].depth_m.at<float>(0, 0) = 0.12345f;   // 1234.5 counts -> rounds
  demo.frames[0].depth_m.at<float>(0, 1) = 7.0f;       // beyond 6.5535 m -> no reading
  demo.frames[0].depth_m.at<float>(0, 2) = std::numeric_limits<float>::quiet_NaN();
  demo.frames[0].depth_m.at<float>(0, 3) = -1.0f;
  saveDemonstration(demo, temp_.path() / "q");
  const cv::Mat counts = cv::imread((temp_.path() / "q/depth/000000.png").string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(counts.type(), CV_16UC1);
  EXPECT_NEAR(counts.at<std::uint16_t>(0, 0), 1234.5, 0.51);
  EXPECT_EQ(counts.at<std::uint16_t>(0, 1), 0);
  EXPECT_EQ(counts.at<std::uint16_t>(0, 2), 0);
  EXPECT_EQ(counts.at<std::uint16_t>(0, 3), 0);
  const Demonstration loaded = loadDemonstration(temp_.path() / "q");
  EXPECT_NEAR(loaded.frames[0].depth_m.at<float>(0, 0), 0.12345, 0.5e-4 + 1e-7);
  EXPECT_EQ(loaded.frames[0].depth_m.at<float>(0, 1), 0.0f);
}

TEST_F(ServoDemoStore, SaveRefusesToOverwriteUnlessAsked) {
  Demonstration other = makeSmallDemo(9);
  other.task = "other_task";
  EXPECT_THROW(saveDemonstration(other, dir_), std::runtime_error);
  EXPECT_EQ(loadDemonstration(dir_).task, demo_.task);
  saveDemonstration(other, dir_, /*overwrite=*/true);
  EXPECT_EQ(loadDemonstration(dir_).task, "other_task");
  // No temporary or moved-aside folders are left next to the demo.
  std::size_t entries = 0;
  for (const auto& entry : fs::directory_iterator(temp_.path())) {
    (void)entry;
    ++entries;
  }
  EXPECT_EQ(entries, 1u);
}

TEST_F(ServoDemoStore, TrailingSlashNamesTheSameFolder) {
  saveDemonstration(demo_, temp_.path().string() + "/slash/");
  EXPECT_EQ(loadDemonstration(temp_.path() / "slash").name, "slash");
  EXPECT_EQ(loadDemonstration(temp_.path().string() + "/slash/").name, "slash");
}

TEST_F(ServoDemoStore, SaveRejectsMalformedDemoAndWritesNothing) {
  Demonstration bad = makeSmallDemo(10);
  bad.frames[1].depth_m = cv::Mat(24, 32, CV_16UC1, cv::Scalar(0));
  try {
    saveDemonstration(bad, temp_.path() / "bad");
    FAIL() << "expected DemoFormatError";
  } catch (const DemoFormatError& e) {
    EXPECT_NE(std::string(e.what()).find("frame 1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("depth image must be 32-bit float"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(temp_.path() / "bad"));
}

TEST_F(ServoDemoStore, WrongDepthSizeNamesFolderFrameAndFile) {
  cv::imwrite((dir_ / "depth/000001.png").string(), cv::Mat(12, 16, CV_16UC1, cv::Scalar(100)));
  EXPECT_EQ(loadError(dir_), "demo '" + dir_.string() +
                                 "' frame 1 (depth/000001.png): depth image is 16x12, expected 32x24");
}

TEST_F(ServoDemoStore, MissingImageIsReported) {
  fs::remove(dir_ / "mask/000002.png");
  EXPECT_EQ(loadError(dir_), "demo '" + dir_.string() + "' frame 2 (mask/000002.png): file is missing");
}

TEST_F(ServoDemoStore, WrongImageTypesAreReported) {
  cv::imwrite((dir_ / "rgb/000000.png").string(), cv::Mat(24, 32, CV_8UC1, cv::Scalar(3)));
  EXPECT_NE(loadError(dir_).find("frame 0 (rgb/000000.png): rgb image must be 8-bit 3-channel"),
            std::string::npos);
  saveDemonstration(demo_, dir_, true);
  cv::imwrite((dir_ / "depth/000000.png").string(), cv::Mat(24, 32, CV_8UC1, cv::Scalar(3)));
  EXPECT_NE(loadError(dir_).find("frame 0 (depth/000000.png): depth image must be 16-bit"),
            std::string::npos);
}

TEST_F(ServoDemoStore, NonBinaryMaskIsReported) {
  cv::Mat mask = demo_.frames[1].mask.clone();
  mask.at<std::uint8_t>(4, 6) = 128;
  cv::imwrite((dir_ / "mask/000001.png").string(), mask);
  EXPECT_EQ(loadError(dir_), "demo '" + dir_.string() +
                                 "' frame 1 (mask/000001.png): mask pixel (6, 4) is 128; a mask holds only 0 and 255");
}

TEST_F(ServoDemoStore, UnreadableImageIsReported) {
  std::ofstream(dir_ / "rgb/000001.png") << "not a png";
  EXPECT_NE(loadError(dir_).find("frame 1 (rgb/000001.png): file is not a readable PNG image"),
            std::string::npos);
}

TEST_F(ServoDemoStore, MissingFolderAndManifestAreReported) {
  EXPECT_EQ(loadError(temp_.path() / "nope"), "demo '" + (temp_.path() / "nope").string() + "': is not a folder");
  fs::remove(dir_ / "demo.json");
  EXPECT_EQ(loadError(dir_), "demo '" + dir_.string() + "' (demo.json): file is missing");
}

TEST_F(ServoDemoStore, InvalidJsonIsReported) {
  std::ofstream(dir_ / "demo.json") << "{ \"format\": ";
  EXPECT_NE(loadError(dir_).find("(demo.json): is not valid JSON"), std::string::npos);
}

struct ManifestCase {
  const char* label;
  std::function<void(nlohmann::json&)> corrupt;
  const char* expected;  // exact message after "demo 'DIR'"
};

TEST_F(ServoDemoStore, EachManifestFieldIsChecked) {
  const std::vector<ManifestCase> cases = {
      {"format", [](nlohmann::json& d) { d["format"] = "flowcontrol"; },
       " (demo.json): field 'format' must be \"servotree-demo\""},
      {"version", [](nlohmann::json& d) { d["format_version"] = 99; },
       " (demo.json): format_version 99 is not supported (this build reads 1..2)"},
      {"task", [](nlohmann::json& d) { d.erase("task"); }, " (demo.json): missing field 'task'"},
      {"seed", [](nlohmann::json& d) { d["scene_seed"] = -3; },
       " (demo.json): field 'scene_seed' must be a non-negative integer"},
      {"fx", [](nlohmann::json& d) { d["camera"]["fx"] = -1.0; },
       " (demo.json camera): fx must be a positive number, got -1"},
      {"width", [](nlohmann::json& d) { d["camera"]["width"] = 3.5; },
       " (demo.json camera): field 'width' must be an integer"},
      {"T_tcp_cam shape", [](nlohmann::json& d) { d["T_tcp_cam"].erase(3); },
       " (demo.json): field 'T_tcp_cam' must be a 4x4 matrix (4 rows of 4 numbers)"},
      {"T_tcp_cam rotation", [](nlohmann::json& d) { d["T_tcp_cam"][0][0] = 2.0; },
       " (demo.json): field 'T_tcp_cam' rotation part is not orthonormal"},
      {"depth unit", [](nlohmann::json& d) { d["depth_unit_m"] = 0; },
       " (demo.json): field 'depth_unit_m' must be positive"},
      {"frames empty", [](nlohmann::json& d) { d["frames"] = nlohmann::json::array(); },
       " (demo.json): field 'frames' is empty; a demo needs at least one frame"},
      {"frame index", [](nlohmann::json& d) { d["frames"][1]["index"] = 5; },
       " frame 1 (demo.json): field 'index' is 5, expected 1 (frames must be listed in order from 0)"},
      {"gripper", [](nlohmann::json& d) { d["frames"][2]["gripper_command"] = "grab"; },
       " frame 2 (demo.json): field 'gripper_command' is \"grab\", expected \"open\" or \"close\""},
      {"width m", [](nlohmann::json& d) { d["frames"][0]["gripper_width_m"] = -0.01; },
       " frame 0 (demo.json): field 'gripper_width_m' must not be negative"},
      {"keyframe", [](nlohmann::json& d) { d["frames"][0]["keyframe"] = 1; },
       " frame 0 (demo.json): field 'keyframe' must be true or false"},
      {"part", [](nlohmann::json& d) { d["frames"][1]["part"] = ""; },
       " frame 1 (demo.json): field 'part' must not be empty"},
      {"pose last row", [](nlohmann::json& d) { d["frames"][1]["T_base_tcp"][3][0] = 1.0; },
       " frame 1 (demo.json): field 'T_base_tcp' last row must be [0, 0, 0, 1]"},
      {"pose number", [](nlohmann::json& d) { d["frames"][1]["T_base_tcp"][0][3] = "x"; },
       " frame 1 (demo.json): field 'T_base_tcp' must hold numbers only"},
  };
  const nlohmann::json good = readJson(dir_ / "demo.json");
  for (const ManifestCase& c : cases) {
    SCOPED_TRACE(c.label);
    nlohmann::json doc = good;
    c.corrupt(doc);
    writeJson(dir_ / "demo.json", doc);
    EXPECT_EQ(loadError(dir_), "demo '" + dir_.string() + "'" + c.expected);
  }
  writeJson(dir_ / "demo.json", good);
  EXPECT_EQ(loadError(dir_), "no error");
}

TEST_F(ServoDemoStore, ManifestOnlyLoadLeavesImagesEmptyAndFramesLoadOnDemand) {
  Demonstration header = loadDemonstrationManifest(dir_);
  ASSERT_EQ(header.frames.size(), 3u);
  EXPECT_TRUE(header.frames[1].rgb.empty());
  loadDemoFrameImages(dir_, header, 1);
  EXPECT_EQ(cv::norm(header.frames[1].rgb, demo_.frames[1].rgb, cv::NORM_INF), 0.0);
  EXPECT_THROW(loadDemoFrameImages(dir_, header, 3), DemoFormatError);
}

}  // namespace
}  // namespace servotree::servo
