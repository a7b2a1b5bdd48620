#pragma once
// Classical segment matcher: SIFT or ORB keypoints (OpenCV features2d), mutual nearest
// neighbours passing Lowe's ratio test, geometric verification with a RANSAC fundamental
// matrix (calib3d), then the docs/reference.md §6.2 vote of the inlier pixel matches into segment
// correspondences. Frames with fewer than `min_inliers` verified matches do not match
// (empty result, not an error). No learned weights.
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "perception/classical/classical_config.hpp"
#include "perception/classical/descriptor_knn.hpp"
#include "perception/segment_matcher.hpp"

namespace tango::perception {

// Keypoints and descriptors of one frame, as the classical matcher extracts them.
class KeypointFeatures final : public FrameFeatures {
 public:
  FeatureKind feature = FeatureKind::kSift;  // frames of different kinds do not match
  int width = 0, height = 0;         // image size
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;               // one row per keypoint (CV_32F for SIFT, CV_8U for ORB)
  PackedDescriptors packed;          // packDescriptors(descriptors) (SIFT): packed once, matched many times
  const cv::Mat* localDescriptors() const override { return &descriptors; }
};

// Keypoints of an RGB (CV_8UC3) image; tango::Error on an empty image or another type.
KeypointFeatures extractKeypoints(const cv::Mat& rgb, const FeatureMatcherConfig& config);

// Verified pixel correspondences (source → target); empty if fewer than config.min_inliers.
// tango::Error if the two feature sets are of different kinds.
std::vector<PixelMatch> matchKeypoints(const KeypointFeatures& source, const KeypointFeatures& target,
                                       const FeatureMatcherConfig& config);

// Validates `config` (tango::Error) and returns the matcher. Its match() throws
// tango::Error for features from another back-end or segments of another image size.
std::unique_ptr<SegmentMatcher> makeFeatureMatcher(const FeatureMatcherConfig& config);

}  // namespace tango::perception
