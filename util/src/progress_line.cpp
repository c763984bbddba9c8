#include "servotree/util/progress_line.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <ostream>
#include <sstream>

namespace servotree::util {

std::string formatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = std::lround(seconds);
  char text[48];
  if (s < 60) std::snprintf(text, sizeof text, "%ld s", s);
  else if (s < 3600) std::snprintf(text, sizeof text, "%ld min %02ld s", s / 60, s % 60);
  else std::snprintf(text, sizeof text, "%ld h %02ld min", s / 3600, (s % 3600) / 60);
  return text;
}

std::string rateAndTimeLeft(std::size_t done, std::size_t remaining, double elapsed_s, const std::string& unit) {
  std::ostringstream text;
  if (done == 0 || elapsed_s <= 0) {
    text << ", " << formatDuration(elapsed_s) << " so far";
    return text.str();
  }
  text << ", " << std::fixed << std::setprecision(1) << 60.0 * static_cast<double>(done) / elapsed_s << " " << unit
       << "/min";
  if (remaining > 0)
    text << ", about " << formatDuration(static_cast<double>(remaining) * elapsed_s / static_cast<double>(done))
         << " left";
  return text.str();
}

ProgressLine::ProgressLine(std::ostream& out) : ProgressLine(out, ::isatty(STDERR_FILENO) == 1) {}

ProgressLine::ProgressLine(std::ostream& out, bool in_place) : out_(out), in_place_(in_place) {}

double ProgressLine::elapsedSeconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void ProgressLine::show(const std::string& text) {
  if (in_place_) {
    out_ << "\r\033[K" << text << std::flush;
    shown_ = true;
  } else {
    out_ << text << "\n" << std::flush;
  }
}

void ProgressLine::keep() {
  if (in_place_ && shown_) out_ << "\n" << std::flush;
  shown_ = false;
}

void ProgressLine::erase() {
  if (in_place_ && shown_) out_ << "\r\033[K" << std::flush;
  shown_ = false;
}

}  // namespace servotree::util
