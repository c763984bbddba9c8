// Rows and summary of a small hand-made evaluation (records.hpp), whose figures are counted by
// hand: the summary must be a count over the rows.
#include <gtest/gtest.h>

#include "records.hpp"
#include "servotree/eval/rows.hpp"
#include "servotree/eval/statistics.hpp"
#include "servotree/eval/demo_origins.hpp"
#include "servotree/eval/episode_record.hpp"
#include "servotree/eval/summary.hpp"

namespace {

using namespace servotree;
using eval_test::step;

nlohmann::json row(const nlohmann::json& step, int faults_fired = 0) {
  nlohmann::json r = step;
  r["faults_fired"] = faults_fired;
  return r;
}

TEST(Rows, OnePerStepWithTheEpisodesFieldsInEpisodeOrder) {
  const std::vector<nlohmann::json> rows = eval::rowsOf(eval_test::episodes());
  ASSERT_EQ(rows.size(), 13u);  // a1: 3, b1: 1, a2: 3, b2: 3, a3: 3
  const std::vector<std::pair<int, std::string>> order = {{1, "a"}, {1, "a"}, {1, "a"}, {1, "b"}, {2, "a"},
                                                          {2, "a"}, {2, "a"}, {2, "b"}, {2, "b"}, {2, "b"},
                                                          {3, "a"}, {3, "a"}, {3, "a"}};
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i]["seed"], order[i].first) << i;
    EXPECT_EQ(rows[i]["variant"], order[i].second) << i;
  }
  const nlohmann::json& slipped = rows[11];
  EXPECT_EQ(slipped["step"], 2);
  EXPECT_EQ(slipped["verdict"], "dropped");
  EXPECT_EQ(slipped["episode_inserted"], 2);
  EXPECT_EQ(slipped["blocks"], 3);
  EXPECT_EQ(slipped["tree_status"], "FAILURE");
  EXPECT_EQ(slipped["faults_fired"], 0);
  EXPECT_EQ(slipped["cause"], "grasp_slipped");
  EXPECT_EQ(slipped["servo_steps"], 22);
  EXPECT_EQ(rows[3]["cause"], "wrong_block");
  EXPECT_EQ(rows[4]["cause"], "servo_failed");
  EXPECT_EQ(rows[0]["cause"], "");
}

TEST(Rows, CausesFollowDocsEvalMd) {
  EXPECT_EQ(eval::causeOf(row(step(1, "inserted", "cube", "cube", 5))), "");
  EXPECT_EQ(eval::causeOf(row(step(1, "out_of_time", "cube", "prism", 5, "ServoToFrame", "tick limit"))), "out_of_time");
  EXPECT_EQ(eval::causeOf(row(step(1, "dropped", "cube", "prism", 5))), "wrong_block");
  EXPECT_EQ(eval::causeOf(row(step(1, "wrong_hole", "cube", "cube", 5))), "insertion_missed");
  EXPECT_EQ(eval::causeOf(row(step(1, "jammed", "cube", "cube", 5))), "insertion_missed");
  EXPECT_EQ(eval::causeOf(row(step(1, "dropped", "cube", "cube", 5, "Insert", "dropped while carrying"), 1)),
            "forced_drop");
  EXPECT_EQ(eval::causeOf(row(step(1, "dropped", "cube", "cube", 5, "Insert", "dropped while carrying"))),
            "grasp_slipped");
  EXPECT_EQ(eval::causeOf(row(step(1, "dropped", "cube", "cube", 5, "Insert", "released outside the box"))),
            "insertion_missed");
  EXPECT_EQ(eval::causeOf(row(step(1, "not_grasped", "", "", 0, "SelectDemo", "no finite score"))), "no_selection");
  EXPECT_EQ(eval::causeOf(row(step(1, "not_grasped", "cube", "", 5, "Grasp", "closed on nothing"))), "converged_off");
  EXPECT_EQ(eval::causeOf(row(step(1, "not_grasped", "cube", "", 5, "ServoToFrame", "did not converge"))),
            "servo_failed");
}

