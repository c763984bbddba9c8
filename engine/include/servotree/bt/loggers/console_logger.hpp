// ConsoleLogger: one line per status change of any node of a tree, for watching a run.
//   [   12.345 ms] MainTree/pick (ServoToFrame): IDLE -> RUNNING
#pragma once

#include <ostream>

#include "servotree/bt/tree.hpp"

namespace servotree::bt {

class ConsoleLogger {
 public:
  /// Logs `tree` to `out` while this object lives. Times are since the logger was made.
  ConsoleLogger(Tree& tree, std::ostream& out);

 private:
  std::ostream& out_;
  Clock::time_point start_;
  ObserverHandle handle_;
};

}  // namespace servotree::bt
