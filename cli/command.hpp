// servotree command line: each subcommand lives in its own cmd_*.cpp and registers itself here.
// main.cpp dispatches `servotree NAME ...` to the command called NAME.
#pragma once

#include <string>
#include <vector>

namespace servotree::cli {

/// Exit statuses shared by every subcommand (docs/cli.md).
enum ExitCode : int { kSuccess = 0, kFailure = 1, kInvalidInput = 2 };

/// One subcommand. `run` receives the arguments after the subcommand's name and returns an ExitCode.
struct Command {
  std::string name;
  std::string summary;  ///< one line for `servotree --help`
  int (*run)(const std::vector<std::string>& args);
};

/// Adds a command to the table `servotree` dispatches on; call it from a static initialiser.
bool registerCommand(Command command);

/// All registered commands, sorted by name.
const std::vector<Command>& registeredCommands();

}  // namespace servotree::cli
