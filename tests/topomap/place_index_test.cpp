#include "topomap/place_index.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "topomap/localizer.hpp"
#include "topomap_fixtures.hpp"

namespace tango::topomap {
namespace {

TEST(PlaceIndex, MapBuildStoresOneUnitDescriptorPerImage) {
  const auto f = test::makeClassicalFixture(30);
  const PlaceData& p = f.map.places;
  ASSERT_FALSE(p.empty());
  EXPECT_EQ(p.kind, perception::PlaceBackend::kVlad);
  EXPECT_EQ(p.descriptors.rows, 30);
  // 32 words x 128 SIFT dimensions (classical.vlad defaults).
  EXPECT_EQ(p.vocabulary.rows, 32);
  EXPECT_EQ(p.descriptors.cols, 32 * 128);
  for (int i = 0; i < p.descriptors.rows; ++i) EXPECT_NEAR(cv::norm(p.descriptors.row(i)), 1.0, 1e-4) << i;
}

TEST(PlaceIndex, RanksTheViewsOwnPlaceFirst) {
  const auto f = test::makeClassicalFixture(30);
  const auto places = makePlaceIndex(f.map, extractMapFeatures(f.map, *f.matcher));
  ASSERT_NE(places, nullptr);
  int near = 0;
  for (int k = 0; k < 30; ++k) {
    const Observation view = renderSyntheticView(f.run, k * f.run.config.step_px + f.run.config.step_px / 2);
    const auto ranked = places->rank(places->describe(view, *f.matcher->extract(view, {})), 5, 30);
    ASSERT_EQ(ranked.size(), 5u);
    for (std::size_t i = 1; i < ranked.size(); ++i) EXPECT_GE(ranked[i - 1].similarity, ranked[i].similarity);
    near += std::abs(ranked.front().image - k) <= 1;  // the view lies between images k and k + 1
  }
  EXPECT_GE(near, 27) << "of 30 views";  // place recognition alone; the localiser verifies its top 5
  // `end` limits the ranking to images before it (the goal caps the search).
  for (const auto& c : places->rank(std::vector<float>(32 * 128, 1.f), 10, 7)) EXPECT_LT(c.image, 7);
}

TEST(PlaceIndex, ComputedFromFeaturesWhenTheMapHasNoneAndAbsentForGt) {
  auto f = test::makeClassicalFixture(12);
  const PlaceData stored = f.map.places;
  f.map.places = {};  // as read from a version-1 map
  const auto computed = makePlaceIndex(f.map, extractMapFeatures(f.map, *f.matcher));
  ASSERT_NE(computed, nullptr);
  EXPECT_EQ(cv::norm(computed->data().descriptors, stored.descriptors, cv::NORM_INF), 0.0);  // deterministic
  const auto gt = test::makeGtFixture(12);
  EXPECT_EQ(makePlaceIndex(gt.map, extractMapFeatures(gt.map, *gt.matcher)), nullptr);  // place none
}

TEST(PlaceIndex, RejectsBadInput) {
  const auto f = test::makeClassicalFixture(8);
  auto features = extractMapFeatures(f.map, *f.matcher);
  const auto places = makePlaceIndex(f.map, features);
  EXPECT_THROW(places->rank(std::vector<float>(5, 0.f), 3, 8), Error);
  features.pop_back();
  EXPECT_THROW(describeMapPlaces(f.map, features, {}), Error);
  EXPECT_THROW(PlaceIndex({}, nullptr), Error);
  TopoMap bad = f.map;
  bad.places.descriptors = bad.places.descriptors.rowRange(0, 3).clone();
  EXPECT_THROW(bad.validate(), Error);
}

}  // namespace
}  // namespace tango::topomap
