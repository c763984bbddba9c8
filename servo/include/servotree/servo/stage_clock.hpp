// Where the servo library's time goes, for an episode's time split (`servotree eval`): wall
// seconds in optical flow, in rigid fits and in demo ranking, summed over the process.
//
// This is the library's one process-wide mutable state, on purpose: it is a measurement that
// nothing in the library reads back, so it cannot change a result, and threading a clock through
// every flow and fit call would put a parameter on every signature for a report. Stages nest
// exclusively: time in a flow computed while ranking counts as flow, not as ranking.
#pragma once

#include <chrono>

namespace servotree::servo {

enum class Stage { kFlow, kFit, kRanking };

/// Seconds per stage since the process started (or since resetStageTimes()).
struct StageTimes {
  double flow_s = 0;
  double fit_s = 0;
  double ranking_s = 0;  ///< ranking itself: distances, warps and located passes, without its flows and fits
};

StageTimes stageTimes();
void resetStageTimes();

/// Counts the wall time of its scope to `stage`, pausing the enclosing stage of this thread.
class ScopedStage {
 public:
  explicit ScopedStage(Stage stage);
  ~ScopedStage();
  ScopedStage(const ScopedStage&) = delete;
  ScopedStage& operator=(const ScopedStage&) = delete;

 private:
  using Clock = std::chrono::steady_clock;
  void addUntil(Clock::time_point now) const;

  Stage stage_;
  ScopedStage* enclosing_;
  Clock::time_point resumed_;
};

}  // namespace servotree::servo
