#include "servotree/bt/loggers/console_logger.hpp"

#include <cstdio>

namespace servotree::bt {

ConsoleLogger::ConsoleLogger(Tree& tree, std::ostream& out) : out_(out), start_(Clock::now()) {
  handle_ = tree.subscribeToStatusChanges(
      [this](Clock::time_point when, const TreeNode& node, NodeStatus previous, NodeStatus status) {
        char stamp[32];
        std::snprintf(stamp, sizeof(stamp), "[%10.3f ms] ",
                      std::chrono::duration<double, std::milli>(when - start_).count());
        out_ << stamp << node.fullPath() << " (" << node.registrationName() << "): " << previous << " -> " << status
             << '\n';
      });
}

}  // namespace servotree::bt
