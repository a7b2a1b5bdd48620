#include "nav/lost_recovery.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"

namespace tango::nav {
namespace {

LostRecoveryConfig turnAfter(int steps, double turn = 0.5, double max_turn = 2.0) {
  LostRecoveryConfig c;
  c.after_steps = steps;
  c.turn_rad = turn;
  c.max_turn_rad = max_turn;
  return c;
}

TEST(LostRecovery, OffAtZeroSteps) {
  LostRecovery r(turnAfter(0));
  for (int i = 0; i < 50; ++i) EXPECT_FALSE(r.step(true));
}

TEST(LostRecovery, TurnsAfterTheLostStretchUntilAWholeTurnThenDrivesOn) {
  LostRecovery r(turnAfter(3));
  for (int i = 0; i < 3; ++i) EXPECT_FALSE(r.step(true)) << "lost step " << i << ": the controller still drives";
  for (int i = 0; i < 4; ++i) {  // 4 x 0.5 rad = max_turn_rad
    const auto turn = r.step(true);
    ASSERT_TRUE(turn) << "turn step " << i;
    EXPECT_EQ(turn->v_m, 0.0);
    EXPECT_EQ(turn->yaw_rad, 0.5);  // right: nothing localised turned it
  }
  for (int i = 0; i < 3; ++i) EXPECT_FALSE(r.step(true)) << "after the whole turn the controller drives again";
  EXPECT_TRUE(r.step(true)) << "then it turns again";
}

TEST(LostRecovery, AMatchEndsTheTurnAndRestartsTheCount) {
  LostRecovery r(turnAfter(2));
  EXPECT_FALSE(r.step(true));
  EXPECT_FALSE(r.step(true));
  EXPECT_TRUE(r.step(true));
  EXPECT_FALSE(r.step(false));
  EXPECT_FALSE(r.step(true));
  EXPECT_FALSE(r.step(true));
  EXPECT_TRUE(r.step(true));
}

TEST(LostRecovery, TurnsToTheSideTheRobotLastTurnedWhileLocalised) {
  LostRecovery r(turnAfter(1));
  EXPECT_FALSE(r.step(false));
  r.observe(false, {0.05, 0.0});   // straight on: keeps the side
  r.observe(false, {0.05, -0.1});  // localised, turning left
  EXPECT_FALSE(r.step(true));
  r.observe(true, {0.05, 0.3});  // lost: the controller heads for the farthest point, which says nothing
  const auto turn = r.step(true);
  ASSERT_TRUE(turn);
  EXPECT_EQ(turn->yaw_rad, -0.5);
  r.reset();
  EXPECT_FALSE(r.step(true));
  EXPECT_EQ(r.step(true)->yaw_rad, 0.5) << "reset forgets the side";
}

TEST(LostRecovery, RejectsBadSettings) {
  for (const auto& c : {turnAfter(-1), turnAfter(2, 0.0), turnAfter(2, 4.0), turnAfter(2, 0.5, 0.4),
                        turnAfter(2, std::nan(""))})
    EXPECT_THROW(c.validate(), Error);
  EXPECT_NO_THROW(turnAfter(0).validate());
  EXPECT_NO_THROW(LostRecoveryConfig{}.validate());
}

}  // namespace
}  // namespace tango::nav
