// The progress line of long work (recording a pool, running an evaluation): on a terminal one
// line redrawn in place, erased before any other output so the two never mix; in a log (not a
// terminal) one line per update, so the log stays readable.
#pragma once

#include <chrono>
#include <cstddef>
#include <iosfwd>
#include <string>

namespace servotree::util {

/// "45 s", "3 min 05 s", "2 h 05 min"; "?" for a negative or non-finite time.
std::string formatDuration(double seconds);

/// ", 2.4 demos/min, about 3 min 20 s left" after `done` of `done + remaining` items in
/// `elapsed_s` (`unit` is the items' plural name); ", 12 s so far" while nothing is done yet.
std::string rateAndTimeLeft(std::size_t done, std::size_t remaining, double elapsed_s, const std::string& unit);

class ProgressLine {
 public:
  /// Writes to `out`; redraws in place when `in_place` (by default: when standard error is a
  /// terminal).
  explicit ProgressLine(std::ostream& out);
  ProgressLine(std::ostream& out, bool in_place);

  /// Whether the line is redrawn in place (a terminal).
  bool inPlace() const { return in_place_; }
  /// Seconds since the line was made.
  double elapsedSeconds() const;

  /// Shows `text`: redrawn over the last one on a terminal, a line of its own otherwise.
  void show(const std::string& text);
  /// On a terminal, erases the line shown (before other output to the same terminal).
  void erase();
  /// On a terminal, ends the line shown so that it stays above what follows.
  void keep();

 private:
  std::ostream& out_;
  bool in_place_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace servotree::util
