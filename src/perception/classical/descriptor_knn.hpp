#pragma once
// The two nearest neighbours of every descriptor, in both directions, from one pass over
// the distance matrix: what two cv::BFMatcher::knnMatch(k = 2) calls (a → b and b → a)
// return, with half the distance computations, tiled for the cache and with an
// AVX2/POPCNT version chosen at run time. L2 for CV_32F rows (SIFT), Hamming for CV_8U
// rows (ORB). Ties keep the lower index, as BFMatcher does.
#include <limits>
#include <opencv2/core.hpp>
#include <vector>

namespace tango::perception {

struct TwoNearest {
  int best = -1;                                   // index of the nearest descriptor, -1 if none
  float d1 = std::numeric_limits<float>::infinity();  // distance to it
  float d2 = std::numeric_limits<float>::infinity();  // distance to the second nearest
  // Lowe's ratio test (true when there is no second neighbour, as with BFMatcher).
  bool passesRatio(double ratio) const { return best >= 0 && d1 < ratio * d2; }
};

struct TwoNearestBothWays {
  std::vector<TwoNearest> forward;   // per row of a: nearest rows of b
  std::vector<TwoNearest> backward;  // per row of b: nearest rows of a
};

// tango::Error unless a and b are both CV_32FC1 or both CV_8UC1 with the same columns.
TwoNearestBothWays twoNearestBothWays(const cv::Mat& a, const cv::Mat& b);

}  // namespace tango::perception
