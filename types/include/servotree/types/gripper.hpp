// The command a parallel gripper takes, and the one a demonstration frame records.
#pragma once

namespace servotree::types {

enum class GripperCommand { kOpen, kClose };

/// "open" / "close" (the demonstration format's spelling).
const char* toString(GripperCommand command);

}  // namespace servotree::types
