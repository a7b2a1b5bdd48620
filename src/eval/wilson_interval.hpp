#pragma once
// 95 % Wilson score interval of a success rate: unlike the normal approximation
// p ± 1.96·sqrt(p(1-p)/n) it stays inside [0, 1] and is not zero-width at 0 or n
// successes, which matters for the small per-group counts of the benchmark.
namespace tango::eval {

struct Interval {
  double low = 0;   // fraction, 0..1
  double high = 0;  // fraction, 0..1
};

inline constexpr double kZ95 = 1.959963984540054;  // two-sided 95 % normal quantile

// tango::Error unless 0 <= successes <= trials and trials > 0.
Interval wilsonInterval(int successes, int trials, double z = kZ95);

}  // namespace tango::eval
