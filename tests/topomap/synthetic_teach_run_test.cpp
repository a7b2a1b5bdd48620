#include "topomap/synthetic_teach_run.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "core/error.hpp"

namespace tango::topomap {
namespace {

TEST(SyntheticTeachRun, DeterministicPerSeedAndConsistentFrames) {
  SyntheticTeachConfig c;
  c.image_count = 5;
  const auto a = makeSyntheticTeachRun(c), b = makeSyntheticTeachRun(c);
  c.seed = 2;
  const auto other = makeSyntheticTeachRun(c);
  ASSERT_EQ(a.frames.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    validateObservation(a.frames[i], "synthetic");
    EXPECT_EQ(cv::norm(a.frames[i].instances, b.frames[i].instances, cv::NORM_INF), 0);
    EXPECT_EQ(cv::norm(a.frames[i].rgb, b.frames[i].rgb, cv::NORM_INF), 0);
  }
  EXPECT_GT(cv::norm(a.frames[0].instances, other.frames[0].instances, cv::NORM_INF), 0);
  // Frame k is the view at offset k·step; the goal object is visible in the last frame.
  EXPECT_EQ(cv::norm(renderSyntheticView(a, 3 * c.step_px).instances, a.frames[3].instances, cv::NORM_INF), 0);
  EXPECT_GT(cv::countNonZero(a.frames.back().instances == static_cast<int>(a.goal_instance_id)), 0);
  // Objects move left by step_px per frame.
  EXPECT_EQ(a.frames[1].instances.at<int>(60, 100), a.frames[0].instances.at<int>(60, 100 + c.step_px));
}

TEST(SyntheticTeachRun, RejectsBadConfig) {
  SyntheticTeachConfig c;
  c.image_count = 0;
  EXPECT_THROW(makeSyntheticTeachRun(c), Error);
  c = {};
  c.step_px = 320;
  EXPECT_THROW(makeSyntheticTeachRun(c), Error);
}

}  // namespace
}  // namespace tango::topomap