TEST(Summary, FirstBlockAllBlocksAndBlocksInsertedAreCountsByHand) {
  const eval::EvalConfig config = eval_test::config();
  const std::vector<nlohmann::json> episodes = eval_test::episodes();
  const nlohmann::json s = eval::summarise(config, eval::rowsOf(episodes), episodes);
  ASSERT_EQ(s["variants"].size(), 2u);
  const nlohmann::json &a = s["variants"][0], &b = s["variants"][1];
  EXPECT_EQ(a["name"], "a");
  EXPECT_EQ(a["sets"], nlohmann::json({"distance=reprojection"}));
  EXPECT_EQ(a["episodes"], 3);
  EXPECT_EQ(a["first_block"]["successes"], 2);
  EXPECT_EQ(a["first_block"]["episodes"], 3);
  EXPECT_DOUBLE_EQ(a["first_block"]["rate"].get<double>(), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(a["first_block"]["wilson95_low"].get<double>(), eval::wilson(2, 3).low);
  EXPECT_DOUBLE_EQ(a["first_block"]["wilson95_high"].get<double>(), eval::wilson(2, 3).high);
  EXPECT_EQ(a["all_blocks"]["successes"], 1);
  EXPECT_DOUBLE_EQ(a["all_blocks"]["rate"].get<double>(), 1.0 / 3.0);
  EXPECT_EQ(a["blocks_inserted"]["successes"], 7);
  EXPECT_EQ(a["blocks_inserted"]["blocks"], 9);
  EXPECT_FALSE(a["blocks_inserted"].contains("episodes"));
  EXPECT_EQ(a["steps"], 9);
  EXPECT_EQ(a["verdicts"], nlohmann::json({{"inserted", 7}, {"jammed", 0}, {"wrong_hole", 0}, {"dropped", 1}, {"not_grasped", 1},
                                           {"out_of_time", 0}}));
  EXPECT_EQ(a["causes"]["servo_failed"], 1);
  EXPECT_EQ(a["causes"]["grasp_slipped"], 1);
  EXPECT_EQ(a["causes"]["wrong_block"], 0);
  ASSERT_EQ(a["servo_steps_by_step"].size(), 3u);
  EXPECT_EQ(a["servo_steps_by_step"][0]["steps"], 3);
  EXPECT_DOUBLE_EQ(a["servo_steps_by_step"][0]["mean"].get<double>(), (10 + 40 + 30) / 3.0);
  EXPECT_DOUBLE_EQ(a["servo_steps_by_step"][2]["mean"].get<double>(), 10.0);

  EXPECT_EQ(b["episodes"], 2);  // seed 3 of b is not finished
  EXPECT_EQ(b["first_block"]["successes"], 1);
  EXPECT_EQ(b["all_blocks"]["successes"], 1);
  EXPECT_EQ(b["blocks_inserted"]["successes"], 3);
  EXPECT_EQ(b["blocks_inserted"]["blocks"], 6);
  EXPECT_EQ(b["steps"], 4);
  EXPECT_EQ(b["verdicts"]["wrong_hole"], 1);
  EXPECT_EQ(b["causes"]["wrong_block"], 1);
  EXPECT_EQ(b["servo_steps_by_step"][0]["steps"], 2);
  EXPECT_DOUBLE_EQ(b["servo_steps_by_step"][0]["mean"].get<double>(), 16.0);
  EXPECT_EQ(b["servo_steps_by_step"][1]["steps"], 1);

  EXPECT_EQ(s["episodes"], 5);
  const nlohmann::json& t = s["timing"];
  EXPECT_DOUBLE_EQ(t["episode_wall_s_total"].get<double>(), 300.0);
  EXPECT_DOUBLE_EQ(t["episode_wall_s_mean"].get<double>(), 60.0);
  EXPECT_EQ(t["episode_split_s_mean"], nlohmann::json({{"episodes", 5}, {"total", 50.0}, {"physics", 30.0},
                                                       {"other", 20.0}}));
  EXPECT_DOUBLE_EQ(t["select_wall_s_mean"]["a"].get<double>(), 0.5);
}

TEST(Summary, AnUnfinishedEpisodeCountsAsAFailureAndIsCounted) {
  const eval::EvalConfig config = eval_test::config();
  std::vector<nlohmann::json> episodes = eval_test::episodes();
  episodes.push_back(eval::unfinishedEpisode(3, "b", "killed by signal 11 (Segmentation fault)", -1, 12.0));
  const nlohmann::json s = eval::summarise(config, eval::rowsOf(episodes), episodes);
  const nlohmann::json& b = s["variants"][1];
  EXPECT_EQ(b["episodes"], 3);  // 2 finished and the crashed one
  EXPECT_EQ(b["unfinished"], 1);
  EXPECT_EQ(b["first_block"]["successes"], 1);
  EXPECT_EQ(b["first_block"]["episodes"], 3);
  EXPECT_EQ(b["all_blocks"]["successes"], 1);
  EXPECT_EQ(b["all_blocks"]["episodes"], 3);
  EXPECT_EQ(s["variants"][0]["unfinished"], 0);
  EXPECT_DOUBLE_EQ(s["timing"]["episode_wall_s_median"].get<double>(), 60.0);
}

TEST(Summary, SaysWhenDemosComeFromEvaluatedScenes) {
  eval::EvalConfig config = eval_test::config();
  const std::vector<nlohmann::json> episodes = eval_test::episodes();
  EXPECT_EQ(eval::summarise(config, eval::rowsOf(episodes), episodes)["protocol"]["honest"], true);
  config.demos_from_evaluated_scenes = {"cube_2 (seed 2)"};
  const nlohmann::json p = eval::summarise(config, eval::rowsOf(episodes), episodes)["protocol"];
  EXPECT_EQ(p["honest"], false);
  EXPECT_EQ(p["demos_from_evaluated_scenes"], nlohmann::json({"cube_2 (seed 2)"}));
}

TEST(DemoOrigins, NamesTheDemosRecordedInAnEvaluatedScene) {
  const std::vector<eval::DemoOrigin> pool = {{"circle_0", 0}, {"square_1003", 1003}, {"cube_7", 7}, {"cube_1010", 1010}};
  EXPECT_TRUE(eval::demosFromEvaluatedScenes(pool, {1000, 1001, 1002}).empty());
  EXPECT_EQ(eval::demosFromEvaluatedScenes(pool, {7, 1003, 1004}),
            std::vector<std::string>({"square_1003 (seed 1003)", "cube_7 (seed 7)"}));
  const std::string refusal = eval::evaluatedSceneRefusal({"square_1003 (seed 1003)", "cube_7 (seed 7)"});
  EXPECT_EQ(refusal.rfind("2 demo(s) of the pool come from scenes this evaluation scores: square_1003 (seed 1003), "
                          "cube_7 (seed 7).", 0), 0u) << refusal;
  EXPECT_NE(refusal.find("--allow-demo-scenes"), std::string::npos);
}

TEST(Summary, AVariantWithoutEpisodesHasZeroRatesAndZeroIntervals) {
  eval::EvalConfig config = eval_test::config();
  config.variants.push_back({"c", {}});
  const std::vector<nlohmann::json> episodes = eval_test::episodes();
  const nlohmann::json c = eval::summarise(config, eval::rowsOf(episodes), episodes)["variants"][2];
  EXPECT_EQ(c["episodes"], 0);
  for (const char* figure : {"first_block", "all_blocks", "blocks_inserted"}) {
    EXPECT_EQ(c[figure]["rate"], 0.0) << figure;
    EXPECT_EQ(c[figure]["wilson95_low"], 0.0) << figure;
    EXPECT_EQ(c[figure]["wilson95_high"], 0.0) << figure;
  }
  EXPECT_TRUE(c["servo_steps_by_step"].empty());
}

}  // namespace
