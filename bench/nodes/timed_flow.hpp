// An optical-flow backend that forwards to a real one and times every computation on a
// ShareClock, so the flow's share covers servoing, the consistency check and selection alike.
#pragma once

#include <memory>

#include "servotree/servo/flow.hpp"
#include "share_clock.hpp"

namespace servotree::bench {

class TimedFlow : public servo::OpticalFlow {
 public:
  /// `clock` must outlive this backend.
  TimedFlow(std::unique_ptr<servo::OpticalFlow> inner, ShareClock& clock)
      : OpticalFlow(inner->spec()), inner_(std::move(inner)), clock_(clock) {}

 protected:
  cv::Mat computeChecked(const cv::Mat& demo, const cv::Mat& live) override {
    ShareClock::Scope scope(clock_, ShareClock::kFlow);
    return inner_->compute(demo, live);
  }
  cv::Mat computeRegionChecked(const cv::Mat& demo, const cv::Mat& live, const cv::Rect& region) override {
    ShareClock::Scope scope(clock_, ShareClock::kFlow);
    return inner_->computeInRegion(demo, live, region);
  }

 private:
  std::unique_ptr<servo::OpticalFlow> inner_;
  ShareClock& clock_;
};

}  // namespace servotree::bench
