// StatisticsObserver: per-node counts of ticks, results and the time spent in tick().
// Attaching it costs two clock reads per node tick; detached trees pay nothing.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "servotree/bt/tree.hpp"

namespace servotree::bt {

class StatisticsObserver {
 public:
  struct NodeStatistics {
    std::string path;
    std::string registration_id;
    std::uint64_t ticks = 0;      ///< calls of tick() (a precondition that decides counts none)
    std::uint64_t successes = 0;  ///< ticks that returned SUCCESS
    std::uint64_t failures = 0;   ///< ticks that returned FAILURE
    std::uint64_t skipped = 0;    ///< ticks that returned SKIPPED
    std::uint64_t transitions = 0;  ///< status changes, resets included
    std::chrono::nanoseconds time_in_tick{0};  ///< inclusive of children
  };

  explicit StatisticsObserver(Tree& tree);

  /// Statistics by node uid.
  const std::map<std::uint16_t, NodeStatistics>& statistics() const { return stats_; }
  const NodeStatistics& statistics(const std::string& path) const;
  void reset();
  /// A table, one node a line, in tree order.
  void print(std::ostream& out) const;

 private:
  std::map<std::uint16_t, NodeStatistics> stats_;
  std::vector<NodeStatistics*> by_uid_;  // the hot path indexes by uid instead of searching stats_
  ObserverHandle ticks_;
  ObserverHandle transitions_;
};

}  // namespace servotree::bt
