#include "perception/classical/classical_config.hpp"

#include <cmath>

#include "core/error.hpp"

namespace tango::perception {

const EnumNames<FeatureKind>& enumNames(FeatureKind) {
  static const EnumNames<FeatureKind> k("feature", {{FeatureKind::kSift, "sift"}, {FeatureKind::kOrb, "orb"}});
  return k;
}

namespace {

bool finite(double x) { return std::isfinite(x); }

}  // namespace

void GraphSegmenterConfig::validate(const ConfigKey& key) const {
  require(finite(sigma) && sigma >= 0.0 && sigma <= 10.0, "{} = {}: expected in [0, 10]", key("sigma"), sigma);
  require(finite(k) && k > 0.0, "{} = {}: expected > 0", key("k"), k);
  require(graph_min_size_px >= 1, "{} = {}: expected >= 1", key("graph_min_size_px"), graph_min_size_px);
  require(finite(min_area_fraction) && min_area_fraction >= 0.0 && min_area_fraction < 1.0,
          "{} = {}: expected in [0, 1)", key("min_area_fraction"), min_area_fraction);
  require(finite(min_thickness_px) && min_thickness_px >= 0.0, "{} = {}: expected >= 0", key("min_thickness_px"),
          min_thickness_px);
  require(finite(merge_lab_distance) && merge_lab_distance >= 0.0, "{} = {}: expected >= 0", key("merge_lab_distance"),
          merge_lab_distance);
  require(max_segments >= 1 && max_segments <= 10000, "{} = {}: expected in [1, 10000]", key("max_segments"),
          max_segments);
}

void FeatureMatcherConfig::validate(const ConfigKey& key) const {
  require(max_keypoints >= 8 && max_keypoints <= 100000, "{} = {}: expected in [8, 100000]", key("max_keypoints"),
          max_keypoints);
  require(finite(sift_contrast_threshold) && sift_contrast_threshold > 0.0 && sift_contrast_threshold < 1.0,
          "{} = {}: expected in (0, 1)", key("sift_contrast_threshold"), sift_contrast_threshold);
  require(orb_fast_threshold >= 1 && orb_fast_threshold <= 255, "{} = {}: expected in [1, 255]",
          key("orb_fast_threshold"), orb_fast_threshold);
  require(orb_patch_size >= 7 && orb_patch_size <= 63, "{} = {}: expected in [7, 63]", key("orb_patch_size"),
          orb_patch_size);
  require(finite(detect_scale) && detect_scale >= 0.25 && detect_scale <= 1.0, "{} = {}: expected in [0.25, 1]",
          key("detect_scale"), detect_scale);
  require(finite(ratio) && ratio > 0.0 && ratio <= 1.0, "{} = {}: expected in (0, 1]", key("ratio"), ratio);
  require(finite(ransac_threshold_px) && ransac_threshold_px > 0.0, "{} = {}: expected > 0", key("ransac_threshold_px"),
          ransac_threshold_px);
  require(finite(ransac_confidence) && ransac_confidence > 0.0 && ransac_confidence < 1.0,
          "{} = {}: expected in (0, 1)", key("ransac_confidence"), ransac_confidence);
  require(min_inliers >= 8, "{} = {}: expected >= 8 (a fundamental matrix needs 8)", key("min_inliers"), min_inliers);
  require(finite(min_inlier_ratio) && min_inlier_ratio >= 0.0 && min_inlier_ratio <= 1.0, "{} = {}: expected in [0, 1]",
          key("min_inlier_ratio"), min_inlier_ratio);
  require(min_votes >= 1, "{} = {}: expected >= 1", key("min_votes"), min_votes);
}

void GeometricTraversabilityConfig::validate(const ConfigKey& key) const {
  require(finite(camera_pitch_deg) && std::abs(camera_pitch_deg) < 80.0, "{} = {}: expected in (-80, 80)",
          key("camera_pitch_deg"), camera_pitch_deg);
  require(finite(tolerance_m) && tolerance_m > 0.0, "{} = {}: expected > 0", key("tolerance_m"), tolerance_m);
  require(finite(max_range_m) && max_range_m > 0.0, "{} = {}: expected > 0", key("max_range_m"), max_range_m);
  require(finite(refine_max_tilt_deg) && refine_max_tilt_deg >= 0.0 && refine_max_tilt_deg < 90.0,
          "{} = {}: expected in [0, 90)", key("refine_max_tilt_deg"), refine_max_tilt_deg);
  require(finite(refine_max_shift_m) && refine_max_shift_m >= 0.0, "{} = {}: expected >= 0", key("refine_max_shift_m"),
          refine_max_shift_m);
  require(ransac_iterations >= 1 && ransac_iterations <= 100000, "{} = {}: expected in [1, 100000]",
          key("ransac_iterations"), ransac_iterations);
  require(finite(segment_majority) && segment_majority >= 0.0 && segment_majority < 1.0, "{} = {}: expected in [0, 1)",
          key("segment_majority"), segment_majority);
  require(finite(segment_mixed_band) && segment_mixed_band >= 0.0 && segment_mixed_band <= 0.5,
          "{} = {}: expected in [0, 0.5]", key("segment_mixed_band"), segment_mixed_band);
}

void VladConfig::validate(const ConfigKey& key) const {
  require(words >= 1 && words <= 1024, "{} = {}: expected in [1, 1024]", key("words"), words);
  require(max_training_descriptors >= words && max_training_descriptors <= 10'000'000,
          "{} = {}: expected in [words ({}), 10000000]", key("max_training_descriptors"), max_training_descriptors,
          words);
  require(kmeans_iterations >= 1 && kmeans_iterations <= 1000, "{} = {}: expected in [1, 1000]",
          key("kmeans_iterations"), kmeans_iterations);
}

void ClassicalConfig::validate(const ConfigKey& key) const {
  segmenter.validate(key / "segmenter");
  matcher.validate(key / "matcher");
  traversability.validate(key / "traversability");
  vlad.validate(key / "vlad");
}

}  // namespace tango::perception
