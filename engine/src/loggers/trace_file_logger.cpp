#include "servotree/bt/loggers/trace_file_logger.hpp"

#include "../json_text.hpp"

namespace servotree::bt {

TraceFileLogger::TraceFileLogger(Tree& tree, const std::filesystem::path& file)
    : out_(file, std::ios::trunc), start_(Clock::now()) {
  if (!out_) throw RuntimeError("cannot write the trace file '" + file.string() + "'");
  handle_ = tree.subscribeToStatusChanges(
      [this](Clock::time_point when, const TreeNode& node, NodeStatus previous, NodeStatus status) {
        const auto t_us = std::chrono::duration_cast<std::chrono::microseconds>(when - start_).count();
        out_ << "{\"t_us\":" << t_us << ",\"uid\":" << node.uid() << ",\"path\":" << detail::jsonQuote(node.fullPath())
             << ",\"id\":" << detail::jsonQuote(node.registrationName()) << ",\"prev\":\"" << toString(previous)
             << "\",\"status\":\"" << toString(status) << "\"}\n";
      });
}

TraceFileLogger::~TraceFileLogger() { flush(); }

void TraceFileLogger::flush() { out_.flush(); }

}  // namespace servotree::bt
