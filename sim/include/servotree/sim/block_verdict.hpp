// What became of a block, in the words every report uses (`run --sim`'s result line, the
// evaluation's rows, `sim servo-check`): judged from the simulator's ground truth after the
// blocks have settled, and from what happened to the block on the way.
#pragma once

#include <string>

#include "servotree/sim/world.hpp"

namespace servotree::sim {

enum class BlockVerdict { kInserted, kJammed, kWrongHole, kOutOfTime, kDropped, kNotGrasped, kOnTable };

/// What happened to the block before it was judged.
struct BlockHistory {
  bool out_of_time = false;  ///< the step ran out of time (a timeout) before the block was placed
  bool dropped = false;      ///< it was held (lifted, carried) and is not in the box now
  bool not_grasped = false;  ///< the robot went for it (touched, pushed it) but never held it
};

/// The first that holds: inserted (BlockStatus::inserted), jammed (through its own hole, but
/// not all of it below the lid, or not at rest: caught at a tilt in the hole), wrong_hole
/// (inside the box through another), out_of_time, dropped, not_grasped, on_table (nothing
/// happened to it).
BlockVerdict judgeBlock(const BlockStatus& status, const BlockHistory& history);

/// "inserted", "jammed", "wrong_hole", "out_of_time", "dropped", "not_grasped", "on_table".
const char* toString(BlockVerdict verdict);

}  // namespace servotree::sim
