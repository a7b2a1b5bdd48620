#include "nav/velocity.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"

namespace tango::nav {
namespace {

TEST(VelocityCommand, DisplacementOverTheStepTimeTurningLeftPositive) {
  const VelocityCommand v = velocityCommand({0.05, -0.02}, 0.2, {});
  EXPECT_DOUBLE_EQ(v.linear_m_s, 0.25);     // 0.05 m in 0.2 s
  EXPECT_DOUBLE_EQ(v.angular_rad_s, 0.1);   // yaw -0.02 rad (left) in 0.2 s: +0.1 rad/s (REP 103)
  EXPECT_FALSE(v.limited);
}

TEST(VelocityCommand, LimitsScaleBothToKeepTheArc) {
  VelocityConfig limits;
  limits.max_linear_m_s = 0.3;
  limits.max_angular_rad_s = 0.5;
  const VelocityCommand v = velocityCommand({0.05, 0.1}, 0.1, limits);  // 0.5 m/s, -1 rad/s asked
  EXPECT_TRUE(v.limited);
  EXPECT_NEAR(v.angular_rad_s, -0.5, 1e-12);  // the yaw rate binds: scale 0.5
  EXPECT_NEAR(v.linear_m_s, 0.25, 1e-12);
  EXPECT_NEAR(v.linear_m_s / v.angular_rad_s, 0.5 / -1.0, 1e-12);  // same turning radius
  const VelocityCommand fast = velocityCommand({0.2, 0.0}, 0.1, limits);  // 2 m/s straight
  EXPECT_NEAR(fast.linear_m_s, 0.3, 1e-12);
}

TEST(VelocityCommand, BadStepTimeOrDisplacementIsAnError) {
  EXPECT_THROW(velocityCommand({0.05, 0.0}, 0.0, {}), Error);
  EXPECT_THROW(velocityCommand({0.05, 0.0}, -1.0, {}), Error);
  EXPECT_THROW(velocityCommand({std::nan(""), 0.0}, 0.1, {}), Error);
}

}  // namespace
}  // namespace tango::nav
