// `servotree eval` end to end on the simulated robot: a small evaluation (two seeds, two
// variants, a one-step tree) with a pool of one scene recorded once by a CTest fixture. The
// results must not depend on -j, on sharding or on an interruption, the summary must be a count
// over the rows, and bad input must be refused with a clear message.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_run.hpp"
#include "eval/eval_test_util.hpp"

namespace fs = std::filesystem;

namespace {

using servotree::eval_tests::readText;
using servotree::eval_tests::rowsWithoutWallTime;
using servotree::test::CliRun;

CliRun cli(const std::string& arguments) { return servotree::test::runCli(arguments); }

fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(SERVOTREE_BINARY_DIR) / "test_eval_tmp" / name;
  fs::remove_all(p);
  fs::create_directories(p.parent_path());
  return p;
}

const std::string kTree = std::string(SERVOTREE_SOURCE_DIR) + "/tests/cli/eval/one_block.xml";
const std::string kPool = EVAL_TEST_POOL;  // every block of scene 3, recorded by the fixture

// Scene 3 is the pool's own: an episode there with its own demo selected is a known success, the
// reference these tests check the figures against. Scoring it needs --allow-demo-scenes.
std::string evalArgs(const fs::path& out, const std::string& seeds = "3-4") {
  return "eval --tree '" + kTree + "' --scene shape_sorting --seeds " + seeds + " --demos '" + kPool + "' --out '" +
         out.string() + "' --variant rep:distance=reprojection --variant rnd:distance=random --allow-demo-scenes";
}



nlohmann::json variantsOf(const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  return nlohmann::json::parse(in)["variants"];
}

std::vector<nlohmann::json> rowsOf(const fs::path& dir) {
  std::ifstream in(dir / "steps.jsonl");
  std::vector<nlohmann::json> rows;
  for (std::string line; std::getline(in, line);) rows.push_back(nlohmann::json::parse(line));
  return rows;
}

// Starts an evaluation as a child process (its output to a log) without waiting for it.
pid_t startEval(const std::string& arguments, const fs::path& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string command = "exec '" + std::string(SERVOTREE_EXE) + "' " + arguments + " > '" + log.string() + "' 2>&1";
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

}  // namespace

