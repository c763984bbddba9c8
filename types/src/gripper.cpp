#include "servotree/types/gripper.hpp"

namespace servotree::types {

const char* toString(GripperCommand command) { return command == GripperCommand::kClose ? "close" : "open"; }

}  // namespace servotree::types
