// `servotree record --seeds ... --objects ...`: demonstration pools, run as a user would.
#include <gtest/gtest.h>

#include "cli_run.hpp"

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "servotree/servo/demo.hpp"
#include "servotree/servo/demo_set.hpp"

namespace fs = std::filesystem;

namespace {

using servotree::test::CliRun;

CliRun run(const std::string& arguments, const std::string& env = "") { return servotree::test::runCli(arguments, env); }

fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(SERVOTREE_BINARY_DIR) / "test_record_pool_tmp" / name;
  fs::remove_all(p);
  fs::create_directories(p.parent_path());
  return p;
}

std::string readFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// Small and fast: two seeds of one block at 64x64.
const std::string kPoolArgs = "record --scene shape_sorting --seeds 0-1 --objects circle --resolution 64x64";

// Each test records its own pool so that tests may run in parallel processes (ctest -j).
fs::path recordPool(const std::string& folder, const std::string& extra_args) {
  const fs::path p = scratch(folder);
  const CliRun r = run(kPoolArgs + " " + extra_args + " --out '" + p.string() + "'");
  EXPECT_EQ(r.status, 0) << r.output;
  return p;
}

nlohmann::json readIndex(const fs::path& pool) { return nlohmann::json::parse(readFile(pool / "index.json")); }

const nlohmann::json* indexEntry(const nlohmann::json& index, const std::string& name) {
  for (const auto& d : index.at("demos"))
    if (d.at("name") == name) return &d;
  return nullptr;
}

}  // namespace

TEST(RecordPool, SeedListsAreParsedInOrderWithoutRepeats) {
  const fs::path out = scratch("dry");
  CliRun r = run("record --seeds 3-5,1,4,8-8 --objects circle --dry-run --out '" + out.string() + "'");
  ASSERT_EQ(r.status, 0) << r.output;
  std::size_t at = 0;
  for (const char* name : {"circle_3 ", "circle_4 ", "circle_5 ", "circle_1 ", "circle_8 "}) {
    const std::size_t next = r.output.find(name, at);
    ASSERT_NE(next, std::string::npos) << name << " missing or out of order:\n" << r.output;
    at = next;
  }
  EXPECT_TRUE(contains(r.output, ": 5 demos, 0 kept, 5 to record")) << r.output;
  // "all" is the scene's blocks, seed-major.
  r = run("record --seeds 7,2 --objects all --dry-run --out '" + out.string() + "'");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_LT(r.output.find("square_7 "), r.output.find("triangle_7 ")) << r.output;
  EXPECT_LT(r.output.find("triangle_7 "), r.output.find("square_2 ")) << r.output;
  EXPECT_TRUE(contains(r.output, ": 6 demos, 0 kept, 6 to record")) << r.output;
  EXPECT_FALSE(fs::exists(out)) << "a dry run creates nothing";
}

