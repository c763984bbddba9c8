#include "args.hpp"

#include <iostream>

#include "command.hpp"

#include <cstdio>
#include <cstdlib>

namespace servotree::cli {

ArgParser::ArgParser(std::string usage, std::string description)
    : usage_(std::move(usage)), description_(std::move(description)) {}

void ArgParser::flag(const std::string& name, bool* value, const std::string& help) {
  specs_.push_back({Spec::Flag, name, "", help, value});
}
void ArgParser::option(const std::string& name, std::string* value, const std::string& value_name,
                       const std::string& help) {
  specs_.push_back({Spec::Option, name, value_name, help, nullptr, value});
}
void ArgParser::repeated(const std::string& name, std::vector<std::string>* values, const std::string& value_name,
                         const std::string& help) {
  specs_.push_back({Spec::Repeated, name, value_name, help, nullptr, nullptr, values});
}
void ArgParser::positional(const std::string& name, std::string* value, const std::string& help, bool required) {
  specs_.push_back({Spec::Positional, name, "", help, nullptr, value, nullptr, required});
}

bool ArgParser::parse(const std::vector<std::string>& args, std::string& error, bool& help_requested) {
  help_requested = false;
  std::vector<Spec*> positionals;
  for (auto& spec : specs_)
    if (spec.kind == Spec::Positional) positionals.push_back(&spec);
  std::size_t next_positional = 0;
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string arg = args[i];
    if (arg == "--help" || arg == "-h") {
      help_requested = true;
      return true;
    }
    if (arg.size() > 2 && arg.compare(0, 2, "--") == 0) {
      std::string inline_value;
      bool has_inline = false;
      if (auto eq = arg.find('='); eq != std::string::npos) {
        inline_value = arg.substr(eq + 1);
        arg = arg.substr(0, eq);
        has_inline = true;
      }
      Spec* match = nullptr;
      for (auto& spec : specs_)
        if (spec.kind != Spec::Positional && spec.name == arg) match = &spec;
      if (!match) {
        error = "unknown option '" + arg + "' (see --help)";
        return false;
      }
      if (match->kind == Spec::Flag) {
        if (has_inline) {
          error = "option '" + arg + "' takes no value";
          return false;
        }
        *match->flag = true;
        continue;
      }
      std::string value;
      if (has_inline) {
        value = inline_value;
      } else {
        if (i + 1 >= args.size()) {
          error = "option '" + arg + "' needs a value (" + match->value_name + ")";
          return false;
        }
        value = args[++i];
      }
      if (match->kind == Spec::Option) *match->value = value;
      else match->values->push_back(value);
      continue;
    }
    if (next_positional >= positionals.size()) {
      error = "unexpected argument '" + arg + "' (see --help)";
      return false;
    }
    *positionals[next_positional++]->value = arg;
  }
  for (std::size_t i = next_positional; i < positionals.size(); ++i) {
    if (positionals[i]->required) {
      error = "missing argument " + positionals[i]->name + " (see --help)";
      return false;
    }
  }
  return true;
}

std::string ArgParser::helpText() const {
  std::string text = "usage: " + usage_ + "\n\n" + description_ + "\n";
  bool header = false;
  for (const auto& spec : specs_) {
    if (!header) {
      text += "\n";
      header = true;
    }
    std::string left = spec.kind == Spec::Positional ? spec.name
                       : spec.kind == Spec::Flag     ? spec.name
                                                     : spec.name + " " + spec.value_name;
    if (left.size() < 26) left.resize(26, ' ');
    else left += "\n" + std::string(28, ' ');
    text += "  " + left + spec.help + (spec.kind == Spec::Repeated ? " (repeatable)" : "") + "\n";
  }
  text += "  --help                    show this text\n";
  return text;
}

std::optional<int> ArgParser::parseOrExit(const std::vector<std::string>& args, const std::string& command) {
  std::string error;
  bool help = false;
  if (!parse(args, error, help)) {
    std::cerr << command << ": " << error << "\n";
    return kInvalidInput;
  }
  if (help) {
    std::cout << helpText();
    return kSuccess;
  }
  return std::nullopt;
}

bool parseLong(const std::string& text, long& value) {
  if (text.empty()) return false;
  char* end = nullptr;
  value = std::strtol(text.c_str(), &end, 10);
  return end && *end == '\0';
}

std::vector<std::string> withJobsSpelledOut(const std::vector<std::string>& raw) {
  std::vector<std::string> args;
  for (const std::string& a : raw) {
    if (a == "-j") args.push_back("--jobs");
    else if (a.size() > 2 && a.compare(0, 2, "-j") == 0) args.insert(args.end(), {"--jobs", a.substr(2)});
    else args.push_back(a);
  }
  return args;
}

}  // namespace servotree::cli
