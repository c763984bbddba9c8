// Demonstration pools as library pieces (the end-to-end runs are tests/sim/test_record_pool.cpp):
// the object list and the jobs' order, what a job's folder holds, the index written and read
// back, and the lock that lets one run at a time write a pool.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../servo/support/small_demo.hpp"
#include "servotree/sim_servo/pool_folders.hpp"
#include "servotree/sim_servo/pool_index.hpp"
#include "servotree/sim_servo/pool_plan.hpp"
#include "sim_test_util.hpp"

using namespace servotree;
using namespace servotree::sim_servo;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(SERVOTREE_BINARY_DIR) / "test_pools_tmp" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

const PoolSettings kSettings{"shape_sorting", 32, 24, false};

// A small demo that the pool's job `job` would have recorded (tiny random images).
void saveDemoOf(const PoolJob& job, const fs::path& dir, int frames = 3) {
  servo::Demonstration demo = servo::testing::makeSmallDemo(7, frames, kSettings.width_px, kSettings.height_px);
  demo.task = kSettings.scene;
  demo.scene_seed = job.seed;
  demo.target_object = job.object;
  servo::saveDemonstration(demo, dir);
}

}  // namespace

TEST(PoolPlan, ObjectListsAreTheScenesBlocksOrNamesWithoutRepeats) {
  const sim::SceneSpec scene = sim::test::shippedScene("shape_sorting");
  std::vector<std::string> objects;
  std::string error;
  ASSERT_TRUE(parseObjectList("all", scene, objects, error));
  EXPECT_EQ(objects, (std::vector<std::string>{"square", "circle", "triangle"}));
  EXPECT_EQ(allBlocks(scene), objects);
  ASSERT_TRUE(parseObjectList("triangle,square,triangle", scene, objects, error));
  EXPECT_EQ(objects, (std::vector<std::string>{"triangle", "square"}));
  EXPECT_FALSE(parseObjectList("square,hexagon", scene, objects, error));
  EXPECT_NE(error.find("no block 'hexagon' (blocks: square, circle, triangle)"), std::string::npos) << error;
  for (const char* text : {"", "square,", ",circle"}) {
    EXPECT_FALSE(parseObjectList(text, scene, objects, error)) << text;
    EXPECT_NE(error.find("empty item"), std::string::npos) << text << ": " << error;
  }
}

TEST(PoolPlan, JobsAreSeedMajorAndNamedObjectSeed) {
  const std::vector<PoolJob> jobs = makeJobs({7, 2}, {"square", "circle"});
  ASSERT_EQ(jobs.size(), 4u);
  const char* names[] = {"square_7", "circle_7", "square_2", "circle_2"};
  for (std::size_t i = 0; i < jobs.size(); ++i) EXPECT_EQ(jobs[i].name, names[i]);
  EXPECT_EQ(jobs[1].object, "circle");
  EXPECT_EQ(jobs[2].seed, 2u);
  EXPECT_TRUE(makeJobs({}, {"square"}).empty());
}

TEST(PoolFolders, AFolderIsAbsentCompleteBrokenOrInTheWay) {
  const fs::path pool = scratch("folders");
  const PoolJob job{"circle_3", "circle", 3};
  EXPECT_EQ(inspectDemoFolder(pool / job.name, job, kSettings).state, FolderState::kAbsent);

  saveDemoOf(job, pool / job.name);
  FolderCheck c = inspectDemoFolder(pool / job.name, job, kSettings);
  EXPECT_EQ(c.state, FolderState::kComplete) << c.why;
  EXPECT_EQ(c.frames, 3u);
  EXPECT_EQ(c.format_version, servo::kDemoFormatVersion);
  EXPECT_TRUE(poolIsComplete(pool, {job}, kSettings));

  // Another seed's demo, another resolution: never touched.
  c = inspectDemoFolder(pool / job.name, {"circle_3", "circle", 4}, kSettings);
  EXPECT_EQ(c.state, FolderState::kConflict);
  EXPECT_NE(c.why.find("holds a demo of 'circle', seed 3"), std::string::npos) << c.why;
  c = inspectDemoFolder(pool / job.name, job, {"shape_sorting", 64, 64, false});
  EXPECT_EQ(c.state, FolderState::kConflict);
  EXPECT_EQ(c.why, "was recorded at 32x24, this run asks for 64x64");

  // A missing image, a corrupt manifest, an empty folder: demo folders to redo.
  fs::remove(pool / job.name / "mask" / "000002.png");
  c = inspectDemoFolder(pool / job.name, job, kSettings);
  EXPECT_EQ(c.state, FolderState::kBroken);
  EXPECT_EQ(c.why, "frame 2: mask/000002.png is missing or empty");
  EXPECT_FALSE(poolIsComplete(pool, {job}, kSettings));
  { std::ofstream(pool / job.name / "demo.json") << "{ \"format\": \"servotree-de"; }
  EXPECT_EQ(inspectDemoFolder(pool / job.name, job, kSettings).state, FolderState::kBroken);
  fs::create_directories(pool / "empty");
  EXPECT_EQ(inspectDemoFolder(pool / "empty", job, kSettings).state, FolderState::kBroken);

  // A person's own folder, a file: in the way.
  fs::create_directories(pool / "mine");
  { std::ofstream(pool / "mine" / "notes.txt") << "mine\n"; }
  c = inspectDemoFolder(pool / "mine", job, kSettings);
  EXPECT_EQ(c.state, FolderState::kConflict);
  EXPECT_EQ(c.why, "exists and is not a demo folder");
  { std::ofstream(pool / "file") << "x"; }
  c = inspectDemoFolder(pool / "file", job, kSettings);
  EXPECT_EQ(c.state, FolderState::kConflict);
  EXPECT_EQ(c.why, "exists and is not a folder");
}

