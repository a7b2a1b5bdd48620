#pragma once
// Segment matching from SuperPoint keypoints matched by LightGlue (docs/reference.md §6), run as two
// OpenCV-4.6-compatible exports with the dynamic parts in C++ (docs/models.md):
//   SuperPoint dense head: image [1,1,H,W] gray (0.299 R + 0.587 G + 0.114 B) / 255
//     -> scores [1,65,H/8,W/8] (cell logits incl. dustbin), descriptors [1,256,H/8,W/8]
//     C++: softmax, pixel shuffle, NMS (radius 4), threshold, border removal, top-k,
//     bilinear descriptor sampling, L2 normalisation (as LightGlue's superpoint.py).
//   LightGlue: kpts0 [1,N,2], kpts1 [1,M,2] image-pixel keypoints normalised
//     (k - wh/2) / (max(w,h)/2) with the image size wh (as LightGlue's extract()),
//     desc0 [1,N,256], desc1 [1,M,256] -> scores [1,N+1,M+1] (with dustbins) or [1,N,M],
//     log assignment. C++: mutual argmax with exp(score) > filter_threshold.
//   Without a LightGlue model (lightglue.model = ""): mutual nearest neighbours of the
//   descriptors with cosine >= mnn_min_similarity.
// Keypoint matches become segment matches by voteSegmentMatches (docs/reference.md §6.2).
#include <memory>
#include <opencv2/core/mat.hpp>
#include <utility>
#include <vector>

#include "perception/dnn/dnn_config.hpp"
#include "perception/segment_matcher.hpp"

namespace tango::perception {

struct Keypoints {
  std::vector<cv::Point2f> points;  // (x = col, y = row), net-input pixels
  std::vector<float> scores;        // best first
};

// [1,65,h,w] cell scores -> (8h x 8w) CV_32F keypoint probability (softmax unless
// `softmaxed`, dustbin dropped, channel k = row offset k / 8, column offset k % 8).
cv::Mat superPointHeatmap(const cv::Mat& scores, bool softmaxed);
// SuperPoint simple_nms: scores kept where they are the max of their (2r+1)^2 window,
// with two rounds of suppression around the kept maxima; 0 elsewhere.
cv::Mat simpleNms(const cv::Mat& heat, int radius);
// Pixels with score > threshold, at least `border` from each edge, best `max_keypoints`
// (ties in row-major order).
Keypoints selectKeypoints(const cv::Mat& heat, double threshold, int border, int max_keypoints);
// Bilinear samples of a [1,D,h,w] descriptor map at net-input pixel points (SuperPoint's
// grid_sample with align_corners, zero padding), rows L2-normalised: N x D CV_32F.
cv::Mat sampleDescriptors(const cv::Mat& descriptors, const std::vector<cv::Point2f>& points);

// LightGlue's normalize_keypoints: (k - wh/2) / (max(w, h) / 2).
std::vector<cv::Point2f> normalizeKeypoints(const std::vector<cv::Point2f>& points, cv::Size image);

using IndexMatch = std::pair<int, int>;  // (index in image 0, index in image 1)
// Mutual nearest neighbours of unit descriptor rows with cosine >= min_similarity.
std::vector<IndexMatch> mutualNearestMatches(const cv::Mat& desc0, const cv::Mat& desc1, double min_similarity);
// LightGlue filter_matches on an n0 x n1 log-assignment matrix (CV_32F): mutual argmax
// with exp(score) > threshold.
std::vector<IndexMatch> filterMatchScores(const cv::Mat& scores, double threshold);

// What extract() returns for this matcher.
class SuperPointFeatures final : public FrameFeatures {
 public:
  std::vector<cv::Point2f> keypoints;  // image pixels (x = col, y = row)
  Keypoints net;                       // net-input pixels, scores
  cv::Mat descriptors;                 // keypoints x D, unit rows
  cv::Size net_size;                   // SuperPoint input size
  cv::Size image_size;                 // image the keypoints are in
  const cv::Mat* localDescriptors() const override { return &descriptors; }
};

// Loads SuperPoint and, unless lightglue.model is empty, LightGlue; checks both with a
// warm-up on an `image_size` frame. tango::Error naming the file on any mismatch.
std::unique_ptr<SegmentMatcher> makeSuperPointLightGlue(const SuperPointConfig& superpoint,
                                                        const LightGlueConfig& lightglue, cv::Size image_size);

}  // namespace tango::perception
