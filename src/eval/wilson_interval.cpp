#include "eval/wilson_interval.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace tango::eval {

Interval wilsonInterval(int successes, int trials, double z) {
  require(trials > 0, "wilson interval: {} trials: expected > 0", trials);
  require(successes >= 0 && successes <= trials, "wilson interval: {} successes of {} trials: expected 0..{}",
          successes, trials, trials);
  require(std::isfinite(z) && z > 0.0, "wilson interval: z = {}: expected finite and > 0", z);
  const double n = trials, p = successes / n, z2 = z * z;
  const double centre = (p + z2 / (2 * n)) / (1 + z2 / n);
  const double half = z / (1 + z2 / n) * std::sqrt(p * (1 - p) / n + z2 / (4 * n * n));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

}  // namespace tango::eval
