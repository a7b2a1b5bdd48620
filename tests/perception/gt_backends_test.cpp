#include "perception/gt/gt_backends.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "core/error.hpp"

namespace tango::perception {
namespace {

// 20×10 frame: instance 5 fills the left 10 columns (100 px), 7 a 4×5 block (20 px),
// 9 a 3×3 block (9 px), the rest 0.
Observation makeFrame() {
  Observation obs;
  obs.rgb = cv::Mat(10, 20, CV_8UC3, cv::Scalar(1, 2, 3));
  obs.depth = cv::Mat(10, 20, CV_32FC1, cv::Scalar(2.f));
  obs.instances = cv::Mat(10, 20, CV_32SC1, cv::Scalar(0));
  obs.instances(cv::Rect(0, 0, 10, 10)).setTo(5);
  obs.instances(cv::Rect(12, 2, 4, 5)).setTo(7);
  obs.instances(cv::Rect(17, 6, 3, 3)).setTo(9);
  return obs;
}

TEST(GtSegmenter, OneSegmentPerInstanceAboveThresholdAreaDescending) {
  GtConfig config;
  config.min_area_fraction = 0.05;  // ceil(0.05·200) = 10 px: instance 9 (9 px) is dropped
  const auto seg = makeGtSegmenter(config, {});
  const Segments s = seg->segment(makeFrame());
  s.validate();
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s.items[0].instance_id, 5u);
  EXPECT_EQ(s.items[0].area, 100);
  EXPECT_EQ(s.items[0].bbox, cv::Rect(0, 0, 10, 10));
  EXPECT_FLOAT_EQ(s.items[0].centroid.x(), 4.5f);
  EXPECT_EQ(s.items[1].instance_id, 7u);
  EXPECT_EQ(s.items[1].bbox, cv::Rect(12, 2, 4, 5));
  EXPECT_FLOAT_EQ(s.items[1].centroid.y(), 4.0f);
}

TEST(GtSegmenter, ThresholdIsStrictlyGreater) {
  GtConfig config;
  config.min_area_fraction = 0.045;  // ceil(9) = 9: a 9 px instance is not "> 9"
  EXPECT_EQ(makeGtSegmenter(config, {})->segment(makeFrame()).size(), 2u);
  config.min_area_fraction = 0.04;  // ceil(8) = 8: now it is kept
  EXPECT_EQ(makeGtSegmenter(config, {})->segment(makeFrame()).size(), 3u);
}

TEST(GtSegmenter, EqualAreasOrderedById) {
  Observation obs = makeFrame();
  obs.instances.setTo(0);
  obs.instances(cv::Rect(0, 0, 5, 5)).setTo(8);
  obs.instances(cv::Rect(10, 0, 5, 5)).setTo(3);
  GtConfig config;
  const Segments s = makeGtSegmenter(config, {})->segment(obs);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s.items[0].instance_id, 3u);
  EXPECT_EQ(s.items[1].instance_id, 8u);
}

TEST(GtSegmenter, RejectsFramesWithoutInstancesOrBadTypes) {
  const auto seg = makeGtSegmenter({}, {});
  Observation obs = makeFrame();
  obs.instances = cv::Mat();
  EXPECT_THROW(seg->segment(obs), Error);
  obs = makeFrame();
  obs.instances.convertTo(obs.instances, CV_16UC1);
  EXPECT_THROW(seg->segment(obs), Error);
  GtConfig bad;
  bad.min_area_fraction = -0.1;
  EXPECT_THROW(makeGtSegmenter(bad, {}), Error);
  bad.min_area_fraction = std::nan("");
  EXPECT_THROW(bad.validate(), Error);
}

