// Runs the `servotree` command as a user would (SERVOTREE_CLI is the built binary) and keeps
// its exit status and output, for the command-line tests.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace servotree::test {

struct CliRun {
  int status = -1;
  std::string output;  // stdout and stderr
};

/// Any shell command line, its stderr joined to its stdout.
inline CliRun runShell(const std::string& command_line) {
  const std::string command = command_line + " 2>&1";
  CliRun r;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 512> buffer;
  while (fgets(buffer.data(), buffer.size(), pipe)) r.output += buffer.data();
  const int status = pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

/// `servotree ARGUMENTS`; `env` is put before the command (e.g. "LIBGL_ALWAYS_SOFTWARE=1").
inline CliRun runCli(const std::string& arguments, const std::string& env = "") {
  return runShell(env + (env.empty() ? "" : " ") + "'" + std::string(SERVOTREE_CLI) + "' " + arguments);
}

}  // namespace servotree::test
