#include "topomap/localizer.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "core/config.hpp"
#include "core/error.hpp"
#include "perception/classical_fixtures.hpp"
#include "topomap_fixtures.hpp"

namespace tango::topomap {
namespace {

// The gt matcher gives every segment match one vote (no keypoints), so its filter
// evidence is the count of matched segments at one unit of log-likelihood each.
LocalizerConfig gtConfig() {
  LocalizerConfig c;
  c.evidence = FilterEvidence::kSegments;
  c.match_weight = 1.0;
  return c;
}

class LocalizerTest : public ::testing::Test {
 protected:
  void SetUp() override { f_ = test::makeGtFixture(40); }
  Localizer make(std::optional<int> start = std::nullopt, LocalizerConfig config = gtConfig()) {
    return Localizer(f_.map, *f_.matcher, extractMapFeatures(f_.map, *f_.matcher), f_.map.imageCount() - 1, config,
                     start);
  }
  // A view a quarter step past teach image k: never seen exactly by the map.
  Observation viewNear(int k) const {
    return renderSyntheticView(f_.run, k * f_.run.config.step_px + f_.run.config.step_px / 4);
  }
  test::GtFixture f_;
};

TEST_F(LocalizerTest, RecoversTheTeachIndexFromAnywhereWithoutAStart) {
  for (std::uint64_t seed : {1, 2, 3, 4}) {  // a few generated episodes
    f_ = test::makeGtFixture(40, seed);
    for (int k = 0; k < f_.map.imageCount(); ++k) {
      Localizer loc = make();
      const Observation obs = viewNear(k);
      const auto r = loc.localize(obs, f_.segmenter->segment(obs));
      ASSERT_FALSE(r.lost()) << k;
      EXPECT_EQ(r.window_begin, 0);  // the first step searches the whole map
      EXPECT_NEAR(r.image, k, 1) << "start " << k << " seed " << seed;
    }
  }
}

TEST_F(LocalizerTest, RecoversFromANearbyStartAndFollowsTheRun) {
  for (int k = 0; k < f_.map.imageCount(); k += 3) {
    Localizer loc = make(std::max(0, k - 3));
    const Observation obs = viewNear(k);
    const auto segs = f_.segmenter->segment(obs);
    LocalizeResult r;
    for (int step = 0; step < 3; ++step) r = loc.localize(obs, segs);  // the robot pauses
    EXPECT_NEAR(r.image, k, 1) << "start " << k;
  }
}

TEST_F(LocalizerTest, RelocalisesByWideningTheWindow) {
  Localizer loc = make(0);
  const Observation obs = viewNear(30);  // shares no instance with the first window [0, 8)
  const auto r = loc.localize(obs, f_.segmenter->segment(obs));
  EXPECT_EQ(r.status, LocalizeStatus::kRelocalized);
  EXPECT_GT(r.window_end, 8);
  EXPECT_FALSE(r.matches.empty());
}

TEST_F(LocalizerTest, LostKeepsThePreviousEstimateAndNeverThrows) {
  Localizer loc = make(10);
  const Observation good = viewNear(12);
  loc.localize(good, f_.segmenter->segment(good));
  const int before = loc.estimate();
  Observation alien = good;
  alien.instances.setTo(60000);  // an instance no map image shows
  auto r = loc.localize(alien, f_.segmenter->segment(alien));
  EXPECT_EQ(r.status, LocalizeStatus::kLost);
  EXPECT_EQ(r.image, before);
  EXPECT_TRUE(r.matches.empty());
  perception::Segments none;
  r = loc.localize(alien, none);
  EXPECT_EQ(r.status, LocalizeStatus::kNoSegments);
  EXPECT_EQ(r.image, before);
}

// The gt matcher, but blind between the map's images and the views taken while `blind`:
// views the map does not match and their neighbouring views do (a robot off the teach
// path sees its own views from nearly the same place).
class BlindToMapMatcher final : public perception::SegmentMatcher {
 public:
  explicit BlindToMapMatcher(const perception::SegmentMatcher& inner) : inner_(&inner) {}
  bool extracting_map = true;  // features extracted now are the map's
  bool blind = false;          // views extracted now do not match the map
  std::shared_ptr<const perception::FrameFeatures> extract(const Observation& obs,
                                                           const perception::Segments& segments) const override {
    auto f = std::make_shared<Features>();
    f->inner = inner_->extract(obs, segments);
    f->map = extracting_map;
    f->blind = blind;
    return f;
  }
  std::vector<perception::SegmentMatch> match(const perception::FrameFeatures& source,
                                              const perception::Segments& source_segments,
                                              const perception::FrameFeatures& target,
                                              const perception::Segments& target_segments,
                                              bool match_area) const override {
    const auto& s = static_cast<const Features&>(source);
    const auto& t = static_cast<const Features&>(target);
    if (s.blind && t.map) return {};
    return inner_->match(*s.inner, source_segments, *t.inner, target_segments, match_area);
  }

