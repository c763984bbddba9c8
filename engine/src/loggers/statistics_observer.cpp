#include "servotree/bt/loggers/statistics_observer.hpp"

#include <cstdio>

namespace servotree::bt {

StatisticsObserver::StatisticsObserver(Tree& tree) {
  tree.applyVisitor([this](const TreeNode& node) {
    auto& entry = stats_[node.uid()];
    entry.path = node.fullPath();
    entry.registration_id = node.registrationName();
  });
  by_uid_.assign(stats_.empty() ? 0 : stats_.rbegin()->first + 1u, nullptr);
  for (auto& [uid, entry] : stats_) by_uid_[uid] = &entry;
  ticks_ = tree.subscribeToTicks([this](const TreeNode& node, NodeStatus result, std::chrono::nanoseconds duration) {
    auto& entry = *by_uid_[node.uid()];
    entry.ticks++;
    entry.time_in_tick += duration;
    if (result == NodeStatus::SUCCESS) entry.successes++;
    else if (result == NodeStatus::FAILURE) entry.failures++;
    else if (result == NodeStatus::SKIPPED) entry.skipped++;
  });
  transitions_ = tree.subscribeToStatusChanges(
      [this](Clock::time_point, const TreeNode& node, NodeStatus, NodeStatus) { by_uid_[node.uid()]->transitions++; });
}

const StatisticsObserver::NodeStatistics& StatisticsObserver::statistics(const std::string& path) const {
  for (const auto& [uid, entry] : stats_)
    if (entry.path == path) return entry;
  throw RuntimeError("statistics: no node with path '" + path + "'");
}

void StatisticsObserver::reset() {
  for (auto& [uid, entry] : stats_) entry = NodeStatistics{entry.path, entry.registration_id};
}

void StatisticsObserver::print(std::ostream& out) const {
  char line[512];
  std::snprintf(line, sizeof(line), "%-5s %-40s %-22s %8s %8s %8s %12s\n", "uid", "path", "id", "ticks", "success",
                "failure", "time_ms");
  out << line;
  for (const auto& [uid, entry] : stats_) {
    std::snprintf(line, sizeof(line), "%-5u %-40s %-22s %8llu %8llu %8llu %12.3f\n", unsigned(uid), entry.path.c_str(),
                  entry.registration_id.c_str(), static_cast<unsigned long long>(entry.ticks),
                  static_cast<unsigned long long>(entry.successes), static_cast<unsigned long long>(entry.failures),
                  std::chrono::duration<double, std::milli>(entry.time_in_tick).count());
    out << line;
  }
}

}  // namespace servotree::bt
