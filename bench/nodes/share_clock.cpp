#include "share_clock.hpp"

namespace servotree::bench {

const char* ShareClock::name(Share share) {
  switch (share) {
    case kPhysics: return "physics";
    case kRendering: return "rendering";
    case kCommands: return "commands";
    case kFlow: return "flow";
    case kFitting: return "fitting";
    case kRanking: return "ranking";
    case kTableCheck: return "table_check";
    case kShareCount: break;
  }
  return "?";
}

ShareClock::Scope::Scope(ShareClock& clock, Share share)
    : clock_(clock), share_(share), outer_(clock.open_), start_(std::chrono::steady_clock::now()) {
  clock_.open_ = this;
}

ShareClock::Scope::~Scope() {
  const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  clock_.exclusive_s_[share_] += elapsed_s - inner_s_;
  clock_.inclusive_s_[share_] += elapsed_s;
  if (outer_) outer_->inner_s_ += elapsed_s;
  clock_.open_ = outer_;
}

void ShareClock::charge(Share share, double seconds) {
  exclusive_s_[share] += seconds;
  inclusive_s_[share] += seconds;
  if (open_) open_->inner_s_ += seconds;
}

double ShareClock::timedSeconds() const {
  double sum = 0.0;
  for (double s : exclusive_s_) sum += s;
  return sum;
}

void ShareClock::reset() {
  exclusive_s_.fill(0.0);
  inclusive_s_.fill(0.0);
}

}  // namespace servotree::bench
