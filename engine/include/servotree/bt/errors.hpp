// The exceptions the engine throws. Every message says what went wrong and where:
// a TreeLoadError carries the file and line of the XML element it is about.
#pragma once

#include <stdexcept>
#include <string>

namespace servotree::bt {

/// A programming error in a node implementation (e.g. a synchronous action returned RUNNING).
class LogicError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

/// Something failed while ticking: a port could not be read, a script could not be evaluated.
class RuntimeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A tree could not be loaded or instantiated. what() is "FILE:LINE: message" (or
/// "FILE: message" when no line applies; "<string>" stands for a tree given as text).
class TreeLoadError : public std::runtime_error {
 public:
  TreeLoadError(std::string file, int line, std::string message);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_;
  std::string message_;
};

/// A script could not be parsed: the position is the 0-based character offset in the script.
class ScriptError : public std::runtime_error {
 public:
  ScriptError(std::string script, std::size_t position, std::string problem);
  const std::string& script() const { return script_; }
  std::size_t position() const { return position_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string script_;
  std::size_t position_;
  std::string problem_;
};

}  // namespace servotree::bt
