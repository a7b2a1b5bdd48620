#include "perception/classical/classical_config.hpp"

#include <gtest/gtest.h>

#include <functional>

#include "core/config.hpp"
#include "core/error.hpp"
#include "perception/perception_config.hpp"

namespace tango::perception {
namespace {

TEST(ClassicalConfig, DefaultsAreValid) { EXPECT_NO_THROW(ClassicalConfig{}.validate()); }

TEST(ClassicalConfig, EveryFieldSurvivesAYamlRoundTrip) {
  ClassicalConfig c;
  c.segmenter.k = 123.5;
  c.segmenter.max_segments = 17;
  c.segmenter.min_thickness_px = 2.5;
  c.matcher.feature = FeatureKind::kOrb;
  c.matcher.min_inliers = 30;
  c.matcher.orb_fast_threshold = 7;
  c.traversability.camera_pitch_deg = -5.0;
  c.traversability.seed = 99;
  c.traversability.refine_plane = false;
  const std::string yaml = configToYaml(c);
  ClassicalConfig back;
  loadYamlText(back, yaml);
  EXPECT_EQ(configToYaml(back), yaml);
  EXPECT_EQ(back.matcher.feature, FeatureKind::kOrb);
  EXPECT_EQ(back.traversability.seed, 99u);
}

TEST(ClassicalConfig, IsThePerceptionConfigClassicalSection) {
  PerceptionConfig p;
  applyYaml(fieldsOf(p), "classical:\n  matcher:\n    ratio: 0.7\n  traversability:\n    tolerance_m: 0.08\n", "t");
  EXPECT_DOUBLE_EQ(p.classical.matcher.ratio, 0.7);
  EXPECT_DOUBLE_EQ(p.classical.traversability.tolerance_m, 0.08);
}

TEST(ClassicalConfig, AnUnknownFeatureNameIsRefusedNamingTheKeyAndTheNames) {
  PerceptionConfig p;
  try {
    applyOverrides(p, {"classical.matcher.feature=akaze"});
    ADD_FAILURE() << "expected tango::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'classical.matcher.feature' = 'akaze': expected one of sift, orb"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(p.classical.matcher.feature, FeatureKind::kSift);  // unchanged
}

TEST(ClassicalConfig, RejectsBadValuesNamingTheKey) {
  const std::vector<std::pair<std::string, std::function<void(ClassicalConfig&)>>> cases = {
      {"classical.segmenter.sigma", [](ClassicalConfig& c) { c.segmenter.sigma = -1; }},
      {"classical.segmenter.min_area_fraction", [](ClassicalConfig& c) { c.segmenter.min_area_fraction = 1.0; }},
      {"classical.segmenter.min_thickness_px", [](ClassicalConfig& c) { c.segmenter.min_thickness_px = -1; }},
      {"classical.matcher.min_votes", [](ClassicalConfig& c) { c.matcher.min_votes = 0; }},
      {"classical.matcher.detect_scale", [](ClassicalConfig& c) { c.matcher.detect_scale = 0.0; }},
      {"classical.matcher.detect_scale", [](ClassicalConfig& c) { c.matcher.detect_scale = 1.5; }},
      {"classical.matcher.min_inlier_ratio", [](ClassicalConfig& c) { c.matcher.min_inlier_ratio = 2; }},
      {"classical.traversability.max_range_m", [](ClassicalConfig& c) { c.traversability.max_range_m = 0; }},
      {"classical.traversability.segment_majority", [](ClassicalConfig& c) { c.traversability.segment_majority = 1; }},
  };
  for (const auto& [key, edit] : cases) {
    ClassicalConfig c;
    edit(c);
    try {
      c.validate(ConfigKey("classical"));  // as the perception tree names it
      ADD_FAILURE() << key << ": expected tango::Error";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace tango::perception
