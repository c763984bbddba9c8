// The exceptions the engine throws. Every message says what went wrong and where:
// a TreeLoadError carries the file and line of the XML element it is about.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

#include "servotree/bt/limits.hpp"

namespace servotree::bt {

/// `text` with every byte that does not belong to a valid UTF-8 sequence replaced by U+FFFD,
/// so that it can go into a message, a terminal or JSON.
std::string toValidUtf8(std::string_view text);
/// How many leading bytes of `text` (at most `max_bytes`) are whole valid UTF-8 characters.
std::size_t validUtf8Prefix(std::string_view text, std::size_t max_bytes = std::string_view::npos);
/// `text` fit to quote in a message: valid UTF-8, and when longer than `max_bytes` cut there
/// with "... (N bytes)" appended.
std::string quoteForMessage(std::string_view text, std::size_t max_bytes = limits::kMaxQuotedBytes);
/// As quoteForMessage, but the part shown is the one around byte `position` (where a script
/// went wrong), with "..." where text was left out.
std::string excerptAround(std::string_view text, std::size_t position,
                          std::size_t max_bytes = limits::kMaxQuotedBytes);

/// A programming error in a node implementation (e.g. a synchronous action returned RUNNING).
/// The message is made valid UTF-8 and cut to limits::kMaxMessageBytes.
class LogicError : public std::logic_error {
 public:
  explicit LogicError(const std::string& message)
      : std::logic_error(quoteForMessage(message, limits::kMaxMessageBytes)) {}
  explicit LogicError(const char* message) : LogicError(std::string(message)) {}
};

/// Something failed while ticking: a port could not be read, a script could not be evaluated.
/// The message is made valid UTF-8 and cut to limits::kMaxMessageBytes.
class RuntimeError : public std::runtime_error {
 public:
  explicit RuntimeError(const std::string& message)
      : std::runtime_error(quoteForMessage(message, limits::kMaxMessageBytes)) {}
  explicit RuntimeError(const char* message) : RuntimeError(std::string(message)) {}
};

/// A tree could not be loaded or instantiated. what() is "FILE:LINE: message" (or
/// "FILE: message" when no line applies; "<string>" stands for a tree given as text), made
/// valid UTF-8 and cut to limits::kMaxMessageBytes.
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
/// what() quotes only the part of a long script around the position; script() is all of it.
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
