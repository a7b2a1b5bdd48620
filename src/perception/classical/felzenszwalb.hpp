#pragma once
// Felzenszwalb-Huttenlocher graph segmentation (IJCV 2004) of a smoothed colour image:
// 4-connected pixel graph, edge weight = Euclidean colour distance; edges in ascending
// weight join two components when the weight is at most both components' internal
// difference + k / size; then components below `min_size` pixels join their neighbour
// along the lightest edge. The edges are ordered by a stable radix sort of the float
// weights (exact and deterministic, unlike a comparison sort with ties), so a 320x240
// image takes a few milliseconds (docs/perception.md measures it against OpenCV ximgproc).
#include <opencv2/core/mat.hpp>

namespace tango::perception {

// `image`: CV_32FC3 (already smoothed). Returns CV_32SC1 labels 0..n-1, numbered in
// row-major order of each component's first pixel. tango::Error on another type, an empty
// image, k <= 0 or min_size < 1.
cv::Mat felzenszwalbLabels(const cv::Mat& image, double k, int min_size);

}  // namespace tango::perception
