// `servotree run`'s options: what the user asked for, read from the command line (the values
// typed, the combinations checked), so that cmd_run.cpp only runs the tree.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "servotree/bt/blackboard.hpp"
#include "sim_host.hpp"

namespace servotree::cli {

struct RunOptions {
  std::string file, tree_id, trace_file;
  std::vector<std::string> plugins, settings;
  bool print_blackboard = false, log = false, stats = false;
  long period_ms = 10;
  long max_ticks = 0;    ///< 0: no limit
  long groot2_port = 0;  ///< 0: no Groot2 publisher
  SimRunOptions sim;     ///< sim.scene empty: no simulation
};

/// Reads `run`'s arguments into `options`. Returns the exit status when the command ends here
/// (--help: 0; invalid input, with the message on stderr: 2), nothing when it goes on.
std::optional<int> parseRunOptions(const std::vector<std::string>& args, RunOptions& options);

/// `--set key=value`: the value typed by its text (bool, integer, real, else string), an
/// untyped entry as if a script had written `key := value`. False with `error` on a malformed
/// setting.
bool applySetting(bt::Blackboard& blackboard, const std::string& setting, std::string& error);

}  // namespace servotree::cli
