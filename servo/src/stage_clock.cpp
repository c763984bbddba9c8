#include "servotree/servo/stage_clock.hpp"

#include <atomic>
#include <cstdint>

namespace servotree::servo {
namespace {

std::atomic<std::int64_t> stage_ns[3];
thread_local ScopedStage* innermost = nullptr;

double seconds(Stage stage) { return double(stage_ns[int(stage)].load(std::memory_order_relaxed)) * 1e-9; }

}  // namespace

StageTimes stageTimes() { return {seconds(Stage::kFlow), seconds(Stage::kFit), seconds(Stage::kRanking)}; }

void resetStageTimes() {
  for (auto& ns : stage_ns) ns.store(0, std::memory_order_relaxed);
}

ScopedStage::ScopedStage(Stage stage) : stage_(stage), enclosing_(innermost), resumed_(Clock::now()) {
  if (enclosing_) enclosing_->addUntil(resumed_);
  innermost = this;
}

ScopedStage::~ScopedStage() {
  const Clock::time_point now = Clock::now();
  addUntil(now);
  innermost = enclosing_;
  if (enclosing_) enclosing_->resumed_ = now;
}

void ScopedStage::addUntil(Clock::time_point now) const {
  stage_ns[int(stage_)].fetch_add(std::chrono::duration_cast<std::chrono::nanoseconds>(now - resumed_).count(),
                                  std::memory_order_relaxed);
}

}  // namespace servotree::servo