TEST(Eval, WritesRowsSummaryAndPlotsWhoseFiguresAreCountsOverTheRows) {
  const fs::path out = scratch("reference");
  const CliRun r = cli(evalArgs(out) + " -j 2");
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* f : {"config.json", "steps.csv", "steps.jsonl", "summary.md", "summary.json", "success.png",
                        "failures.png", "servo_steps.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const std::vector<nlohmann::json> rows = rowsOf(out);
  ASSERT_GE(rows.size(), 4u);  // one step per episode of this tree, 2 seeds x 2 variants
  std::map<std::string, std::pair<int, int>> counted;  // variant -> (first-block successes, episodes)
  std::set<std::string> episodes;
  for (const nlohmann::json& row : rows) {
    for (const char* column : {"seed", "variant", "step", "in_hand", "selected_demo", "selected_block", "candidates",
                               "servo_steps", "failed_node", "reason", "verdict", "cause", "wall_s"})
      EXPECT_TRUE(row.contains(column)) << column << " in " << row.dump();
    EXPECT_EQ(row["candidates"].size(), 3u) << row.dump();  // the pool of scene 3: three demos
    const std::set<std::string> verdicts = {"inserted", "jammed", "wrong_hole", "dropped", "not_grasped", "out_of_time"};
    EXPECT_TRUE(verdicts.count(row["verdict"])) << row.dump();
    EXPECT_EQ(row["cause"] == "", row["verdict"] == "inserted") << row.dump();  // a cause for every failed step
    const std::string v = row["variant"];
    if (row["step"] == 1) {
      counted[v].first += row["verdict"] == "inserted";
      ++counted[v].second;
    }
    episodes.insert(v + "/" + row["seed"].dump());
  }
  EXPECT_EQ(episodes.size(), 4u);
  // The scene of the pool itself, with its own demo selected by reprojection: the block goes in.
  for (const nlohmann::json& row : rows)
    if (row["variant"] == "rep" && row["seed"] == 3) {
      EXPECT_EQ(row["selected_block"], row["in_hand"]) << row.dump();
      EXPECT_EQ(row["verdict"], "inserted") << row.dump();
    }
  const nlohmann::json variants = variantsOf(out);
  ASSERT_EQ(variants.size(), 2u);
  for (const nlohmann::json& v : variants) {
    const auto [first, n] = counted[v["name"].get<std::string>()];
    EXPECT_EQ(v["episodes"], n);
    EXPECT_EQ(v["first_block"]["successes"], first);
    long failed = 0;
    for (const auto& [cause, count] : v["causes"].items()) failed += count.get<long>();
    EXPECT_EQ(failed, v["steps"].get<long>() - v["verdicts"]["inserted"].get<long>());
    EXPECT_LE(v["first_block"]["wilson95_low"].get<double>(), v["first_block"]["rate"].get<double>());
    EXPECT_GE(v["first_block"]["wilson95_high"].get<double>(), v["first_block"]["rate"].get<double>());
  }
  EXPECT_NE(readText(out / "summary.md").find("| rep | 2 |"), std::string::npos) << readText(out / "summary.md");
  EXPECT_NE(readText(out / "summary.md").find("**Not an honest figure:** 3 demo(s) of the pool come from scenes scored"),
            std::string::npos) << readText(out / "summary.md");
  {
    std::ifstream in(out / "summary.json");
    const nlohmann::json protocol = nlohmann::json::parse(in)["protocol"];
    EXPECT_EQ(protocol["honest"], false);
    EXPECT_EQ(protocol["demos_from_evaluated_scenes"].size(), 3u) << protocol.dump();
  }

  // The time split: every episode's stages measured, none negative, and together its total.
  std::ifstream summary_file(out / "summary.json");
  const nlohmann::json split = nlohmann::json::parse(summary_file)["timing"]["episode_split_s_mean"];
  EXPECT_EQ(split["episodes"], 4) << split.dump();
  double parts_s = 0;
  for (const char* stage : {"setup", "physics", "rendering", "flow", "fit", "ranking", "other"}) {
    ASSERT_TRUE(split.contains(stage)) << stage << " in " << split.dump();
    EXPECT_GE(split[stage].get<double>(), 0.0) << stage;
    parts_s += split[stage].get<double>();
  }
  for (const char* stage : {"physics", "rendering", "flow", "fit", "ranking"})
    EXPECT_GT(split[stage].get<double>(), 0.0) << stage << " was never timed: " << split.dump();
  EXPECT_NEAR(parts_s, split["total"].get<double>(), 1e-6 + 0.01 * split["total"].get<double>()) << split.dump();

  // -j 1 gives the same rows and figures as -j 2.
  const fs::path serial = scratch("serial");
  const CliRun s = cli(evalArgs(serial) + " -j 1");
  ASSERT_EQ(s.status, 0) << s.output;
  EXPECT_EQ(rowsWithoutWallTime(serial), rowsWithoutWallTime(out));
  EXPECT_EQ(variantsOf(serial), variantsOf(out));

  // Two shards merged are the unsharded run; a shard given twice is refused.
  const fs::path one = scratch("shard1"), two = scratch("shard2"), merged = scratch("merged");
  ASSERT_EQ(cli(evalArgs(one) + " --shard 1/2").status, 0);
  ASSERT_EQ(cli(evalArgs(two) + " --shard 2/2").status, 0);
  const CliRun m = cli("eval merge '" + one.string() + "' '" + two.string() + "' --out '" + merged.string() + "'");
  ASSERT_EQ(m.status, 0) << m.output;
  EXPECT_EQ(rowsWithoutWallTime(merged), rowsWithoutWallTime(out));
  EXPECT_EQ(variantsOf(merged), variantsOf(out));
  const CliRun twice = cli("eval merge '" + one.string() + "' '" + one.string() + "' --out '" + scratch("m2").string() + "'");
  EXPECT_EQ(twice.status, 2) << twice.output;
  EXPECT_NE(twice.output.find("given twice"), std::string::npos) << twice.output;

  // Killed after its first finished episode, the run goes on where it stopped: the finished
  // episode is kept as it was, what the kill left half-done is never read, the result is the same.
  const fs::path resumed = scratch("resumed");
  const pid_t pid = startEval(evalArgs(resumed) + " -j 1", scratch("resumed.log"));
  ASSERT_GT(pid, 0);
  fs::path first_done;
  while (first_done.empty()) {
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, WNOHANG), 0) << "the evaluation ended before it could be killed: "
                                                 << readText(scratch("resumed.log").string() + "");
    if (fs::exists(resumed / "episodes"))
      for (const auto& entry : fs::recursive_directory_iterator(resumed / "episodes"))
        if (entry.is_regular_file() && entry.path().extension() == ".json" && entry.path().filename().string()[0] != '.')
          first_done = entry.path();
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
  const std::string kept = readText(first_done);
  std::ofstream(resumed / "tmp" / "rnd_4.json") << "{\"scene\": \"shape_sorting\", \"steps\": [";  // as a kill leaves it
  const CliRun again = cli(evalArgs(resumed) + " -j 1");
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_NE(again.output.find("already done, kept"), std::string::npos) << again.output;
  EXPECT_EQ(readText(first_done), kept);
  EXPECT_EQ(rowsWithoutWallTime(resumed), rowsWithoutWallTime(out));
  EXPECT_EQ(variantsOf(resumed), variantsOf(out));
}

