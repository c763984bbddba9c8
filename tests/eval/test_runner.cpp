// The runner and its progress line, with a stand-in for `servotree run`: a shell script that
// writes a result (or fails as a real episode may) for the arguments the runner gives it.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <chrono>
#include <fstream>

#include "records.hpp"
#include "servotree/eval/episode_record.hpp"
#include "servotree/eval/progress.hpp"
#include "servotree/eval/runner.hpp"

namespace {

using namespace servotree;
namespace fs = std::filesystem;

TEST(Progress, CountsSuccessPerVariantAndTheRateOfTheEpisodesRun) {
  eval::EvalConfig config = eval_test::config();
  config.seeds = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};  // 20 episodes
  eval::Progress progress(config, 20);
  const std::vector<nlohmann::json> episodes = eval_test::episodes();  // a1 all, b1 none, a2 not first, ...
  progress.kept(0, episodes[0]["result"]);
  EXPECT_EQ(progress.text(30.0), "eval: 1/20 episodes | a first 1/1 all 1/1 | b first 0/0 all 0/0, 30 s so far");
  progress.ran(1, episodes[1]["result"]);
  progress.ran(0, episodes[2]["result"]);
  EXPECT_EQ(progress.text(60.0), "eval: 3/20 episodes | a first 1/2 all 1/2 | b first 0/1 all 0/1, "
                                 "2.0 episodes/min, about 8 min 30 s left");
}

// The stand-in: seed 12 is killed by a signal, seed 13 crashes before its result, seed 14 finds
// the input invalid, seed 15 hangs; the others insert their one block when `distance` is reprojection.
const char* const kFakeServotree = R"(#!/bin/sh
echo "fake servotree $*"
result=""; seed=""; distance=""
while [ $# -gt 0 ]; do
  case "$1" in
    --result) result="$2"; shift ;;
    --seed) seed="$2"; shift ;;
    --set) case "$2" in distance=*) distance="${2#distance=}" ;; esac; shift ;;
  esac
  shift
done
case "$seed" in
  12) kill -9 $$ ;;
  13) echo "segmentation fault, say"; exit 1 ;;
  14) echo "unknown distance '$distance'" >&2; exit 2 ;;
  15) exec sleep 60 ;;
esac
verdict=not_grasped; inserted=0
if [ "$distance" = reprojection ]; then verdict=inserted; inserted=1; fi
printf '{"steps":[{"step":1,"verdict":"%s"}],"inserted":%s,"blocks":["cube"],"tree_status":"SUCCESS"}' \
  "$verdict" "$inserted" > "$result"
exit $((1 - inserted))
)";

struct Fixture {
  fs::path dir, fake;
  eval::EvalConfig config = eval_test::config();  // variants a (reprojection) and b (random)

  explicit Fixture(const std::string& name, std::vector<std::uint64_t> seeds) {
    dir = eval_test::scratch(name);
    fake = dir / "fake_servotree";
    std::ofstream(fake) << kFakeServotree;
    ::chmod(fake.c_str(), 0755);
    config.seeds = std::move(seeds);
  }
  int run(int jobs, std::string& err, double time_limit_s = 1800) {
    ::testing::internal::CaptureStderr();
    const int status = eval::runEpisodes(config, {dir / "results", fake, jobs, time_limit_s});
    err = ::testing::internal::GetCapturedStderr();
    return status;
  }
};

TEST(Runner, RunsEveryEpisodeAndKeepsThemOnARerun) {
  Fixture f("runner", {1, 2, 3});
  std::string err;
  ASSERT_EQ(f.run(2, err), 0) << err;
  const fs::path results = f.dir / "results";
  for (std::uint64_t seed : {1, 2, 3})
    for (const char* variant : {"a", "b"}) {
      const nlohmann::json e = eval::readEpisode(results, variant, seed);
      ASSERT_FALSE(e.is_null()) << variant << seed;
      EXPECT_EQ(e["exit_status"], std::string(variant) == "a" ? 0 : 1);
      EXPECT_EQ(e["result"]["steps"][0]["verdict"], std::string(variant) == "a" ? "inserted" : "not_grasped");
      EXPECT_GT(e["wall_s"].get<double>(), 0.0);
      EXPECT_LT(e["wall_s"].get<double>(), 60.0);
      const std::string log = eval_test::readText(results / "logs" / (std::string(variant) + "_" + std::to_string(seed) + ".log"));
      EXPECT_EQ(log.rfind("fake servotree run " + f.config.tree + " --sim shape_sorting --seed " + std::to_string(seed) +
                              " --quiet --result " + (results / "tmp").string(), 0), 0u) << log;
      EXPECT_NE(log.find("--demos /pools/sorting --set weights=w.mlp --set distance="), std::string::npos) << log;
    }
  EXPECT_TRUE(fs::is_empty(results / "tmp"));
  EXPECT_NE(err.find("eval: 6/6 episodes | a first 3/3 all 3/3 | b first 0/3 all 0/3, "), std::string::npos) << err;
  EXPECT_NE(err.find(" episodes/min\n"), std::string::npos) << err;  // nothing left: no time left shown

  fs::remove(eval::episodeFile(results, "b", 2));
  const std::string kept = eval_test::readText(eval::episodeFile(results, "a", 1));
  ASSERT_EQ(f.run(1, err), 0) << err;
  EXPECT_EQ(err.rfind("eval: 5 of 6 episodes already done, kept\n", 0), 0u) << err;
  EXPECT_NE(err.find("eval: 6/6 episodes"), std::string::npos) << err;
  EXPECT_EQ(eval_test::readText(eval::episodeFile(results, "a", 1)), kept);
  EXPECT_FALSE(eval::readEpisode(results, "b", 2).is_null());
}

