// SelectDemo picks the demonstration of the block the wrist camera sees, and reports every
// candidate's score.
#include <gtest/gtest.h>

#include "nodes_test_util.hpp"

using namespace servotree;
using nodes::test::recordedPool;
using nodes::test::Rig;
using nodes::test::treeXml;

TEST(SelectDemo, PicksTheDemoOfTheOnlyBlockInView) {
  // All three demos come from scene seed 0; in the live scene only the square is (about) where
  // its demo saw it, the other two blocks are out of the home view.
  Rig rig(recordedPool({"square", "circle", "triangle"}));
  rig.moveBlock("square", -0.01, 0.005, -8 * M_PI / 180);
  rig.putOutOfView("circle", 0.40);
  rig.putOutOfView("triangle", 0.52);
  ASSERT_GT(rig.pixelsOf("square"), 200);
  ASSERT_EQ(rig.pixelsOf("circle"), 0);
  ASSERT_EQ(rig.pixelsOf("triangle"), 0);

  bt::Tree tree = rig.factory->createTreeFromText(treeXml(R"(<SelectDemo name="pick"/>)"));
  ASSERT_EQ(tree.tickOnce(), bt::NodeStatus::SUCCESS);
  auto bb = tree.rootBlackboard();
  EXPECT_EQ(bb->get<std::string>("demo"), "square_0");
  EXPECT_EQ(bb->get<std::string>("object"), "square");
  EXPECT_EQ(rig.context->selections, 1u);

  const auto selects = rig.eventsOf("select");
  ASSERT_EQ(selects.size(), 1u);
  const nodes::StepEvent& e = selects[0];
  std::cout << e.message << "\n" << e.json << "\n";
  EXPECT_EQ(e.message.rfind("selected square_0 (robust ", 0), 0u) << e.message;  // the default distance
  EXPECT_EQ(e.message.find('\n'), std::string::npos);
  for (const char* name : {"square_0", "circle_0", "triangle_0"})
    EXPECT_NE(e.json.find(std::string("\"name\":\"") + name + "\""), std::string::npos) << e.json;
  EXPECT_NE(e.json.find("\"best\":\"square_0\""), std::string::npos) << e.json;

  // A limit below the best score turns the same view into a FAILURE with a reason.
  const double score = bb->get<double>("score");
  EXPECT_GT(score, 0.0) << "the moved square does not match its demo exactly";
  bt::Tree strict = rig.factory->createTreeFromText(
      treeXml("<SelectDemo name=\"strict\" max_score=\"" + std::to_string(score * 0.5) + "\"/>"));
  EXPECT_EQ(strict.tickOnce(), bt::NodeStatus::FAILURE);
  EXPECT_NE(strict.rootBlackboard()->get<std::string>("reason").find("above max_score"), std::string::npos);

  // The filter narrows the candidates: with circles only, the circle demo is picked by the
  // reprojection distance (and scores badly); the robust distance refuses it, as no circle is on
  // the table: its fit lands on the table or on the square, which would not pass a circle's hole.
  bt::Tree circles = rig.factory->createTreeFromText(treeXml(R"(<SelectDemo objects="circle" distance="reprojection"/>)"));
  ASSERT_EQ(circles.tickOnce(), bt::NodeStatus::SUCCESS);
  EXPECT_EQ(circles.rootBlackboard()->get<std::string>("demo"), "circle_0");
  bt::Tree robust_circles = rig.factory->createTreeFromText(treeXml(R"(<SelectDemo name="circles" objects="circle"/>)"));
  EXPECT_EQ(robust_circles.tickOnce(), bt::NodeStatus::FAILURE);
  const std::string why = robust_circles.rootBlackboard()->get<std::string>("reason");
  EXPECT_TRUE(why.find("would not pass") != std::string::npos || why.find("bare table") != std::string::npos) << why;

  // A demo left out (one that failed in this step) is ranked but not chosen, while another
  // scores within exclude_within times the best; the left-out one keeps its score in the report.
  // Here the other blocks are out of view and score far worse than the square, so by default the
  // square's demo is taken again (leaving it out would take another block's); with a wide enough
  // margin the next best is chosen. Names not in the pool are ignored.
  rig.events.clear();
  bt::Tree again = rig.factory->createTreeFromText(
      treeXml(R"(<SelectDemo name="again" distance="reprojection" exclude="square_0;not_a_demo"/>)"));
  ASSERT_EQ(again.tickOnce(), bt::NodeStatus::SUCCESS);
  EXPECT_EQ(again.rootBlackboard()->get<std::string>("demo"), "square_0");
  const std::string again_message = rig.eventsOf("select").at(0).message;
  EXPECT_NE(again_message.find(", again: no other demo scores within 2.0 times it"), std::string::npos) << again_message;
  rig.events.clear();
  bt::Tree other = rig.factory->createTreeFromText(treeXml(
      R"(<SelectDemo name="other" distance="reprojection" exclude="square_0;not_a_demo" exclude_within="1000"/>)"));
  ASSERT_EQ(other.tickOnce(), bt::NodeStatus::SUCCESS);
  EXPECT_NE(other.rootBlackboard()->get<std::string>("demo"), "square_0");
  const std::string other_json = rig.eventsOf("select").at(0).json;
  EXPECT_NE(other_json.find(R"("name":"square_0","object":"square")"), std::string::npos) << other_json;
  EXPECT_NE(other_json.find(R"("left_out":true)"), std::string::npos) << other_json;
  EXPECT_EQ(other_json.find(R"("best":"square_0")"), std::string::npos) << other_json;
  bt::Tree bad = rig.factory->createTreeFromText(treeXml(R"(<SelectDemo exclude_within="0.5"/>)"));
  EXPECT_THROW(bad.tickOnce(), bt::RuntimeError);

  // The learned distance with no weight file given reads the shipped one, which also picks the
  // square: the only demo whose block is in view.
  bt::Tree learned = rig.factory->createTreeFromText(treeXml(R"(<SelectDemo name="learned" distance="learned"/>)"));
  ASSERT_EQ(learned.tickOnce(), bt::NodeStatus::SUCCESS) << rig.events.back().message;
  EXPECT_EQ(learned.rootBlackboard()->get<std::string>("demo"), "square_0");
}
