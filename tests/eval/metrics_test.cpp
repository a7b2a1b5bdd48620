#include "eval/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"

namespace tango::eval {
namespace {

TEST(Metrics, PathLengthIgnoresHeight) {
  // A 3-4-5 triangle leg in xz plus a height change that is not travel.
  const std::vector<Vec3d> path{{0, 0, 0}, {3, 0.1, 0}, {3, 0.1, 4}};
  EXPECT_DOUBLE_EQ(pathLength(path), 7.0);
  EXPECT_DOUBLE_EQ(pathLength({}), 0.0);
  EXPECT_THROW(pathLength({{0, 0, 0}, {NAN, 0, 0}}), Error);
}

TEST(Metrics, SplIsShortestOverMaxOfShortestAndTravelled) {
  EXPECT_DOUBLE_EQ(spl(true, 4.0, 8.0), 0.5);   // detour twice as long
  EXPECT_DOUBLE_EQ(spl(true, 4.0, 3.0), 1.0);   // stopped 1 m early, inside the radius
  EXPECT_DOUBLE_EQ(spl(false, 4.0, 4.0), 0.0);  // failures score 0
  EXPECT_DOUBLE_EQ(spl(true, 0.0, 0.0), 1.0);   // started at the goal
  EXPECT_THROW(spl(true, -1.0, 2.0), Error);
  EXPECT_THROW(spl(true, 1.0, INFINITY), Error);
}

TEST(Metrics, ProgressClampsAtZero) {
  EXPECT_DOUBLE_EQ(progress(false, 4.0, 1.0), 0.75);
  EXPECT_DOUBLE_EQ(progress(false, 4.0, 9.0), 0.0);
  EXPECT_DOUBLE_EQ(progress(true, 4.0, 9.0), 1.0);
}

TEST(Metrics, NearestTeachPoseWeighsHeadingWhereTheRunTurnsInPlace) {
  // A run along +x, then three in-place turns at x = 1 (0.5, 1.0, 1.5 rad).
  const auto pose = [](double x, double yaw) {
    Pose p;
    p.position = Vec3d(x, 0.0, 0.0);
    p.yaw_rad = yaw;
    return p;
  };
  const std::vector<Pose> teach{pose(0, 0), pose(0.5, 0), pose(1, 0), pose(1, 0.5), pose(1, 1.0), pose(1, 1.5)};
  EXPECT_EQ(nearestTeachPose(teach, pose(0.6, 0.0), 5), 1);
  EXPECT_EQ(nearestTeachPose(teach, pose(1.0, 1.1), 5), 4);  // the heading picks among poses at one place
  EXPECT_EQ(nearestTeachPose(teach, pose(1.0, 1.4), 3), 3);  // poses after `last` are not candidates
  // Headings wrap: -3 rad is 1.78 rad from 1.5 across ±π (4.5 without wrapping, and pose 2 would win).
  EXPECT_EQ(nearestTeachPose(teach, pose(1.0, -3.0), 5), 5);
  EXPECT_EQ(nearestTeachPose(teach, pose(1.0, 2 * 3.14159265358979 + 1.0), 5), 4);
  // Off the path, distance and heading add: 0.2 m + 0.2 rad (pose 2) beats 0.2 m + 0.3 rad (pose 3).
  EXPECT_EQ(nearestTeachPose(teach, pose(0.8, 0.2), 5), 2);
  EXPECT_THROW(nearestTeachPose({}, pose(0, 0), 0), Error);
  EXPECT_THROW(nearestTeachPose(teach, pose(0, 0), 6), Error);
}

TEST(Metrics, OutcomeNamesRoundTrip) {
  for (Outcome o : {Outcome::kSuccess, Outcome::kExceededSteps, Outcome::kError})
    EXPECT_EQ(outcomeFromName(outcomeName(o)), o);
  EXPECT_THROW(outcomeFromName("won"), Error);
}

}  // namespace
}  // namespace tango::eval
