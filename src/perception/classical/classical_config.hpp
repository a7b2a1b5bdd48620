#pragma once
// Settings of the classical perception back-ends: they need no learned weights
// (Felzenszwalb graph segmentation, SIFT/ORB matching, ground-plane traversability,
// VLAD place recognition).
#include <cstdint>
#include <string>

#include "core/config_key.hpp"
#include "core/enum_names.hpp"

namespace tango::perception {

// The keypoints and descriptors of the classical matcher.
enum class FeatureKind { kSift, kOrb };
const EnumNames<FeatureKind>& enumNames(FeatureKind);

struct GraphSegmenterConfig {
  double sigma = 0.8;                // Gaussian pre-blur inside the graph segmentation, pixels
  double k = 300.0;                  // Felzenszwalb scale: larger gives larger regions (Lab units)
  int graph_min_size_px = 40;        // components below this merge inside the graph segmentation
  double min_area_fraction = 0.002;  // regions below this fraction of the image merge into neighbours
  double min_thickness_px = 4.0;     // thinner regions (mean width 2·area/perimeter) merge into neighbours
  double merge_lab_distance = 6.0;   // adjacent regions whose mean Lab colours are closer merge (0 = off)
  int max_segments = 48;             // keep only the largest N regions
  void validate(const ConfigKey& key = {}) const;
  template <class V>
  void visit(V&& v) {
    v("sigma", sigma, "Gaussian pre-blur, pixels");
    v("k", k, "Felzenszwalb scale (larger = larger regions)");
    v("graph_min_size_px", graph_min_size_px, "smallest component inside the graph segmentation, pixels");
    v("min_area_fraction", min_area_fraction, "smaller regions merge into their most similar neighbour");
    v("min_thickness_px", min_thickness_px, "thinner regions (edge strips) merge into neighbours, pixels");
    v("merge_lab_distance", merge_lab_distance, "merge adjacent regions with closer mean Lab colour (0 = off)");
    v("max_segments", max_segments, "keep the largest N regions");
  }
};

struct FeatureMatcherConfig {
  FeatureKind feature = FeatureKind::kSift;
  int max_keypoints = 1000;       // strongest keypoints kept per frame
  double sift_contrast_threshold = 0.01;  // SIFT DoG contrast threshold (OpenCV default 0.04: too few at 320×240)
  int orb_fast_threshold = 10;    // ORB FAST threshold, grey levels (OpenCV default 20)
  int orb_patch_size = 31;        // ORB descriptor patch and border margin, pixels (OpenCV default 31)
  // Keypoints are detected on the image resized by this factor and mapped back. SIFT's cost goes
  // with the square: OpenCV's SIFT doubles its input for the first octave, which at 320×240 is
  // finer than the camera resolves. 0.6 costs 0.43 of full size for 3 points of association
  // recall and no precision or teach-path localisation, but the robot's own views off the path
  // are lost about twice as often (docs/perception.md).
  double detect_scale = 0.6;
  double ratio = 0.8;             // Lowe ratio: best / second-best descriptor distance below this
  double ransac_threshold_px = 2.0;  // epipolar distance of a fundamental-matrix inlier, pixels
  double ransac_confidence = 0.999;  // RANSAC confidence
  int min_inliers = 15;           // fewer geometric inliers: the frames do not match (no correspondences)
  double min_inlier_ratio = 0.25;  // fewer inliers per mutual match: the frames do not match (chance fits)
  int min_votes = 1;              // a segment match needs this many shared inlier matches (1 = docs/reference.md §6.2)
  void validate(const ConfigKey& key = {}) const;
  template <class V>
  void visit(V&& v) {
    v("feature", feature, "keypoints and descriptors");
    v("max_keypoints", max_keypoints, "strongest keypoints kept per frame");
    v("sift_contrast_threshold", sift_contrast_threshold, "SIFT DoG contrast threshold");
    v("orb_fast_threshold", orb_fast_threshold, "ORB FAST corner threshold, grey levels");
    v("orb_patch_size", orb_patch_size, "ORB descriptor patch size = border without keypoints, pixels");
    v("detect_scale", detect_scale, "image scale keypoints are detected at (0.5 = half size, ~4x cheaper SIFT)");
    v("ratio", ratio, "Lowe ratio test threshold");
    v("ransac_threshold_px", ransac_threshold_px, "fundamental-matrix RANSAC inlier distance, pixels");
    v("ransac_confidence", ransac_confidence, "RANSAC confidence");
    v("min_inliers", min_inliers, "fewer geometric inliers: no correspondences");
    v("min_inlier_ratio", min_inlier_ratio, "smallest inlier fraction of the mutual matches");
    v("min_votes", min_votes, "shared inlier matches a segment match needs");
  }
};

// Place recognition by VLAD over the matcher's local descriptors (vlad.hpp).
struct VladConfig {
  int words = 32;                         // vocabulary size (k-means clusters); the descriptor has words·D floats
  int max_training_descriptors = 20000;   // local descriptors of the map images the k-means sees (evenly taken)
  int kmeans_iterations = 10;             // Lloyd iterations after k-means++ seeding
  std::uint64_t seed = 1;                 // k-means++ seeding (the vocabulary is deterministic)
  void validate(const ConfigKey& key = {}) const;
  template <class V>
  void visit(V&& v) {
    v("words", words, "vocabulary size (k-means clusters)");
    v("max_training_descriptors", max_training_descriptors, "local descriptors the vocabulary is trained on");
    v("kmeans_iterations", kmeans_iterations, "k-means iterations");
    v("seed", seed, "k-means++ seed");
  }
};

struct GeometricTraversabilityConfig {
  double camera_pitch_deg = 0.0;   // camera pitched down by this angle (0 = optical axis horizontal)
  double tolerance_m = 0.05;       // a point within this distance of the ground plane is floor
  double max_range_m = 10.0;       // farther points are not judged floor (depth noise grows)
  bool refine_plane = true;        // RANSAC-fit the plane to near-floor points, starting from the prior
  double refine_max_tilt_deg = 10.0;  // a fitted plane tilted more than this from the prior is rejected
  double refine_max_shift_m = 0.1;    // ... or offset more than this along the normal
  int ransac_iterations = 64;      // plane hypotheses tried
  std::uint64_t seed = 1;          // RANSAC sampling seed (deterministic results)
  double segment_majority = 0.5;   // a segment is floor iff more than this fraction of its pixels is (0 = per pixel)
  double segment_mixed_band = 0.35;  // segments with a floor fraction within this of segment_majority stay per
                                    // pixel (they straddle the floor edge; docs/perception.md measures it)
  void validate(const ConfigKey& key = {}) const;
  template <class V>
  void visit(V&& v) {
    v("camera_pitch_deg", camera_pitch_deg, "camera pitch down from horizontal, degrees");
    v("tolerance_m", tolerance_m, "distance to the ground plane still counted as floor, metres");
    v("max_range_m", max_range_m, "points farther than this are not floor, metres");
    v("refine_plane", refine_plane, "refine the ground plane by RANSAC around the prior");
    v("refine_max_tilt_deg", refine_max_tilt_deg, "largest accepted tilt of the refined plane, degrees");
    v("refine_max_shift_m", refine_max_shift_m, "largest accepted offset of the refined plane, metres");
    v("ransac_iterations", ransac_iterations, "plane hypotheses tried");
    v("seed", seed, "RANSAC sampling seed");
    v("segment_majority", segment_majority, "segment is floor above this floor fraction (0 = per pixel)");
    v("segment_mixed_band", segment_mixed_band, "segments within this of segment_majority keep per-pixel floor");
  }
};

struct ClassicalConfig {
  GraphSegmenterConfig segmenter;
  FeatureMatcherConfig matcher;
  GeometricTraversabilityConfig traversability;
  VladConfig vlad;
  void validate(const ConfigKey& key = {}) const;
  template <class V>
  void visit(V&& v) {
    v("segmenter", segmenter, "graph-based segmentation");
    v("matcher", matcher, "keypoint matching and segment voting");
    v("traversability", traversability, "ground plane from depth and camera height");
    v("vlad", vlad, "VLAD place recognition over the matcher's local descriptors");
  }
};

}  // namespace tango::perception