TEST(GtSegmentMatcher, MatchesSameInstanceWithAreaRatioTest) {
  const auto seg = makeGtSegmenter({}, {});
  const auto matcher = makeGtSegmentMatcher();
  Observation a = makeFrame(), b = makeFrame();
  b.instances.setTo(0);
  b.instances(cv::Rect(0, 0, 4, 10)).setTo(5);    // 40 px vs 100: ratio 0.4
  b.instances(cv::Rect(10, 0, 5, 4)).setTo(7);    // 20 px vs 20: ratio 1
  b.instances(cv::Rect(15, 5, 5, 5)).setTo(11);   // not in a
  const Segments sa = seg->segment(a), sb = seg->segment(b);
  const auto fa = matcher->extract(a, sa), fb = matcher->extract(b, sb);
  const auto loose = matcher->match(*fa, sa, *fb, sb, false);
  ASSERT_EQ(loose.size(), 2u);  // 5↔5 and 7↔7; 9 is absent in b
  for (const auto& m : loose) {
    EXPECT_EQ(sa.items[m.source].instance_id, sb.items[m.target].instance_id);
    EXPECT_EQ(m.votes, 1);
    EXPECT_EQ(m.score, 1.0);
  }
  const auto strict = matcher->match(*fa, sa, *fb, sb, true);
  ASSERT_EQ(strict.size(), 1u);  // the 0.4 area ratio fails "> 0.5"
  EXPECT_EQ(sa.items[strict[0].source].instance_id, 7u);
}

class OtherFeatures : public FrameFeatures {};

TEST(GtSegmentMatcher, RejectsForeignOrStaleFeatures) {
  const auto seg = makeGtSegmenter({}, {});
  const auto matcher = makeGtSegmentMatcher();
  const Observation a = makeFrame();
  const Segments sa = seg->segment(a);
  const auto fa = matcher->extract(a, sa);
  OtherFeatures other;
  EXPECT_THROW(matcher->match(*fa, sa, other, sa, false), Error);
  Segments fewer = sa;
  fewer.items.pop_back();
  EXPECT_THROW(matcher->match(*fa, fewer, *fa, sa, false), Error);
}

TEST(GtTraversability, MarksInstancesOfTraversableCategories) {
  const InstanceCategories categories({{5, "floor"}, {7, "chair"}, {9, "rug"}});
  PerceptionContext context;
  context.categories = &categories;
  const auto trav = makeGtTraversability(context);
  const Observation obs = makeFrame();
  const cv::Mat t = trav->traversable(obs, {}, obs.depth);
  ASSERT_EQ(t.type(), CV_8UC1);
  EXPECT_EQ(t.at<uchar>(0, 0), 1);   // floor
  EXPECT_EQ(t.at<uchar>(3, 13), 0);  // chair
  EXPECT_EQ(t.at<uchar>(7, 18), 1);  // rug
  EXPECT_EQ(t.at<uchar>(0, 19), 0);  // no instance
  EXPECT_EQ(cv::countNonZero(t), 109);  // 100 floor + 9 rug
  EXPECT_THROW(makeGtTraversability({}), Error);
  Observation no_ids = obs;
  no_ids.instances = cv::Mat();
  EXPECT_THROW(trav->traversable(no_ids, {}, obs.depth), Error);
}

TEST(SensorDepth, ReturnsTheSensorsDepthOrFails) {
  const auto d = makeSensorDepth();
  Observation obs = makeFrame();
  EXPECT_EQ(d->depth(obs).at<float>(3, 3), 2.f);
  obs.depth = cv::Mat();
  EXPECT_THROW(d->depth(obs), Error);
}

TEST(PerceptionFactory, GtPresetBuildsGtBackends) {
  const PerceptionConfig config = perceptionPreset("gt");
  PerceptionContext context;
  EXPECT_NE(makeSegmenter(config, context), nullptr);
  EXPECT_NE(makeSegmentMatcher(config, context), nullptr);
  EXPECT_NE(makeDepthSource(config, context), nullptr);
  EXPECT_THROW(makeTraversability(config, context), Error);  // no category table
}

}  // namespace
}  // namespace tango::perception
