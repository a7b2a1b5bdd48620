#include "control/pid.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"

namespace tango::control {
namespace {

TEST(Pid, ProportionalOnlyIsKpTimesError) {
  Pid pid;  // kp 0.25, ki = kd = 0 (docs/reference.md §11.7)
  EXPECT_DOUBLE_EQ(pid.control(M_PI / 4, 0.0, 0.1), 0.25 * M_PI / 4);  // 45° → 11.25°
}

TEST(Pid, IntegralAndDerivativeKeepStateUntilReset) {
  Pid pid(PidGains{1.0, 2.0, 0.5, 0.0});
  // error 1: integral 0.1, derivative (1 - 0) / 0.1 = 10 → 1 + 0.2 + 5
  EXPECT_DOUBLE_EQ(pid.control(1.0, 0.0, 0.1), 6.2);
  // error 1 again: integral 0.2, derivative 0 → 1 + 0.4
  EXPECT_DOUBLE_EQ(pid.control(1.0, 0.0, 0.1), 1.4);
  pid.reset();
  EXPECT_DOUBLE_EQ(pid.control(1.0, 0.0, 0.1), 6.2);
}

TEST(Pid, RejectsBadInput) {
  Pid pid;
  EXPECT_THROW(pid.control(NAN, 0, 0.1), Error);
  EXPECT_THROW(pid.control(0, 0, 0), Error);
}

}  // namespace
}  // namespace tango::control
