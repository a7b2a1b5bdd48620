#pragma once
// The two nearest neighbours of every descriptor, in both directions, from one pass over
// the distance matrix: what two cv::BFMatcher::knnMatch(k = 2) calls (a → b and b → a)
// return, with half the distance computations, tiled for the cache and with an
// AVX2/POPCNT version chosen at run time. L2 for CV_32F rows (SIFT), Hamming for CV_8U
// rows (ORB). Ties keep the lower index, as BFMatcher does.
#include <cstdint>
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

// Byte-valued float rows (OpenCV's SIFT saturates its descriptors to 0..255) as int16 with
// their squared norms, for an exact integer scan (twice the float scan's products per
// instruction, the same distances). Pack a frame's rows once when it is matched with
// several frames (the map side of localisation).
struct PackedDescriptors {
  bool valid = false;               // false: the rows are not byte-valued, or no AVX2 (float scan)
  int rows = 0;                     // descriptors packed
  int stride = 0;                   // int16 per row, zero-padded to whole SIMD blocks
  std::vector<std::int16_t> data;   // rows padded to whole tiles with zero rows
  std::vector<std::int32_t> norms;  // squared norm per (padded) row
  const std::int16_t* row(int r) const { return data.data() + static_cast<std::size_t>(r) * stride; }
};
PackedDescriptors packDescriptors(const cv::Mat& rows);

// tango::Error unless a and b are both CV_32FC1 or both CV_8UC1 with the same columns.
// `packed_a` / `packed_b`: packDescriptors of a / b when the caller has them (else packed
// here when they pack); tango::Error if their row counts differ from a's / b's.
// `which` picks the implementation; kAuto, the fastest this CPU has, unless a test checks
// another one (one this CPU lacks falls back to the next slower).
enum class KnnScan { kAuto, kFloat, kInt16Avx2 };
TwoNearestBothWays twoNearestBothWays(const cv::Mat& a, const cv::Mat& b, const PackedDescriptors* packed_a = nullptr,
                                      const PackedDescriptors* packed_b = nullptr, KnnScan which = KnnScan::kAuto);

}  // namespace tango::perception
