// The results folder (claimed for one evaluation, resumed only by it), the episode records in it
// and the merge of shards.
#include <gtest/gtest.h>

#include "records.hpp"
#include "servotree/eval/episode_record.hpp"
#include "servotree/eval/merge.hpp"
#include "servotree/eval/results_folder.hpp"

namespace {

using namespace servotree;
namespace fs = std::filesystem;

TEST(EpisodeRecord, IsReadBackOnlyWhenWholeAndOfItsEpisode) {
  const fs::path dir = eval_test::scratch("records");
  const nlohmann::json e = eval_test::episodes()[0];  // seed 1 of a
  EXPECT_EQ(eval::episodeFile(dir, "a", 1), dir / "episodes" / "a" / "1.json");
  EXPECT_TRUE(eval::readEpisode(dir, "a", 1).is_null());
  eval::writeEpisode(dir, "a", 1, e);
  EXPECT_EQ(eval_test::readText(eval::episodeFile(dir, "a", 1)), e.dump(1) + "\n");
  EXPECT_EQ(eval::readEpisode(dir, "a", 1), e);
  fs::create_directories(dir / "episodes" / "b");
  fs::copy_file(eval::episodeFile(dir, "a", 1), eval::episodeFile(dir, "b", 1));
  EXPECT_TRUE(eval::readEpisode(dir, "b", 1).is_null());  // a's record under b's name
  std::ofstream(eval::episodeFile(dir, "a", 2)) << e.dump().substr(0, 40);
  EXPECT_TRUE(eval::readEpisode(dir, "a", 2).is_null());  // half a file

  std::size_t missing = 0;
  const std::vector<nlohmann::json> found = eval::finishedEpisodes(dir, eval_test::config(), missing);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0], e);
  EXPECT_EQ(missing, 5u);
}

TEST(ResultsFolder, IsClaimedByOneEvaluationOnly) {
  const fs::path dir = eval_test::scratch("folder") / "results";
  eval::EvalConfig config = eval_test::config();
  std::string error;
  ASSERT_TRUE(eval::claimFolder(dir, config, error)) << error;
  EXPECT_EQ(eval_test::readText(dir / "config.json"), config.toJson().dump(2) + "\n");
  ASSERT_TRUE(eval::readConfig(dir, error)) << error;
  EXPECT_EQ(eval::readConfig(dir, error)->toJson(), config.toJson());
  EXPECT_TRUE(eval::claimFolder(dir, config, error)) << error;  // the same evaluation resumes

  eval::EvalConfig other = config;
  other.seeds = {1, 2};
  other.vary = {"light"};
  EXPECT_FALSE(eval::claimFolder(dir, other, error));
  EXPECT_EQ(error, dir.string() + " holds the results of another evaluation (it differs in: seeds, vary); give "
                                  "another --out, or remove the folder to start over");
  other = config;
  other.shard = {1, 2};
  EXPECT_FALSE(eval::claimFolder(dir, other, error));
  EXPECT_NE(error.find("(it differs in: shard)"), std::string::npos) << error;

  const fs::path busy = eval_test::scratch("folder_busy");
  std::ofstream(busy / "notes.txt") << "not an evaluation";
  EXPECT_FALSE(eval::claimFolder(busy, config, error));
  EXPECT_EQ(error, "--out " + busy.string() + ": the folder is not empty and holds no evaluation (no config.json); "
                   "give an empty or new folder");
  EXPECT_FALSE(eval::claimFolder(busy / "notes.txt", config, error));
  EXPECT_EQ(error, "--out " + (busy / "notes.txt").string() + ": not a folder");

  EXPECT_FALSE(eval::readConfig(busy, error));
  EXPECT_EQ(error, (busy / "config.json").string() + ": missing; not an evaluation folder");
  std::ofstream(busy / "config.json") << "{ not json";
  EXPECT_FALSE(eval::readConfig(busy, error));
  EXPECT_EQ(error, (busy / "config.json").string() + ": not JSON");
  EXPECT_FALSE(eval::claimFolder(busy, config, error));
  EXPECT_EQ(error, (busy / "config.json").string() + ": not JSON");
}

// The hand-made evaluation's six episodes (b's seed 3 too) split into shards 1/2 and 2/2.
struct TwoShards {
  std::vector<std::string> dirs;
  eval::EvalConfig whole = eval_test::config();
  std::vector<nlohmann::json> episodes = eval_test::episodes();

