// The evaluation's steps from the task nodes' reports: a selection where no candidate scored
// (its report says "best": null) is a step with no demo selected, not an error that stops the
// episode.
#include <gtest/gtest.h>

#include "servotree/sim_servo/episode_steps.hpp"
#include "servotree/sim/world.hpp"
#include "sim_test_util.hpp"

using namespace servotree;

TEST(EpisodeSteps, ASelectionWithoutAFiniteScoreIsAStepWithNoDemo) {
  const sim::World world(sim::test::shippedScene("shape_sorting"), 300);
  sim_servo::EpisodeSteps steps(world);
  nodes::StepEvent select;
  select.node = "SelectDemo";
  select.kind = "select";
  select.message = "no candidate has a finite robust score";
  select.json = R"({"type":"SelectDemo","distance":"robust","part":"grasp","best":null,)"
                R"("candidates":[{"name":"circle_0","object":"circle","score":null,"note":"the bare table"}]})";
  steps.onEvent(select);
  const nlohmann::json rows = steps.finish();
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0]["selected_demo"], "");
  EXPECT_EQ(rows[0]["selected_block"], "");
  EXPECT_EQ(rows[0]["distance"], "robust");
}
