#include "servotree/sim/block_verdict.hpp"

namespace servotree::sim {

BlockVerdict judgeBlock(const BlockStatus& status, const BlockHistory& history) {
  if (status.inserted) return BlockVerdict::kInserted;
  if (status.own_hole_passed) return BlockVerdict::kJammed;
  if (status.inside_box) return BlockVerdict::kWrongHole;
  if (history.out_of_time) return BlockVerdict::kOutOfTime;
  if (history.dropped) return BlockVerdict::kDropped;
  if (history.not_grasped) return BlockVerdict::kNotGrasped;
  return BlockVerdict::kOnTable;
}

const char* toString(BlockVerdict verdict) {
  switch (verdict) {
    case BlockVerdict::kInserted: return "inserted";
    case BlockVerdict::kJammed: return "jammed";
    case BlockVerdict::kWrongHole: return "wrong_hole";
    case BlockVerdict::kOutOfTime: return "out_of_time";
    case BlockVerdict::kDropped: return "dropped";
    case BlockVerdict::kNotGrasped: return "not_grasped";
    case BlockVerdict::kOnTable: return "on_table";
  }
  return "on_table";
}

}  // namespace servotree::sim
