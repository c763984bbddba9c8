// Runs the `servotree` command and captures its exit status, stdout and stderr.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

namespace servotree::cli_tests {

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
  /// The last line of stdout (where --print-blackboard puts its JSON).
  std::string lastLine() const {
    std::string text = out;
    while (!text.empty() && text.back() == '\n') text.pop_back();
    const auto newline = text.rfind('\n');
    return newline == std::string::npos ? text : text.substr(newline + 1);
  }
};

inline std::string sourcePath(const std::string& relative) { return std::string(SERVOTREE_SOURCE_DIR) + "/" + relative; }

/// Runs `servotree ARGS` (ARGS already quoted for the shell).
inline CommandResult runServotree(const std::string& args) {
  const std::string err_file = "/tmp/servotree_cli_test_" + std::to_string(::getpid()) + ".err";
  const std::string command = std::string("'") + SERVOTREE_EXE + "' " + args + " 2>'" + err_file + "'";
  CommandResult result;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return result;
  char buffer[4096];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof(buffer), pipe)) > 0) result.out.append(buffer, n);
  const int status = ::pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream err(err_file);
  std::stringstream text;
  text << err.rdbuf();
  result.err = text.str();
  std::remove(err_file.c_str());
  return result;
}

}  // namespace servotree::cli_tests
