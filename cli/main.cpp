// `servotree`: the command line of the behaviour-tree executive. Subcommands: docs/cli.md.
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "command.hpp"

namespace {
void printUsage(std::ostream& out) {
  out << "usage: servotree COMMAND [ARGS...]\n\n"
         "A behaviour-tree task executive for conditional visual servoing.\n\ncommands:\n";
  for (const auto& command : servotree::cli::registeredCommands()) {
    std::string name = command.name;
    name.resize(std::max<std::size_t>(name.size() + 2, 12), ' ');
    out << "  " << name << command.summary << "\n";
  }
  out << "\n'servotree COMMAND --help' describes each command.\n"
         "Exit status: 0 success, 1 failure, 2 invalid input.\n";
}
}  // namespace

int main(int argc, char** argv) {
  using namespace servotree::cli;
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    printUsage(std::cerr);
    return kInvalidInput;
  }
  if (args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    printUsage(std::cout);
    return kSuccess;
  }
  // Commands like "sim snapshot" are registered under their full name.
  for (std::size_t words = std::min<std::size_t>(2, args.size()); words >= 1; --words) {
    std::string name = args[0];
    for (std::size_t i = 1; i < words; ++i) name += " " + args[i];
    for (const auto& command : registeredCommands()) {
      if (command.name == name) {
        try {
          return command.run(std::vector<std::string>(args.begin() + words, args.end()));
        } catch (const std::exception& e) {
          std::cerr << "servotree " << name << ": " << e.what() << "\n";
          return kInvalidInput;
        }
      }
    }
  }
  std::cerr << "servotree: unknown command '" << args[0] << "'\n\n";
  printUsage(std::cerr);
  return kInvalidInput;
}
