// GripperCommand and its names: the spelling a demonstration's demo.json uses.
#include <gtest/gtest.h>

#include <string>

#include "servotree/types/gripper.hpp"

namespace servotree::types {
namespace {

TEST(GripperCommand, NamesAreTheDemoFormatsSpelling) {
  EXPECT_EQ(std::string(toString(GripperCommand::kOpen)), "open");
  EXPECT_EQ(std::string(toString(GripperCommand::kClose)), "close");
}

TEST(GripperCommand, TheTwoCommandsDifferAndOpenIsTheDefault) {
  EXPECT_NE(GripperCommand::kOpen, GripperCommand::kClose);
  EXPECT_NE(std::string(toString(GripperCommand::kOpen)), toString(GripperCommand::kClose));
  // A value-initialised command (a frame or a robot that was told nothing) is "open".
  EXPECT_EQ(GripperCommand{}, GripperCommand::kOpen);
}

}  // namespace
}  // namespace servotree::types