TEST(Runner, ACrashIsRecordedAsAFailedEpisodeAndKeptOnARerun) {
  Fixture f("runner_crash", {12, 13, 1});
  std::string err;
  EXPECT_EQ(f.run(2, err), 1) << err;
  EXPECT_NE(err.find("eval: episode seed 12 variant a did not finish (killed by signal 9 (Killed); log "), std::string::npos)
      << err;
  EXPECT_NE(err.find("eval: episode seed 13 variant b did not finish (left no readable result (exited with status 1); "
                     "log " + (f.dir / "results" / "logs" / "b_13.log").string() + "): counted as a failure\n"
                     "  fake servotree run "), std::string::npos) << err;
  EXPECT_NE(err.find("  segmentation fault, say\n"), std::string::npos) << err;
  EXPECT_NE(err.find("eval: 6/6 episodes | a first 1/3 all 1/3 | b first 0/3 all 0/3"), std::string::npos) << err;
  EXPECT_FALSE(eval::readEpisode(f.dir / "results", "b", 1).is_null());  // the others still ran
  const nlohmann::json crashed = eval::readEpisode(f.dir / "results", "a", 13);
  ASSERT_FALSE(crashed.is_null());
  EXPECT_TRUE(eval::isUnfinished(crashed));
  EXPECT_EQ(crashed["result"]["unfinished"], "left no readable result (exited with status 1)");
  EXPECT_EQ(crashed["result"]["inserted"], 0);
  EXPECT_EQ(eval::readEpisode(f.dir / "results", "a", 12)["result"]["unfinished"], "killed by signal 9 (Killed)");
  // A rerun does not try them again: a crash is the episode's result, like any other failure.
  EXPECT_EQ(f.run(1, err), 0) << err;
  EXPECT_EQ(err.rfind("eval: 6 of 6 episodes already done, kept\n", 0), 0u) << err;
}

TEST(Runner, AnEpisodePastTheTimeLimitIsStoppedAndCountedAsAFailure) {
  Fixture f("runner_hang", {15, 1});
  std::string err;
  const auto started = std::chrono::steady_clock::now();
  EXPECT_EQ(f.run(2, err, 1.0), 1) << err;
  EXPECT_LT(std::chrono::steady_clock::now() - started, std::chrono::seconds(30));  // not the fake's 60 s sleep
  EXPECT_NE(err.find("eval: episode seed 15 variant a did not finish (ran past the episode time limit of 1 s; log "),
            std::string::npos) << err;
  const nlohmann::json hung = eval::readEpisode(f.dir / "results", "b", 15);
  ASSERT_FALSE(hung.is_null());
  EXPECT_EQ(hung["result"]["unfinished"], "ran past the episode time limit of 1 s");
  EXPECT_FALSE(eval::isUnfinished(eval::readEpisode(f.dir / "results", "a", 1)));
}

TEST(Runner, InvalidInputIsStatusTwoAndStartsNoFurtherEpisode) {
  Fixture f("runner_invalid", {14, 1, 2});
  std::string err;
  EXPECT_EQ(f.run(1, err), 2) << err;
  EXPECT_NE(err.find("eval: episode seed 14 variant a: invalid input, stopping (log " +
                     (f.dir / "results" / "logs" / "a_14.log").string() + "):\n"),
            std::string::npos) << err;
  EXPECT_NE(err.find("  unknown distance 'reprojection'\n"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(f.dir / "results" / "logs" / "b_14.log"));  // nothing started after it
  EXPECT_FALSE(fs::exists(f.dir / "results" / "episodes"));
}

TEST(Runner, AMissingProgramIsStatusOne) {
  Fixture f("runner_missing", {1});
  f.fake = f.dir / "no_such_program";
  std::string err;
  EXPECT_EQ(f.run(1, err), 1) << err;  // execv fails: the worker exits 127
  EXPECT_NE(err.find("eval: episode seed 1 variant a did not finish (exited with status 127; log "), std::string::npos)
      << err;
}

}  // namespace
