#include "eval/trajectory_csv.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "test_util.hpp"

namespace tango::eval {
namespace {

std::vector<TrajectoryStep> twoSteps() {
  TrajectoryStep a;
  a.pose = {{1.0, 0.1, -2.0}, 0.0};
  a.forward_m = 0.05;
  a.controller = "tango";
  a.localization = "localized";
  a.teach_image = 3;
  a.confidence = 0.87654;
  a.nearest_teach_image = 4;
  TrajectoryStep b;
  b.pose = {{1.0, 0.1, -2.05}, 0.0};
  b.turn_rad = -0.1;
  b.collided = true;
  b.controller = "robohop";
  b.localization = "lost";
  return {a, b};
}

TEST(TrajectoryCsv, OneRowPerStepThenTheFinalPose) {
  const std::string csv = trajectoryCsv(twoSteps(), {{1.0, 0.1, -2.05}, -0.1});
  EXPECT_EQ(csv,
            "step,x,y,z,yaw_rad,forward_m,turn_rad,collided,controller,localization,teach_image,confidence,"
            "nearest_teach_image\n"
            "0,1.000000,0.100000,-2.000000,0.000000,0.050000,0.000000,0,tango,localized,3,0.8765,4\n"
            "1,1.000000,0.100000,-2.050000,0.000000,0.000000,-0.100000,1,robohop,lost,,,\n"
            "2,1.000000,0.100000,-2.050000,-0.100000,,,,,,,,\n");
}

TEST(TrajectoryCsv, WritesAtomicallyAndRejectsBadValues) {
  const auto dir = test::tempDir("traj");
  writeTrajectoryCsv(dir / "ep" / "run.csv", twoSteps(), {});
  EXPECT_EQ(test::readBytes(dir / "ep" / "run.csv"), trajectoryCsv(twoSteps(), {}));
  auto bad = twoSteps();
  bad[1].pose.yaw_rad = NAN;
  EXPECT_THROW(trajectoryCsv(bad, {}), Error);
  bad = twoSteps();
  bad[0].controller = "a,b";
  EXPECT_THROW(trajectoryCsv(bad, {}), Error);
  bad = twoSteps();
  bad[0].forward_m = INFINITY;
  EXPECT_THROW(trajectoryCsv(bad, {}), Error);
  bad = twoSteps();
  bad[0].confidence = NAN;
  EXPECT_THROW(trajectoryCsv(bad, {}), Error);
  bad[0].confidence = 1.5;
  EXPECT_THROW(trajectoryCsv(bad, {}), Error);
  EXPECT_THROW(trajectoryCsv({}, {{NAN, 0, 0}, 0}), Error);
  EXPECT_EQ(trajectoryCsv({}, {}), std::string(kTrajectoryCsvHeader) + "\n0,0.000000,0.000000,0.000000,0.000000,,,,,,,,\n");
}

}  // namespace
}  // namespace tango::eval