TEST(PoolFolders, StaleTemporariesOfANameAreRemoved) {
  const fs::path pool = scratch("temporaries");
  fs::create_directories(pool / ".circle_1.tmp-1-2" / "rgb");
  { std::ofstream(pool / ".index.json.tmp-99") << "{"; }
  fs::create_directories(pool / ".circle_10.keep");
  EXPECT_EQ(removeStaleTemporaries(pool, "circle_1"), 1);
  EXPECT_EQ(removeStaleTemporaries(pool, "index.json"), 1);
  EXPECT_FALSE(fs::exists(pool / ".circle_1.tmp-1-2"));
  EXPECT_FALSE(fs::exists(pool / ".index.json.tmp-99"));
  EXPECT_TRUE(fs::exists(pool / ".circle_10.keep"));
}

TEST(PoolFolders, TheLockRefusesASecondHolderUntilTheFirstLetsGo) {
  const fs::path pool = scratch("lock");
  {
    const PoolLock first(pool);
    ASSERT_TRUE(first.held()) << first.error();
    const PoolLock second(pool);
    EXPECT_FALSE(second.held());
    EXPECT_NE(second.error().find("another `servotree record` is writing " + pool.string()), std::string::npos)
        << second.error();
  }
  const PoolLock again(pool);
  EXPECT_TRUE(again.held()) << again.error();
  const PoolLock nowhere(pool / "missing");
  EXPECT_FALSE(nowhere.held());
  EXPECT_NE(nowhere.error().find("cannot create"), std::string::npos) << nowhere.error();
}

TEST(PoolIndex, WrittenAndReadBack) {
  const fs::path pool = scratch("index");
  EXPECT_FALSE(readIndex(pool).has_value());
  const sim::SceneSpec scene = sim::test::shippedScene("shape_sorting");
  const PoolSettings settings{"shape_sorting", 64, 48, true};
  std::vector<IndexEntry> entries(3);
  entries[0] = {{"circle_1", "circle", 1}, {}};
  entries[0].result.status = JobStatus::kExpertFailed;
  entries[0].result.reason = "lift: block slipped out of the gripper";
  entries[0].result.frames = 107;
  entries[0].result.wall_s = 1.23456;
  entries[1] = {{"square_1", "square", 1}, {}};
  entries[1].result.status = JobStatus::kOk;
  entries[1].result.kept = true;
  entries[1].result.frames = 222;
  entries[1].result.sim_time_s = 11.1;
  entries[1].result.format_version = 2;
  entries[2] = {{"triangle_0", "triangle", 0}, {}};  // pending
  writeIndex(pool, settings, scene, entries);
  EXPECT_EQ(indexPath(pool), pool / "index.json");

  const std::optional<PoolIndex> index = readIndex(pool);
  ASSERT_TRUE(index.has_value());
  EXPECT_EQ(index->settings, settings);
  ASSERT_EQ(index->entries.size(), 3u);
  // Seed-major, in the scene's block order.
  EXPECT_EQ(index->entries[0].job.name, "triangle_0");
  EXPECT_EQ(index->entries[1].job.name, "square_1");
  EXPECT_EQ(index->entries[2].job.name, "circle_1");
  const JobResult& failed = index->entries[2].result;
  EXPECT_EQ(failed.status, JobStatus::kExpertFailed);
  EXPECT_EQ(failed.reason, entries[0].result.reason);
  EXPECT_EQ(failed.frames, 107u);
  EXPECT_EQ(failed.wall_s, 1.235);  // to the millisecond
  EXPECT_FALSE(failed.sim_time_s.has_value());
  EXPECT_EQ(failed.format_version, 0);
  const JobResult& kept = index->entries[1].result;
  EXPECT_EQ(kept.status, JobStatus::kOk);
  EXPECT_TRUE(kept.kept);
  EXPECT_EQ(kept.sim_time_s, 11.1);
  EXPECT_EQ(kept.format_version, 2);
  EXPECT_EQ(index->entries[0].result.status, JobStatus::kPending);
  EXPECT_EQ(index->entries[0].job.seed, 0u);
}

TEST(PoolIndex, AnIndexThatIsNotOneIsRefusedNamingTheFile) {
  const fs::path pool = scratch("bad_index");
  for (const char* text : {"{ \"format\": \"servotree-demo-po", "[1, 2]", "{\"format\": \"something-else\"}",
                           "{\"format\": \"servotree-demo-pool\", \"scene\": \"shape_sorting\"}"}) {
    { std::ofstream(pool / "index.json") << text; }
    try {
      readIndex(pool);
      ADD_FAILURE() << "read as an index: " << text;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find((pool / "index.json").string() + ": "), std::string::npos) << e.what();
    }
  }
}

TEST(PoolIndex, AResultLineRoundTrips) {
  JobResult r;
  r.status = JobStatus::kError;
  r.reason = "two\tlines\nof \"reason\"";
  r.frames = 5;
  r.wall_s = 2.5;
  JobResult back;
  const std::string line = resultLine(r);
  EXPECT_EQ(line.find('\n'), line.size() - 1) << line;
  ASSERT_TRUE(parseResultLine(line, back));
  EXPECT_EQ(back.status, JobStatus::kError);
  EXPECT_EQ(back.reason, r.reason);
  EXPECT_EQ(back.frames, 5u);
  EXPECT_EQ(back.wall_s, 2.5);
  EXPECT_FALSE(back.sim_time_s.has_value());
  EXPECT_FALSE(parseResultLine("", back));
  EXPECT_FALSE(parseResultLine("3\t1\t0", back));
}