 private:
  struct Features final : perception::FrameFeatures {
    std::shared_ptr<const perception::FrameFeatures> inner;
    bool map = false, blind = false;
  };
  const perception::SegmentMatcher* inner_;
};

TEST_F(LocalizerTest, TracksThroughViewsTheMapDoesNotMatchAndOnlyForTrackSteps) {
  for (const int track_steps : {0, 3}) {
    BlindToMapMatcher matcher(*f_.matcher);
    LocalizerConfig config = gtConfig();
    config.track_steps = track_steps;
    Localizer loc(f_.map, matcher, extractMapFeatures(f_.map, matcher), f_.map.imageCount() - 1, config, 10);
    matcher.extracting_map = false;
    const auto localize = [&](int px) {
      const Observation obs = renderSyntheticView(f_.run, px);
      perception::Segments segments = f_.segmenter->segment(obs);
      return std::pair(loc.localize(obs, segments), std::move(segments));
    };
    const int step_px = f_.run.config.step_px;
    ASSERT_EQ(localize(12 * step_px).first.status, LocalizeStatus::kLocalized);
    matcher.blind = true;
    for (int k = 1; k <= 4; ++k) {
      const auto [r, segments] = localize(12 * step_px + k * step_px / 4);
      if (k > track_steps) {
        EXPECT_EQ(r.status, LocalizeStatus::kLost) << track_steps << " " << k;
        EXPECT_TRUE(r.matches.empty());
        continue;
      }
      ASSERT_EQ(r.status, LocalizeStatus::kTracked) << k;
      ASSERT_FALSE(r.matches.empty());
      EXPECT_FALSE(r.lost());
      for (const auto& m : r.matches)  // inherited through the views: the same objects
        EXPECT_EQ(f_.map.graph.node(m.node).instance_id, segments.items.at(m.query_segment).instance_id);
    }
    // A view of other objects does not track, however recent the track.
    matcher.blind = false;
    ASSERT_FALSE(localize(13 * step_px).first.lost());
    matcher.blind = true;
    EXPECT_EQ(localize(30 * step_px).first.status, LocalizeStatus::kLost);
  }
}

TEST_F(LocalizerTest, WindowNeverPassesTheGoalImage) {
  Localizer loc(f_.map, *f_.matcher, extractMapFeatures(f_.map, *f_.matcher), 15, gtConfig(), 14);
  const Observation obs = viewNear(30);
  const auto r = loc.localize(obs, f_.segmenter->segment(obs));
  EXPECT_LE(r.window_end, 16);
  for (const auto& m : r.matches) EXPECT_LE(f_.map.graph.node(m.node).image, 15);
}

// Views of an appearance-mapped run (SIFT + VLAD place recognition, no instance ids used).
class PlaceLocalizerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { f_ = new test::GtFixture(test::makeClassicalFixture(60)); }
  static void TearDownTestSuite() { delete f_; }
  Localizer make(std::optional<int> start, LocalizerConfig config = {}) const {
    return Localizer(f_->map, *f_->matcher, prepared().features, f_->map.imageCount() - 1, config, start,
                     prepared().places);
  }
  static const MapLocalizationData& prepared() {
    static const MapLocalizationData data = prepareLocalization(f_->map, *f_->matcher);
    return data;
  }
  // The view `quarter` quarter-images along the run.
  static Observation view(int quarter) { return renderSyntheticView(f_->run, quarter * f_->run.config.step_px / 4); }
  static LocalizeResult step(Localizer& loc, const Observation& obs) {
    return loc.localize(obs, f_->segmenter->segment(obs));
  }
  static test::GtFixture* f_;
};
test::GtFixture* PlaceLocalizerTest::f_ = nullptr;

TEST_F(PlaceLocalizerTest, LocalisesTheMapsImagesWithTheStartUnknown) {
  ASSERT_NE(prepared().places, nullptr);
  int within = 0, views = 0;
  for (int k = 0; k < f_->map.imageCount(); k += 2, ++views) {
    Localizer loc = make(std::nullopt);
    const auto r = step(loc, view(4 * k + 1));  // a quarter image past teach image k
    ASSERT_FALSE(r.lost()) << k;
    EXPECT_TRUE(r.place_search) << k;
    within += std::abs(r.image - k) <= 1;
  }
  EXPECT_EQ(within, views);  // every start found from one view, by ranking + 5 verifications
}

TEST_F(PlaceLocalizerTest, RecoversAfterADeliberatelyLostStretch) {
  // Another place: textured rectangles, nothing like the striped objects of the run.
  const auto elsewhere = [](int k) {
    const auto scene = tango::test::rectangleScene(100 + k);
    return Observation{scene.rgb, cv::Mat(), scene.labels + 1000};
  };
  for (const int reloc_rad_max : {15, 4}) {  // 4: no widening, only place recognition can recover
    LocalizerConfig config;
    config.reloc_rad_max = reloc_rad_max;
    Localizer loc = make(0, config);
    double on_path = 0;
    for (int q = 0; q <= 40; ++q) {
      const auto r = step(loc, view(q));
      ASSERT_LE(std::abs(r.image - q / 4), 1) << q;
      on_path = r.confidence;
    }
    int lost = 0;
    double away = 0;
    for (int k = 0; k < 10; ++k) {
      const auto r = step(loc, elsewhere(k));
      lost += r.lost();
      away = r.confidence;
    }
    EXPECT_GE(lost, 9) << "frames from elsewhere must not localise";
    EXPECT_GT(on_path, 0.8);
    EXPECT_LT(away, 0.75 * on_path) << "ten unmatched steps must lower the confidence";  // 0.56 against 1.0
    // The robot reappears 35 images further on (beyond any widened window).
    int recovered_after = -1;
    for (int q = 4 * 45; q <= 4 * 50; ++q) {
      const auto r = step(loc, view(q));
      if (recovered_after < 0 && !r.lost() && std::abs(r.image - q / 4) <= 1) {
        recovered_after = q - 4 * 45;
        EXPECT_TRUE(r.place_search);
        EXPECT_EQ(r.status, LocalizeStatus::kRelocalized);
      }
      if (recovered_after >= 0) {
        EXPECT_LE(std::abs(r.image - q / 4), 1) << q;
        EXPECT_GT(r.confidence, away) << q;
      }
    }
    EXPECT_EQ(recovered_after, 0) << "reloc_rad_max " << reloc_rad_max;  // the first view back
  }
}

TEST_F(PlaceLocalizerTest, BayesAndVoteBothFollowTheRunAndBayesLagsLess) {
  double abs_error[2] = {0, 0};
  int i = 0;
  for (const char* filter : {"bayes", "vote"}) {
    LocalizerConfig config;
    config.filter = parseEnum<IndexFilterKind>(filter);
    Localizer loc = make(0, config);
    for (int q = 0; q < 4 * 59; ++q) {
      const auto r = step(loc, view(q));
      ASSERT_FALSE(r.lost()) << filter << " " << q;
      abs_error[i] += std::abs(r.image - q / 4);
    }
    ++i;
  }
  EXPECT_LT(abs_error[0], abs_error[1]) << "bayes " << abs_error[0] << " vote " << abs_error[1];
}

TEST_F(LocalizerTest, RejectsBadConstruction) {
  auto features = extractMapFeatures(f_.map, *f_.matcher);
  EXPECT_THROW(Localizer(f_.map, *f_.matcher, features, 40), Error);
  EXPECT_THROW(Localizer(f_.map, *f_.matcher, features, 39, {}, -1), Error);
  features.pop_back();
  EXPECT_THROW(Localizer(f_.map, *f_.matcher, features, 10), Error);
  LocalizerConfig bad = gtConfig();
  bad.loc_radius = 0;
  EXPECT_THROW(make(0, bad), Error);
  bad = {};
  bad.reloc_rad_max = 2;
  EXPECT_THROW(bad.validate(), Error);
  bad = {};
  bad.place_min_matches = 0;
  EXPECT_THROW(bad.validate(), Error);
  bad = {};
  bad.track_steps = -1;
  EXPECT_THROW(bad.validate(), Error);
  bad = {};
  EXPECT_THROW(applyOverrides(bad, {"filter=mode"}), Error);
  EXPECT_THROW(applyOverrides(bad, {"evidence=pixels"}), Error);
  // A place index of another map size.
  const auto classical = test::makeClassicalFixture(10);
  const auto places = makePlaceIndex(classical.map, extractMapFeatures(classical.map, *classical.matcher));
  EXPECT_THROW(Localizer(f_.map, *f_.matcher, extractMapFeatures(f_.map, *f_.matcher), 10, {}, 0, places), Error);
}

}  // namespace
}  // namespace tango::topomap
