#include "servotree/eval/statistics.hpp"

#include <algorithm>
#include <cmath>

namespace servotree::eval {

Interval wilson(long successes, long n) {
  if (n <= 0) return {};
  const double z = 1.959963984540054, p = double(successes) / double(n), z2 = z * z, nn = double(n);
  const double centre = (p + z2 / (2 * nn)) / (1 + z2 / nn);
  const double half = z / (1 + z2 / nn) * std::sqrt(p * (1 - p) / nn + z2 / (4 * nn * nn));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

}  // namespace servotree::eval
