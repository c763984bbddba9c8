// Blackboard: typed entries, conversions on write, scoping through remapping and autoremap.
#include <gtest/gtest.h>

#include "servotree/bt/blackboard.hpp"

using namespace servotree::bt;

TEST(Blackboard, ReadsBackWhatWasWritten) {
  auto bb = Blackboard::create();
  bb->set("n", 42);
  bb->set("name", std::string("tri"));
  EXPECT_EQ(bb->get<int>("n"), 42);
  EXPECT_EQ(bb->get<std::string>("name"), "tri");
}

TEST(Blackboard, NumbersConvertOnlyWhenTheyFit) {
  auto bb = Blackboard::create();
  bb->set("n", 300);
  EXPECT_EQ(bb->get<double>("n"), 300.0);
  EXPECT_FALSE(bb->tryGet<unsigned char>("n").has_value());
  bb->set("x", 2.5);
  EXPECT_FALSE(bb->tryGet<int>("x").has_value());
  bb->set("y", 2.0);
  EXPECT_EQ(bb->get<int>("y"), 2);
}

TEST(Blackboard, StringEntriesConvertToTheRequestedType) {
  auto bb = Blackboard::create();
  bb->set("v", "1;2;3");
  EXPECT_EQ(bb->get<std::vector<int>>("v"), (std::vector<int>{1, 2, 3}));
  bb->set("b", "true");
  EXPECT_TRUE(bb->get<bool>("b"));
}

TEST(Blackboard, StronglyTypedEntryRejectsAnotherType) {
  auto bb = Blackboard::create();
  bb->set("n", 1);
  EXPECT_THROW(bb->set("n", std::vector<int>{1}), LogicError);
  bb->set("n", "7");  // text that parses as the entry's type is accepted
  EXPECT_EQ(bb->get<int>("n"), 7);
  EXPECT_THROW(bb->set("n", "seven"), LogicError);
}

TEST(Blackboard, AtPrefixReachesTheRoot) {
  auto root = Blackboard::create();
  auto child = Blackboard::create(root);
  child->set("@goal", 5);
  EXPECT_EQ(root->get<int>("goal"), 5);
  EXPECT_EQ(child->get<int>("@goal"), 5);
  EXPECT_FALSE(child->tryGet<int>("goal").has_value());
}

TEST(Blackboard, RemappedKeysLiveInTheParent) {
  auto parent = Blackboard::create();
  auto child = Blackboard::create(parent);
  child->addSubtreeRemapping("target", "object");
  child->set("target", std::string("cube"));
  EXPECT_EQ(parent->get<std::string>("object"), "cube");
  EXPECT_EQ(child->get<std::string>("target"), "cube");
  child->set("local", 1);
  EXPECT_FALSE(parent->getEntry("local"));
}

TEST(Blackboard, AutoremapSharesAllButPrivateKeys) {
  auto parent = Blackboard::create();
  auto child = Blackboard::create(parent);
  child->enableAutoRemapping(true);
  child->set("shared", 1);
  child->set("_private", 2);
  EXPECT_EQ(parent->get<int>("shared"), 1);
  EXPECT_FALSE(parent->getEntry("_private"));
}

TEST(Blackboard, UnsetRemovesTheEntry) {
  auto bb = Blackboard::create();
  bb->set("k", 1);
  bb->unset("k");
  EXPECT_FALSE(bb->getEntry("k"));
}

TEST(Blackboard, JsonListsKeysWithTypedValues) {
  auto bb = Blackboard::create();
  bb->set("flag", true);
  bb->set("n", 3);
  bb->set("x", 0.5);
  bb->set("s", "a\"b");
  bb->set("v", std::vector<double>{1.5, 2});
  EXPECT_EQ(bb->toJson(), R"({"flag":true,"n":3,"s":"a\"b","v":[1.5,2],"x":0.5})");
}

TEST(Blackboard, RealAtTheEdgeOfInt64IsOutOfRangeNotUndefined) {
  auto bb = Blackboard::create();
  bb->set("x", 9223372036854775807.0);  // rounds to 2^63, one past the largest int64
  EXPECT_FALSE(bb->tryGet<long long>("x").has_value());
  bb->set("y", -9223372036854775808.0);
  EXPECT_EQ(bb->get<long long>("y"), std::numeric_limits<long long>::min());
}
