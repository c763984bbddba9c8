#include "servotree/bt/loggers/trace_file_logger.hpp"

#include <charconv>

#include "servotree/util/json_text.hpp"

namespace servotree::bt {

TraceFileLogger::TraceFileLogger(Tree& tree, const std::filesystem::path& file)
    : out_(file, std::ios::trunc), start_(Clock::now()) {
  if (!out_) throw RuntimeError("cannot write the trace file '" + file.string() + "'");
  tree.applyVisitor([this](const TreeNode& node) {
    if (node_fields_.size() <= node.uid()) node_fields_.resize(node.uid() + 1u);
    node_fields_[node.uid()] = ",\"uid\":" + std::to_string(node.uid()) + ",\"path\":" + util::jsonString(node.fullPath()) +
                               ",\"id\":" + util::jsonString(node.registrationName());
  });
  handle_ = tree.subscribeToStatusChanges(
      [this](Clock::time_point when, const TreeNode& node, NodeStatus previous, NodeStatus status) {
        const auto t_us = std::chrono::duration_cast<std::chrono::microseconds>(when - start_).count();
        char stamp[24];
        const auto stamp_end = std::to_chars(stamp, stamp + sizeof(stamp), t_us).ptr;
        line_.assign("{\"t_us\":");
        line_.append(stamp, stamp_end);
        line_.append(node_fields_[node.uid()]);
        line_.append(",\"prev\":\"").append(toString(previous));
        line_.append("\",\"status\":\"").append(toString(status)).append("\"}\n");
        out_.write(line_.data(), static_cast<std::streamsize>(line_.size()));
      });
}

TraceFileLogger::~TraceFileLogger() { flush(); }

void TraceFileLogger::flush() { out_.flush(); }

void TraceFileLogger::writeEvent(const std::string& json_object) {
  if (json_object.size() < 2 || json_object.front() != '{' || json_object.back() != '}')
    throw RuntimeError("trace event is not a JSON object: " + json_object.substr(0, 80));
  const auto t_us = std::chrono::duration_cast<std::chrono::microseconds>(Clock::now() - start_).count();
  out_ << "{\"t_us\":" << t_us << (json_object.size() > 2 ? "," : "") << json_object.substr(1) << "\n";
}

}  // namespace servotree::bt
