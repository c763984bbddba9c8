// TraceFileLogger: a JSON-lines trace, one object per status change, for scripts to read:
//   {"t_us":1532,"uid":3,"path":"MainTree/pick","id":"ServoToFrame","prev":"IDLE","status":"RUNNING"}
// t_us: microseconds since the logger was made (steady clock). Format: docs/trace-format.md.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "servotree/bt/tree.hpp"

namespace servotree::bt {

class TraceFileLogger {
 public:
  /// Writes to `file` (created or truncated) while this object lives; RuntimeError if it cannot.
  TraceFileLogger(Tree& tree, const std::filesystem::path& file);
  ~TraceFileLogger();
  /// Pushes buffered lines to the file.
  void flush();
  /// Adds one line that is not a status change: `json_object` ("{...}", e.g. a task node's step
  /// with its per-candidate scores) with "t_us" put first, in the same time base.
  void writeEvent(const std::string& json_object);

 private:
  std::ofstream out_;
  Clock::time_point start_;
  std::vector<std::string> node_fields_;  // ',"uid":..,"path":..,"id":..' by uid, made once
  std::string line_;
  ObserverHandle handle_;
};

}  // namespace servotree::bt
