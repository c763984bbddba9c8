// The evaluation's confidence intervals (docs/eval.md): 95 % Wilson score intervals, which stay
// inside [0, 1] and are sensible at 0 and n successes.
#pragma once

namespace servotree::eval {

/// A 95 % Wilson score interval for k successes out of n (both 0 when n is 0).
struct Interval {
  double low = 0, high = 0;
};
Interval wilson(long successes, long n);

}  // namespace servotree::eval
