#include "command.hpp"

#include <algorithm>

namespace servotree::cli {
namespace {
std::vector<Command>& table() {
  static std::vector<Command> commands;
  return commands;
}
}  // namespace

bool registerCommand(Command command) {
  auto& commands = table();
  commands.push_back(std::move(command));
  std::sort(commands.begin(), commands.end(), [](const Command& a, const Command& b) { return a.name < b.name; });
  return true;
}

const std::vector<Command>& registeredCommands() { return table(); }

}  // namespace servotree::cli