TEST(RecordPool, MalformedSeedListsAreInvalidInput) {
  const fs::path out = scratch("bad_seeds");
  const std::pair<const char*, const char*> cases[] = {
      {"5-3", "range 5-3 runs backwards"},
      {"1,,2", "empty item"},
      {"", "empty (expected A-B"},
      {"a-b", "'a-b' is neither a seed N nor a range A-B"},
      {"-3", "'-3' is neither"},
      {"4-", "'4-' is neither"},
      {"1-2-3", "'1-2-3' is neither"},
      {"0-200000", "range 0-200000 has more than 100000 seeds"},
  };
  for (const auto& [seeds, message] : cases) {
    const CliRun r = run("record --seeds '" + std::string(seeds) + "' --out '" + out.string() + "'");
    EXPECT_EQ(r.status, 2) << seeds << ": " << r.output;
    EXPECT_TRUE(contains(r.output, "--seeds '" + std::string(seeds) + "': " + message)) << r.output;
  }
  CliRun r = run("record --seeds 0-1 -j 0 --out '" + out.string() + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(contains(r.output, "-j '0' is not a number of workers")) << r.output;
  r = run("record --seeds 0-1 --seed 3 --out '" + out.string() + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(contains(r.output, "--seed is for one demo")) << r.output;
  r = run("record --object square -j 2 --out '" + out.string() + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(contains(r.output, "-j needs --seeds")) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(RecordPool, AnUnknownObjectIsInvalidInputNamingIt) {
  const fs::path out = scratch("bad_object");
  const CliRun r = run("record --seeds 0-1 --objects square,hexagon --out '" + out.string() + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(contains(r.output, "no block 'hexagon' (blocks: square, circle, triangle)")) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(RecordPool, TwoWorkersRecordTheSameDemosAsOne) {
  const fs::path one = recordPool("workers_1", "-j 1");
  const fs::path two = scratch("workers_2");
  const CliRun r = run(kPoolArgs + " -j 2 --out '" + two.string() + "'");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "2/2 demos present (2 recorded, 0 kept)")) << r.output;
  for (const char* name : {"circle_0", "circle_1"}) {
    EXPECT_TRUE(contains(r.output, std::string(name) + "  ok")) << r.output;
    const std::string a = readFile(one / name / "demo.json"), b = readFile(two / name / "demo.json");
    ASSERT_FALSE(a.empty());
    EXPECT_EQ(a, b) << name << ": the manifest depends on the number of workers";
  }
  // The pool is a demo set: index.json and the lock file are not demos.
  const auto set = servotree::servo::DemoSet::load(two);
  EXPECT_EQ(set.size(), 2u);

  const nlohmann::json index = readIndex(two);
  EXPECT_EQ(index.at("format"), "servotree-demo-pool");
  EXPECT_EQ(index.at("scene"), "shape_sorting");
  EXPECT_EQ(index.at("resolution").at("width"), 64);
  EXPECT_EQ(index.at("resolution").at("height"), 64);
  EXPECT_EQ(index.at("demo_format_version"), servotree::servo::kDemoFormatVersion);
  EXPECT_EQ(index.at("summary").at("present"), 2);
  ASSERT_EQ(index.at("demos").size(), 2u);
  const auto* entry = indexEntry(index, "circle_1");
  ASSERT_NE(entry, nullptr);
  EXPECT_EQ(entry->at("object"), "circle");
  EXPECT_EQ(entry->at("seed"), 1);
  EXPECT_EQ(entry->at("status"), "ok");
  EXPECT_EQ(entry->at("kept"), false);
  EXPECT_EQ(entry->at("frames"), servotree::servo::loadDemonstrationManifest(two / "circle_1").frames.size());
  EXPECT_TRUE(entry->at("wall_s").is_number());
}

TEST(RecordPool, ARerunKeepsCompleteDemosAndRedoesBrokenOnes) {
  const fs::path pool = recordPool("rerun", "");
  const std::string manifest0 = readFile(pool / "circle_0" / "demo.json");
  const std::string manifest1 = readFile(pool / "circle_1" / "demo.json");
  ASSERT_FALSE(manifest0.empty());
  const std::string args = kPoolArgs + " --out '" + pool.string() + "'";
  auto stamp = [&pool](const std::string& name) {
    return std::make_pair(fs::last_write_time(pool / name / "demo.json"),
                          fs::last_write_time(pool / name / "rgb" / "000000.png"));
  };
  const auto first0 = stamp("circle_0"), first1 = stamp("circle_1");

  // Everything complete: nothing is recorded or touched.
  CliRun r = run(args);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "circle_0  kept")) << r.output;
  EXPECT_TRUE(contains(r.output, "circle_1  kept")) << r.output;
  EXPECT_TRUE(contains(r.output, "(0 recorded, 2 kept)")) << r.output;
  EXPECT_EQ(stamp("circle_0"), first0);
  EXPECT_EQ(stamp("circle_1"), first1);
  EXPECT_EQ(indexEntry(readIndex(pool), "circle_1")->at("kept"), true);
  // The wall time measured when it was recorded survives the rerun.
  EXPECT_TRUE(indexEntry(readIndex(pool), "circle_1")->at("wall_s").is_number());

  // A deleted demo, and what a crash during its save leaves behind.
  fs::remove_all(pool / "circle_1");
  fs::create_directories(pool / ".circle_1.tmp-1-2" / "rgb");
  r = run(args);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "circle_0  kept")) << r.output;
  EXPECT_TRUE(contains(r.output, "circle_1  ok")) << r.output;
  EXPECT_EQ(stamp("circle_0"), first0);
  EXPECT_FALSE(fs::exists(pool / ".circle_1.tmp-1-2"));
  EXPECT_EQ(readFile(pool / "circle_1" / "demo.json"), manifest1);
  const auto second1 = stamp("circle_1");

  // A corrupt manifest is redone; a missing image too.
  { std::ofstream(pool / "circle_0" / "demo.json") << "{ \"format\": \"servotree-de"; }
  r = run(args + " --dry-run");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "circle_0  object circle, seed 0: to record again")) << r.output;
  EXPECT_TRUE(contains(r.output, "circle_1  object circle, seed 1: kept")) << r.output;
  r = run(args);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "is not a complete demo")) << r.output;
  EXPECT_TRUE(contains(r.output, "circle_0  ok")) << r.output;
  EXPECT_TRUE(contains(r.output, "circle_1  kept")) << r.output;
  EXPECT_EQ(stamp("circle_1"), second1);
  EXPECT_EQ(readFile(pool / "circle_0" / "demo.json"), manifest0);
  const nlohmann::json index = readIndex(pool);
  EXPECT_EQ(index.at("summary").at("present"), 2);
  EXPECT_EQ(indexEntry(index, "circle_0")->at("kept"), false);
  EXPECT_EQ(indexEntry(index, "circle_1")->at("kept"), true);

  // A folder that is not a demo at all is never removed, and settings that differ are refused.
  fs::remove_all(pool / "circle_0");
  fs::create_directories(pool / "circle_0");
  { std::ofstream(pool / "circle_0" / "notes.txt") << "mine\n"; }
  r = run(args);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "circle_0 exists and is not a demo folder")) << r.output;
  EXPECT_TRUE(fs::exists(pool / "circle_0" / "notes.txt"));
  r = run("record --seeds 0-1 --objects circle --resolution 96x96 --out '" + pool.string() + "'");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "this pool holds scene 'shape_sorting' at 64x64")) << r.output;
}