TEST(Eval, RefusesAPoolRecordedInAnEvaluatedScene) {
  const fs::path out = scratch("protocol");
  const CliRun r = cli("eval --tree '" + kTree + "' --scene shape_sorting --seeds 1-3 --demos '" + kPool + "' --out '" +
                       out.string() + "'");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("3 demo(s) of the pool come from scenes this evaluation scores: "), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("(seed 3)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--allow-demo-scenes"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out / "config.json"));  // nothing started
}

TEST(Eval, MergeRefusesShardsOfDifferentEvaluations) {
  const fs::path a = scratch("mismatch_a"), b = scratch("mismatch_b");
  ASSERT_EQ(cli(evalArgs(a, "3") + " --shard 1/2").status, 0);
  // Another seed list: not a shard of the same evaluation.
  ASSERT_EQ(cli(evalArgs(b, "4") + " --shard 2/2").status, 0);
  const CliRun m = cli("eval merge '" + a.string() + "' '" + b.string() + "' --out '" + scratch("mismatch_m").string() + "'");
  EXPECT_EQ(m.status, 2) << m.output;
  EXPECT_NE(m.output.find("another evaluation"), std::string::npos) << m.output;
  EXPECT_NE(m.output.find("seeds"), std::string::npos) << m.output;

  // An output folder holding another evaluation is refused before anything runs; a variation
  // of the live scenes makes another evaluation too.
  const CliRun other = cli(evalArgs(a, "3-4") + " --shard 1/2");
  EXPECT_EQ(other.status, 2) << other.output;
  EXPECT_NE(other.output.find("holds the results of another evaluation"), std::string::npos) << other.output;
  EXPECT_NE(other.output.find("seeds"), std::string::npos) << other.output;
  const CliRun varied = cli(evalArgs(a, "3") + " --shard 1/2 --vary light");
  EXPECT_EQ(varied.status, 2) << varied.output;
  EXPECT_NE(varied.output.find("vary"), std::string::npos) << varied.output;
  const CliRun balanced = cli(evalArgs(a, "3") + " --shard 1/2 --colour-balance grey_world");
  EXPECT_EQ(balanced.status, 2) << balanced.output;
  EXPECT_NE(balanced.output.find("colour_balance"), std::string::npos) << balanced.output;
}

TEST(Eval, BadInputIsExitStatusTwoWithTheReason) {
  const fs::path out = scratch("bad");
  const CliRun range = cli(evalArgs(out, "9-3"));
  EXPECT_EQ(range.status, 2) << range.output;
  EXPECT_NE(range.output.find("9-3"), std::string::npos) << range.output;
  const CliRun word = cli(evalArgs(out, "three"));
  EXPECT_EQ(word.status, 2) << word.output;

  const CliRun key = cli(evalArgs(out) + " --variant typo:distnce=random");
  EXPECT_EQ(key.status, 2) << key.output;
  EXPECT_NE(key.output.find("'distnce'"), std::string::npos) << key.output;
  EXPECT_NE(key.output.find("distance"), std::string::npos) << key.output;  // the keys it does read

  const CliRun tree = cli("eval --tree /nonexistent/tree.xml --scene shape_sorting --seeds 3 --demos '" + kPool +
                          "' --out '" + out.string() + "'");
  EXPECT_EQ(tree.status, 2) << tree.output;
  EXPECT_NE(tree.output.find("/nonexistent/tree.xml"), std::string::npos) << tree.output;

  const CliRun vary = cli(evalArgs(out) + " --vary recolur:0.5");
  EXPECT_EQ(vary.status, 2) << vary.output;
  EXPECT_NE(vary.output.find("recolur"), std::string::npos) << vary.output;
  const CliRun noise = cli(evalArgs(out) + " --depth-noise loud");
  EXPECT_EQ(noise.status, 2) << noise.output;
  EXPECT_NE(noise.output.find("loud"), std::string::npos) << noise.output;
  const CliRun balance = cli(evalArgs(out) + " --colour-balance gray");
  EXPECT_EQ(balance.status, 2) << balance.output;
  EXPECT_NE(balance.output.find("expected off or grey_world"), std::string::npos) << balance.output;

  const CliRun shard = cli(evalArgs(out) + " --shard 3/2");
  EXPECT_EQ(shard.status, 2) << shard.output;
  EXPECT_NE(shard.output.find("3/2"), std::string::npos) << shard.output;

  fs::create_directories(out);
  std::ofstream(out / "notes.txt") << "not an evaluation";
  const CliRun folder = cli(evalArgs(out));
  EXPECT_EQ(folder.status, 2) << folder.output;
  EXPECT_NE(folder.output.find("no config.json"), std::string::npos) << folder.output;
  EXPECT_FALSE(fs::exists(out / "episodes"));
}
