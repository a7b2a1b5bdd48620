#pragma once
// Traversability from CLIP (docs/reference.md §4.2 step 3): each segment's box crop of the RGB image
// is embedded by a CLIP image-tower export and compared (cosine) with precomputed text
// embeddings of the traversable labels; the mask is the union of traversable segments.
//   image tower: <clip.input> [B,3,224,224] (short side -> 224 bicubic, centre crop,
//                CLIP mean/std) -> <clip.output> [B,D]
//   text embeddings: .npy float32/float64 [L,D], row l embeds clip.labels[l] (any norm;
//                docs/models.md shows how to compute it with the text tower, offline)
// Difference from the reference (docs/reference.md §18.3): a segment is traversable when its best
// label similarity >= clip.threshold; the reference instead lets every label mark its
// single best segment even when nothing traversable is in view (`reference_argmax`).
// Crops are the segment's mask box (the reference uses FastSAM's detection box).
#include <memory>
#include <opencv2/core/mat.hpp>
#include <vector>

#include "perception/dnn/dnn_config.hpp"
#include "perception/traversability.hpp"

namespace tango::perception {

constexpr int kClipSize = 224;

// CLIP preprocessing geometry on a crop of `rgb`: resize the short side to 224 (bicubic),
// centre crop 224x224. CV_8UC3.
cv::Mat clipCrop(const cv::Mat& rgb, const cv::Rect& box);

// similarity: L labels x N segments (CV_32F). Per segment: traversable if its column's
// max >= threshold; with reference_argmax, the argmax segment of each label row instead.
std::vector<bool> selectTraversable(const cv::Mat& similarity, double threshold, bool reference_argmax);

// Loads the image tower and the text embeddings, checks both (embedding sizes agree, one
// row per label) with a warm-up crop. tango::Error naming the file on any mismatch.
std::unique_ptr<Traversability> makeClipTraversability(const ClipConfig& config);

}  // namespace tango::perception