TEST(RecordPool, AFailedExpertEpisodeWritesNoDemoAndExitsOne) {
  // A square far too heavy for the gripper's 40 N (docs/sim.md: 8 kg slips out).
  std::string scene = readFile(fs::path(SERVOTREE_SOURCE_DIR) / "sim" / "scenes" / "shape_sorting.json");
  const std::string light = "\"mass_kg\": 0.05";
  ASSERT_NE(scene.find(light), std::string::npos);
  scene.replace(scene.find(light), light.size(), "\"mass_kg\": 8.0");
  const fs::path scene_file = scratch("heavy_square.json");
  { std::ofstream(scene_file) << scene; }
  const fs::path pool = scratch("failed");
  const CliRun r = run("record --scene '" + scene_file.string() + "' --seeds 0 --objects square,circle -j 2 "
                       "--resolution 64x64 --out '" + pool.string() + "'");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "square_0  expert failed: ")) << r.output;
  EXPECT_TRUE(contains(r.output, "circle_0  ok")) << r.output;
  EXPECT_FALSE(fs::exists(pool / "square_0"));
  EXPECT_TRUE(fs::exists(pool / "circle_0" / "demo.json"));
  const nlohmann::json index = readIndex(pool);
  const auto* square = indexEntry(index, "square_0");
  ASSERT_NE(square, nullptr);
  EXPECT_EQ(square->at("status"), "expert_failed");
  EXPECT_FALSE(square->at("reason").get<std::string>().empty());
  EXPECT_EQ(index.at("summary").at("expert_failed"), 1);
  EXPECT_EQ(index.at("summary").at("present"), 1);
}
