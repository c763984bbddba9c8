// The servo check as library code (sim_servo/servo_check.hpp, servo_check_report.hpp): a short
// real check whose counts, medians and report agree with its trials, the keyframe asked for that
// the demo does not have, and reports that are valid JSON whatever the strings hold.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "servotree/sim/block_verdict.hpp"
#include "servotree/sim_servo/servo_check.hpp"
#include "servotree/sim_servo/servo_check_report.hpp"
#include "sim_test_util.hpp"

using namespace servotree;

namespace {

sim_servo::ServoCheckOptions squareOptions(std::uint64_t trials) {
  sim_servo::ServoCheckOptions o;
  o.object = "square";
  o.trials = trials;
  return o;
}

}  // namespace

TEST(ServoCheck, CountsMediansAndReportAgreeWithTheTrials) {
  const sim::SceneSpec scene = sim::test::shippedScene("shape_sorting");
  auto flow = servo::makeOpticalFlow("dis");
  const sim_servo::ServoCheckOptions options = squareOptions(2);
  int seen = 0;
  const sim_servo::ServoCheckReport report =
      sim_servo::runServoCheck(scene, *flow, options, [&](const sim_servo::ServoCheckTrial& t) {
        EXPECT_EQ(t.trial, static_cast<std::uint64_t>(seen++));
      });
  EXPECT_EQ(seen, 2);
  ASSERT_EQ(report.trials.size(), 2u);
  int successes = 0;
  for (const sim_servo::ServoCheckTrial& t : report.trials) {
    EXPECT_EQ(t.scene_seed, 0u);
    EXPECT_EQ(t.frame, 0u);  // the first servoed keyframe: frame 0 at the home pose
    EXPECT_EQ(t.success, sim_servo::trialSucceeded(t.result));
    successes += t.success;
  }
  EXPECT_EQ(report.successes, successes);
  const double e0 = report.trials[0].result.error_mm, e1 = report.trials[1].result.error_mm;
  EXPECT_DOUBLE_EQ(report.median_error_mm, 0.5 * (e0 + e1));
  EXPECT_DOUBLE_EQ(report.max_error_mm, std::max(e0, e1));
  EXPECT_EQ(report.passed(), successes == 2);

  EXPECT_EQ(sim_servo::headerLine(report.scene, report.flow, options),
            "servo check: shape_sorting, square, 2 trials, seed 0, flow " + report.flow +
                ", start offset up to 3 cm and 15 deg, threshold 0.15\n");
  EXPECT_EQ(sim_servo::trialLine(report.trials[0], options).rfind("trial   0 seed 0 live 0 frame 0 start (", 0), 0u);
  EXPECT_NE(sim_servo::summaryText(report).find("success within 2 mm / 1 deg: " + std::to_string(successes) + "/2"),
            std::string::npos);
  const nlohmann::json json = nlohmann::json::parse(sim_servo::toJson(report));
  EXPECT_EQ(json["scene"], "shape_sorting");
  EXPECT_EQ(json["trials"], 2);
  EXPECT_EQ(json["successes"], successes);
  EXPECT_DOUBLE_EQ(json["threshold"].get<double>(), servo::kTightKeyframeLoss);
  ASSERT_EQ(json["results"].size(), 2u);
  EXPECT_EQ(json["results"][1]["trial"], 1);
  EXPECT_EQ(json["results"][1]["success"], report.trials[1].success);
}

TEST(ServoCheck, AKeyframeTheDemoDoesNotHaveIsAFrameChoiceError) {
  const sim::SceneSpec scene = sim::test::shippedScene("shape_sorting");
  auto flow = servo::makeOpticalFlow("dis");
  sim_servo::ServoCheckOptions options = squareOptions(1);
  options.keyframe = 999;
  try {
    sim_servo::runServoCheck(scene, *flow, options);
    FAIL() << "no FrameChoiceError";
  } catch (const sim_servo::FrameChoiceError& e) {
    EXPECT_NE(std::string(e.what()).find("demo 'square_0' has "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(" keyframes"), std::string::npos) << e.what();
  }
}

// Names, statuses and reasons come from files and the servo; whatever they hold (quotes,
// backslashes, control characters), the report stays JSON and keeps them as they were.
TEST(ServoCheck, ReportsAreJsonWhateverTheStringsHold) {
  const std::string odd = "odd \"scene\"\\ with\ta tab,\na line end and \x01";
  sim_servo::ServoCheckReport report;
  report.scene = odd;
  report.flow = "dis";
  report.options.object = "square";
  sim_servo::ServoCheckTrial trial;
  trial.result.status = "failed";
  trial.result.reason = odd;  // error_mm and the others stay NaN
  report.trials.push_back(trial);
  nlohmann::json json = nlohmann::json::parse(sim_servo::toJson(report));
  EXPECT_EQ(json["scene"], odd);
  EXPECT_EQ(json["results"][0]["reason"], odd);
  EXPECT_TRUE(json["results"][0]["error_mm"].is_null());
  EXPECT_TRUE(json["median_steps"].is_null());
  EXPECT_EQ(json["success_rate"], 0);

  sim_servo::PartCheckReport parts;
  parts.scene = odd;
  parts.options.object = "circle";
  parts.options.parts = {"grasp", "insert"};
  sim_servo::PartCheckTrial replay;
  replay.result.verdict = sim::toString(sim::BlockVerdict::kDropped);
  replay.result.failed_part = "insert";
  replay.result.reason = odd;
  sim_servo::KeyframeError e;
  e.part = "grasp";
  e.frame = 12;
  e.threshold = servo::kTightKeyframeLoss;
  e.error_mm = 0.5;
  e.yaw_error_deg = -0.25;
  replay.result.keyframes.push_back(e);
  parts.trials.push_back(replay);
  parts.verdicts[replay.result.verdict] = 1;
  json = nlohmann::json::parse(sim_servo::toJson(parts));
  EXPECT_EQ(json["scene"], odd);
  EXPECT_EQ(json["parts"], "grasp,insert");
  EXPECT_EQ(json["results"][0]["verdict"], "dropped");
  EXPECT_EQ(json["results"][0]["keyframes"][0]["anchor"], "object");
  EXPECT_TRUE(json["results"][0]["keyframes"][0]["loss"].is_null());
  EXPECT_FALSE(parts.passed());
  EXPECT_EQ(sim_servo::partHeaderLine("shape_sorting", "dis", parts.options),
            "part replay check: shape_sorting, circle, parts grasp,insert, 50 trials, seed 0, flow dis\n");
  EXPECT_NE(sim_servo::trialLine(replay).find(": dropped (not grasped), 0 ticks; keyframes g12o=0.5mm/-0.25deg ["
                                              "insert: "),
            std::string::npos)
      << sim_servo::trialLine(replay);
  EXPECT_NE(sim_servo::summaryText(parts).find("verdicts: dropped 1\n"), std::string::npos);
}
