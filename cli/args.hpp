// A small command-line parser shared by the subcommands: flags, options with a value,
// repeatable options and positional arguments, with a generated --help text.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace servotree::cli {

class ArgParser {
 public:
  ArgParser(std::string usage, std::string description);

  void flag(const std::string& name, bool* value, const std::string& help);
  void option(const std::string& name, std::string* value, const std::string& value_name, const std::string& help);
  void repeated(const std::string& name, std::vector<std::string>* values, const std::string& value_name,
                const std::string& help);
  void positional(const std::string& name, std::string* value, const std::string& help, bool required = true);

  /// Parses `args`. Returns false with `error` set on bad input; sets `help_requested` on --help.
  bool parse(const std::vector<std::string>& args, std::string& error, bool& help_requested);
  std::string helpText() const;

  /// parse() for a command named `command` ("servotree run"): on bad input prints the error to
  /// stderr and returns kInvalidInput, on --help prints the help and returns kSuccess; returns
  /// nothing when the command should go on.
  std::optional<int> parseOrExit(const std::vector<std::string>& args, const std::string& command);

 private:
  struct Spec {
    enum Kind { Flag, Option, Repeated, Positional } kind;
    std::string name;
    std::string value_name;
    std::string help;
    bool* flag = nullptr;
    std::string* value = nullptr;
    std::vector<std::string>* values = nullptr;
    bool required = false;
  };
  std::string usage_;
  std::string description_;
  std::vector<Spec> specs_;
};

/// `args` with `-j N` and `-jN` spelled `--jobs N`: how everyone writes a worker count, for a
/// parser that knows long options only.
std::vector<std::string> withJobsSpelledOut(const std::vector<std::string>& args);

/// Parses a whole decimal number for an option; false if `text` is not one.
bool parseLong(const std::string& text, long& value);

}  // namespace servotree::cli
