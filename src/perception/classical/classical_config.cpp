#include "perception/classical/classical_config.hpp"

#include <cmath>

#include "core/error.hpp"

namespace tango::perception {
namespace {

bool finite(double x) { return std::isfinite(x); }

}  // namespace

void GraphSegmenterConfig::validate() const {
  const char* s = "classical.segmenter";
  require(finite(sigma) && sigma >= 0.0 && sigma <= 10.0, "{}.sigma = {}: expected in [0, 10]", s, sigma);
  require(finite(k) && k > 0.0, "{}.k = {}: expected > 0", s, k);
  require(graph_min_size_px >= 1, "{}.graph_min_size_px = {}: expected >= 1", s, graph_min_size_px);
  require(finite(min_area_fraction) && min_area_fraction >= 0.0 && min_area_fraction < 1.0,
          "{}.min_area_fraction = {}: expected in [0, 1)", s, min_area_fraction);
  require(finite(min_thickness_px) && min_thickness_px >= 0.0, "{}.min_thickness_px = {}: expected >= 0", s,
          min_thickness_px);
  require(finite(merge_lab_distance) && merge_lab_distance >= 0.0, "{}.merge_lab_distance = {}: expected >= 0", s,
          merge_lab_distance);
  require(max_segments >= 1 && max_segments <= 10000, "{}.max_segments = {}: expected in [1, 10000]", s,
          max_segments);
}

void FeatureMatcherConfig::validate() const {
  const char* s = "classical.matcher";
  requireOneOf(std::string(s) + ".feature", feature, {"sift", "orb"});
  require(max_keypoints >= 8 && max_keypoints <= 100000, "{}.max_keypoints = {}: expected in [8, 100000]", s,
          max_keypoints);
  require(finite(sift_contrast_threshold) && sift_contrast_threshold > 0.0 && sift_contrast_threshold < 1.0,
          "{}.sift_contrast_threshold = {}: expected in (0, 1)", s, sift_contrast_threshold);
  require(orb_fast_threshold >= 1 && orb_fast_threshold <= 255, "{}.orb_fast_threshold = {}: expected in [1, 255]", s,
          orb_fast_threshold);
  require(orb_patch_size >= 7 && orb_patch_size <= 63, "{}.orb_patch_size = {}: expected in [7, 63]", s,
          orb_patch_size);
  require(finite(ratio) && ratio > 0.0 && ratio <= 1.0, "{}.ratio = {}: expected in (0, 1]", s, ratio);
  require(finite(ransac_threshold_px) && ransac_threshold_px > 0.0, "{}.ransac_threshold_px = {}: expected > 0", s,
          ransac_threshold_px);
  require(finite(ransac_confidence) && ransac_confidence > 0.0 && ransac_confidence < 1.0,
          "{}.ransac_confidence = {}: expected in (0, 1)", s, ransac_confidence);
  require(min_inliers >= 8, "{}.min_inliers = {}: expected >= 8 (a fundamental matrix needs 8)", s, min_inliers);
  require(finite(min_inlier_ratio) && min_inlier_ratio >= 0.0 && min_inlier_ratio <= 1.0,
          "{}.min_inlier_ratio = {}: expected in [0, 1]", s, min_inlier_ratio);
  require(min_votes >= 1, "{}.min_votes = {}: expected >= 1", s, min_votes);
}

void GeometricTraversabilityConfig::validate() const {
  const char* s = "classical.traversability";
  require(finite(camera_pitch_deg) && std::abs(camera_pitch_deg) < 80.0,
          "{}.camera_pitch_deg = {}: expected in (-80, 80)", s, camera_pitch_deg);
  require(finite(tolerance_m) && tolerance_m > 0.0, "{}.tolerance_m = {}: expected > 0", s, tolerance_m);
  require(finite(max_range_m) && max_range_m > 0.0, "{}.max_range_m = {}: expected > 0", s, max_range_m);
  require(finite(refine_max_tilt_deg) && refine_max_tilt_deg >= 0.0 && refine_max_tilt_deg < 90.0,
          "{}.refine_max_tilt_deg = {}: expected in [0, 90)", s, refine_max_tilt_deg);
  require(finite(refine_max_shift_m) && refine_max_shift_m >= 0.0, "{}.refine_max_shift_m = {}: expected >= 0", s,
          refine_max_shift_m);
  require(ransac_iterations >= 1 && ransac_iterations <= 100000, "{}.ransac_iterations = {}: expected in [1, 100000]",
          s, ransac_iterations);
  require(finite(segment_majority) && segment_majority >= 0.0 && segment_majority < 1.0,
          "{}.segment_majority = {}: expected in [0, 1)", s, segment_majority);
  require(finite(segment_mixed_band) && segment_mixed_band >= 0.0 && segment_mixed_band <= 0.5,
          "{}.segment_mixed_band = {}: expected in [0, 0.5]", s, segment_mixed_band);
}

void VladConfig::validate() const {
  const char* s = "classical.vlad";
  require(words >= 1 && words <= 1024, "{}.words = {}: expected in [1, 1024]", s, words);
  require(max_training_descriptors >= words && max_training_descriptors <= 10'000'000,
          "{}.max_training_descriptors = {}: expected in [words ({}), 10000000]", s, max_training_descriptors, words);
  require(kmeans_iterations >= 1 && kmeans_iterations <= 1000, "{}.kmeans_iterations = {}: expected in [1, 1000]", s,
          kmeans_iterations);
}

void ClassicalConfig::validate() const {
  segmenter.validate();
  matcher.validate();
  traversability.validate();
  vlad.validate();
}

}  // namespace tango::perception
