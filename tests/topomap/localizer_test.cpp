#include "topomap/localizer.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "core/error.hpp"
#include "topomap_fixtures.hpp"

namespace tango::topomap {
namespace {

class LocalizerTest : public ::testing::Test {
 protected:
  void SetUp() override { f_ = test::makeGtFixture(40); }
  Localizer make(std::optional<int> start = std::nullopt, LocalizerConfig config = {}) {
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

TEST_F(LocalizerTest, WindowNeverPassesTheGoalImage) {
  Localizer loc(f_.map, *f_.matcher, extractMapFeatures(f_.map, *f_.matcher), 15, {}, 14);
  const Observation obs = viewNear(30);
  const auto r = loc.localize(obs, f_.segmenter->segment(obs));
  EXPECT_LE(r.window_end, 16);
  for (const auto& m : r.matches) EXPECT_LE(f_.map.graph.node(m.node).image, 15);
}

TEST_F(LocalizerTest, RejectsBadConstruction) {
  auto features = extractMapFeatures(f_.map, *f_.matcher);
  EXPECT_THROW(Localizer(f_.map, *f_.matcher, features, 40), Error);
  EXPECT_THROW(Localizer(f_.map, *f_.matcher, features, 39, {}, -1), Error);
  features.pop_back();
  EXPECT_THROW(Localizer(f_.map, *f_.matcher, features, 10), Error);
  LocalizerConfig bad;
  bad.loc_radius = 0;
  EXPECT_THROW(make(0, bad), Error);
  bad = {};
  bad.reloc_rad_max = 2;
  EXPECT_THROW(bad.validate(), Error);
}

}  // namespace
}  // namespace tango::topomap