  explicit TwoShards(const std::string& name) {
    episodes.push_back(eval_test::episode(3, "b", {eval_test::step(1, "inserted", "cube", "cube", 9)}, 1));
    for (int index = 1; index <= 2; ++index) {
      const fs::path dir = eval_test::scratch(name + "_" + std::to_string(index));
      eval::EvalConfig shard = whole;
      shard.shard = {index, 2};
      std::string error;
      EXPECT_TRUE(eval::claimFolder(dir, shard, error)) << error;
      for (const auto& [seed, variant] : shard.shardEpisodes())
        for (const nlohmann::json& e : episodes)
          if (e["seed"] == seed && e["variant"] == whole.variants[std::size_t(variant)].name)
            eval::writeEpisode(dir, e["variant"], seed, e);
      dirs.push_back(dir.string());
    }
  }
};

TEST(Merge, JoinsShardsIntoTheWholeEvaluation) {
  const TwoShards two("merge");
  eval::Shards shards;
  std::string error;
  ASSERT_TRUE(eval::readShards(two.dirs, shards, error)) << error;
  EXPECT_EQ(shards.count(), 2);
  EXPECT_EQ(shards.configs.size(), 2u);
  EXPECT_EQ(shards.merged.toJson(), two.whole.toJson());  // shard 1/1
  const fs::path out = eval_test::scratch("merged");
  ASSERT_TRUE(eval::claimFolder(out, shards.merged, error)) << error;
  eval::copyEpisodes(shards, out);
  std::size_t missing = 0;
  const std::vector<nlohmann::json> merged = eval::finishedEpisodes(out, two.whole, missing);
  EXPECT_EQ(missing, 0u);
  EXPECT_EQ(merged.size(), 6u);
  for (const nlohmann::json& e : merged)
    EXPECT_EQ(eval_test::readText(eval::episodeFile(out, e["variant"], e["seed"])),
              eval_test::readText(eval::episodeFile(e["variant"] == "a" ? two.dirs[0] : two.dirs[1],  // shard 1: a
                                                    e["variant"], e["seed"])));

  ASSERT_TRUE(eval::readShards({two.dirs[1]}, shards, error)) << error;  // fewer than N: the caller warns
  EXPECT_EQ(shards.count(), 2);
  EXPECT_EQ(shards.configs.size(), 1u);
}

TEST(Merge, RefusesShardsThatDoNotMakeOneEvaluation) {
  const TwoShards two("merge_bad");
  eval::Shards shards;
  std::string error;
  EXPECT_FALSE(eval::readShards({two.dirs[0], two.dirs[0]}, shards, error));
  EXPECT_EQ(error, "shard 1 is given twice (" + two.dirs[0] + ")");

  EXPECT_FALSE(eval::readShards({two.dirs[0], "/nonexistent/shard"}, shards, error));
  EXPECT_EQ(error, "/nonexistent/shard/config.json: missing; not an evaluation folder");

  const fs::path third = eval_test::scratch("merge_bad_3");
  eval::EvalConfig of_three = two.whole;
  of_three.shard = {3, 3};
  ASSERT_TRUE(eval::claimFolder(third, of_three, error)) << error;
  EXPECT_FALSE(eval::readShards({two.dirs[0], third.string()}, shards, error));
  EXPECT_EQ(error, third.string() + " is shard 3/3, " + two.dirs[0] + " one of 2");

  const fs::path other = eval_test::scratch("merge_bad_other");
  eval::EvalConfig more_seeds = two.whole;
  more_seeds.seeds.push_back(4);
  more_seeds.shard = {2, 2};
  ASSERT_TRUE(eval::claimFolder(other, more_seeds, error)) << error;
  EXPECT_FALSE(eval::readShards({two.dirs[0], other.string()}, shards, error));
  EXPECT_EQ(error, other.string() + " is a shard of another evaluation than " + two.dirs[0] +
                       " (they differ in: seeds)");

  fs::remove(eval::episodeFile(two.dirs[1], "b", 3));
  EXPECT_FALSE(eval::readShards(two.dirs, shards, error));
  EXPECT_EQ(error, two.dirs[1] + " has 1 unfinished episode(s); rerun its eval command first");
}

}  // namespace
