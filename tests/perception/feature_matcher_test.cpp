#include "perception/classical/feature_matcher.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/error.hpp"
#include "perception/classical/graph_segmenter.hpp"
#include "perception/classical_fixtures.hpp"

namespace tango::perception {
namespace {

// Segments = the ground-truth regions of a scene (background 0, rectangles 1..4), so the
// matcher is judged alone; instance_id records the region.
Segments truthSegments(const test::SyntheticScene& s) {
  Segments segs;
  segs.width = s.rgb.cols;
  segs.height = s.rgb.rows;
  for (int l = 0; l <= static_cast<int>(s.rects.size() > 0 ? 4 : 0); ++l) {
    Segment seg = segmentFromMask(s.labels == l);
    if (seg.area == 0) continue;
    seg.instance_id = static_cast<std::uint32_t>(l);
    segs.items.push_back(std::move(seg));
  }
  sortByAreaDescending(segs);
  return segs;
}

// Most frequent ground-truth label (>= 0) under a segment.
int dominantLabel(const Segment& seg, const cv::Mat& labels) {
  std::map<int, int> count;
  for (int r = 0; r < seg.mask.rows; ++r)
    for (int c = 0; c < seg.mask.cols; ++c)
      if (seg.mask.at<std::uint8_t>(r, c)) ++count[labels.at<int>(seg.bbox.y + r, seg.bbox.x + c)];
  int best = -1, best_n = 0;
  for (auto [l, n] : count)
    if (l >= 0 && n > best_n) best = l, best_n = n;
  return best;
}

struct Pair {
  test::SyntheticScene a, b;
};
Pair nearbyPair(std::uint64_t seed) {
  Pair p{test::rectangleScene(seed), {}};
  p.b = test::warpScene(p.a, test::nearbyView());
  p.b.rects = p.a.rects;
  return p;
}

std::vector<SegmentMatch> matchScenes(const SegmentMatcher& m, const test::SyntheticScene& a, const Segments& sa,
                                      const test::SyntheticScene& b, const Segments& sb, bool match_area = false) {
  const auto fa = m.extract(Observation{a.rgb, {}, {}}, sa);
  const auto fb = m.extract(Observation{b.rgb, {}, {}}, sb);
  return m.match(*fa, sa, *fb, sb, match_area);
}

double precision(const std::vector<SegmentMatch>& matches, const Segments& sa, const cv::Mat& la, const Segments& sb,
                 const cv::Mat& lb) {
  int good = 0;
  for (const auto& m : matches) good += dominantLabel(sa.items[m.source], la) == dominantLabel(sb.items[m.target], lb);
  return matches.empty() ? 0.0 : static_cast<double>(good) / matches.size();
}

TEST(FeatureMatcher, AssociatesTruthRegionsAcrossViews) {
  for (const std::string feature : {"sift", "orb"}) {
    FeatureMatcherConfig config;
    config.feature = parseEnum<FeatureKind>(feature);
    const auto matcher = makeFeatureMatcher(config);
    const Pair p = nearbyPair(11);
    const Segments sa = truthSegments(p.a), sb = truthSegments(p.b);
    const auto matches = matchScenes(*matcher, p.a, sa, p.b, sb);
    // All five regions (four rectangles, background) are visible in both views.
    EXPECT_EQ(matches.size(), 5u) << feature;
    for (const auto& m : matches) EXPECT_EQ(sa.items[m.source].instance_id, sb.items[m.target].instance_id) << feature;
  }
}

TEST(FeatureMatcher, AssociatesSegmenterRegionsWithHighPrecision) {
  const auto segmenter = makeGraphSegmenter({});
  const auto matcher = makeFeatureMatcher({});
  for (std::uint64_t seed : {12u, 13u}) {
    const Pair p = nearbyPair(seed);
    const Segments sa = segmenter->segment(Observation{p.a.rgb, {}, {}});
    const Segments sb = segmenter->segment(Observation{p.b.rgb, {}, {}});
    const auto matches = matchScenes(*matcher, p.a, sa, p.b, sb, /*match_area=*/true);
    EXPECT_GE(matches.size(), 4u) << "seed " << seed;  // at least the four rectangles
    EXPECT_GE(precision(matches, sa, p.a.labels, sb, p.b.labels), 0.8) << "seed " << seed;
  }
}

TEST(FeatureMatcher, UnrelatedImagesGiveNoMatches) {
  const auto matcher = makeFeatureMatcher({});
  const auto a = test::rectangleScene(21), b = test::rectangleScene(22);
  const Segments sa = truthSegments(a), sb = truthSegments(b);
  EXPECT_TRUE(matchScenes(*matcher, a, sa, b, sb).empty());
  const auto fa = extractKeypoints(a.rgb, {}), fb = extractKeypoints(b.rgb, {});
  EXPECT_TRUE(matchKeypoints(fa, fb, {}).empty());
}

TEST(FeatureMatcher, VerifiedPixelMatchesFollowTheHomography) {
  const Pair p = nearbyPair(14);
  for (const double scale : {1.0, 0.6, 0.5}) {
    FeatureMatcherConfig config;
    config.detect_scale = scale;
    const auto pixels = matchKeypoints(extractKeypoints(p.a.rgb, config), extractKeypoints(p.b.rgb, config), config);
    ASSERT_GE(pixels.size(), static_cast<std::size_t>(config.min_inliers)) << scale;
    const cv::Matx33d h = test::nearbyView();
    int close = 0;
    for (const auto& m : pixels) {
      const cv::Vec3d q = h * cv::Vec3d(m.source.x(), m.source.y(), 1.0);
      close += std::hypot(q[0] / q[2] - m.target.x(), q[1] / q[2] - m.target.y()) < 3.0;
    }
    EXPECT_GE(close, 0.95 * pixels.size()) << scale;
  }
}

// Keypoints found on the resized image are mapped back onto the image's own pixels: the
// same image extracted at full size and resized matches itself at the identity, without a
// bias (a half-pixel convention slip shows as a median offset of 0.1-0.25 px).
TEST(FeatureMatcher, DetectScaleMapsKeypointsBackToImagePixels) {
  const auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  const FeatureMatcherConfig full;
  for (const std::uint64_t seed : {17u, 18u})
    for (const double scale : {0.75, 0.6, 0.5}) {
      const auto scene = test::rectangleScene(seed);
      FeatureMatcherConfig resized;
      resized.detect_scale = scale;
      const auto pixels =
          matchKeypoints(extractKeypoints(scene.rgb, full), extractKeypoints(scene.rgb, resized), full);
      ASSERT_GE(pixels.size(), 50u) << scale;
      std::vector<double> dx, dy;
      int close = 0;
      for (const auto& m : pixels) {
        dx.push_back(m.target.x() - m.source.x());
        dy.push_back(m.target.y() - m.source.y());
        close += (m.target - m.source).norm() < 1.5;
      }
      EXPECT_GE(close, 0.8 * static_cast<double>(pixels.size())) << scale;
      EXPECT_LT(std::abs(median(dx)), 0.06) << "median x offset, scale " << scale << ", seed " << seed;
      EXPECT_LT(std::abs(median(dy)), 0.06) << "median y offset, scale " << scale << ", seed " << seed;
    }
}

TEST(FeatureMatcher, CapsKeypointsAndIsDeterministic) {
  FeatureMatcherConfig config;
  config.max_keypoints = 100;
  const auto scene = test::rectangleScene(15);
  const auto a = extractKeypoints(scene.rgb, config), b = extractKeypoints(scene.rgb, config);
  EXPECT_LE(a.keypoints.size(), 100u);
  EXPECT_EQ(a.descriptors.rows, static_cast<int>(a.keypoints.size()));
  ASSERT_EQ(a.keypoints.size(), b.keypoints.size());
  EXPECT_EQ(cv::norm(a.descriptors, b.descriptors, cv::NORM_INF), 0.0);
}

TEST(FeatureMatcher, EmptySegmentsOrTexturelessFramesGiveNoMatches) {
  const auto matcher = makeFeatureMatcher({});
  const cv::Mat flat(240, 320, CV_8UC3, cv::Scalar(100, 100, 100));
  const auto scene = test::rectangleScene(16);
  const Segments segs = truthSegments(scene), none{320, 240, {}};
  const auto f_flat = matcher->extract(Observation{flat, {}, {}}, none);
  const auto f_scene = matcher->extract(Observation{scene.rgb, {}, {}}, segs);
  EXPECT_TRUE(matcher->match(*f_flat, segs, *f_scene, segs, false).empty());
  EXPECT_TRUE(matcher->match(*f_scene, none, *f_scene, segs, false).empty());
}

class OtherFeatures : public FrameFeatures {};

TEST(FeatureMatcher, RejectsBadInput) {
  const auto matcher = makeFeatureMatcher({});
  EXPECT_THROW(matcher->extract(Observation{}, {}), Error);
  EXPECT_THROW(matcher->extract(Observation{cv::Mat(24, 32, CV_8UC4), {}, {}}, {}), Error);
  const auto scene = test::rectangleScene(17);
  const Segments segs = truthSegments(scene);
  const auto f = matcher->extract(Observation{scene.rgb, {}, {}}, segs);
  const OtherFeatures other;
  EXPECT_THROW(matcher->match(other, segs, *f, segs, false), Error);
  Segments small = segs;
  small.width = 160;
  EXPECT_THROW(matcher->match(*f, small, *f, segs, false), Error);
  EXPECT_THROW(matcher->extract(Observation{scene.rgb, {}, {}}, small), Error);
  FeatureMatcherConfig orb;
  orb.feature = FeatureKind::kOrb;
  EXPECT_THROW(matchKeypoints(extractKeypoints(scene.rgb, orb), extractKeypoints(scene.rgb, {}), {}), Error);
  for (auto edit : std::vector<void (*)(FeatureMatcherConfig&)>{
           [](FeatureMatcherConfig& c) { c.ratio = 1.5; },
           [](FeatureMatcherConfig& c) { c.min_inliers = 3; }, [](FeatureMatcherConfig& c) { c.max_keypoints = 0; },
           [](FeatureMatcherConfig& c) { c.ransac_threshold_px = -1; }}) {
    FeatureMatcherConfig c;
    edit(c);
    EXPECT_THROW(makeFeatureMatcher(c), Error);
  }
}

}  // namespace
}  // namespace tango::perception
