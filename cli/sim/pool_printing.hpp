// How `servotree record --seeds ...` (and `run --sim` recording its default pool) shows a pool
// being recorded: one line per demo on stdout (`circle_3  ok  222 frames  2.4 s`), notes and the
// progress line on stderr (util::ProgressLine), then the summary, the dry-run listing or why the
// input is refused.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "servotree/sim_servo/pool_recording.hpp"
#include "servotree/util/progress_line.hpp"

namespace servotree::cli {

class PoolPrinter : public sim_servo::PoolObserver {
 public:
  void note(const std::string& line) override;
  void starting(const sim_servo::PoolRecording& pool) override;
  void demoFinished(const sim_servo::PoolRecording& pool, std::size_t job) override;
  void tick(const sim_servo::PoolRecording& pool) override;

  /// Prints what recordPool() returned and gives the exit status: 0 every demo present, 1 some
  /// expert episode failed or a job hit an error, 2 invalid input.
  int report(const sim_servo::PoolRecording& pool);

 private:
  void drawProgress(const sim_servo::PoolRecording& pool, bool after_demo);
  void erase();

  std::optional<util::ProgressLine> progress_;  // from the start of recording
  std::size_t name_width_ = 4;
};

}  // namespace servotree::cli
