#include "perception/classical/descriptor_knn.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>

#include "core/error.hpp"
#include "core/simd.hpp"

namespace tango::perception {
namespace {

constexpr int kTileA = 4;  // rows of a per tile
constexpr int kTileB = 4;  // rows of b per tile: 16 distances share each loaded row

inline void offer(TwoNearest& t, float d, int index) {
  if (d < t.d1) {
    t.d2 = t.d1;
    t.d1 = d;
    t.best = index;
  } else if (d < t.d2) {
    t.d2 = d;
  }
}

// Squared L2 distances of up to kTileA × kTileB float rows. Eight independent lanes
// per pair let the compiler vectorise without reassociating (identical rounding in
// every clone; SIFT descriptors are integers below 2^8, so the sums are exact anyway).
struct SquaredL2 {
  using T = float;
  [[gnu::always_inline]] inline void operator()(const T* const* a, int na, const T* const* b, int nb, int dims,
                                                float out[kTileA][kTileB]) const {
    for (int r = 0; r < na; ++r)
      for (int c = 0; c < nb; ++c) {
        float lanes[8] = {0, 0, 0, 0, 0, 0, 0, 0};
        int k = 0;
        for (; k + 8 <= dims; k += 8)
          for (int l = 0; l < 8; ++l) {
            const float d = a[r][k + l] - b[c][k + l];
            lanes[l] += d * d;
          }
        float s = ((lanes[0] + lanes[1]) + (lanes[2] + lanes[3])) + ((lanes[4] + lanes[5]) + (lanes[6] + lanes[7]));
        for (; k < dims; ++k) {
          const float d = a[r][k] - b[c][k];
          s += d * d;
        }
        out[r][c] = s;
      }
  }
  static float finish(float squared) { return std::sqrt(squared); }
};

// Hamming distances of binary rows, 64 bits at a time.
struct Hamming {
  using T = std::uint8_t;
  [[gnu::always_inline]] inline void operator()(const T* const* a, int na, const T* const* b, int nb, int bytes,
                                                float out[kTileA][kTileB]) const {
    for (int r = 0; r < na; ++r)
      for (int c = 0; c < nb; ++c) {
        int bits = 0, k = 0;
        for (; k + 8 <= bytes; k += 8) {
          std::uint64_t x, y;
          std::memcpy(&x, a[r] + k, 8);
          std::memcpy(&y, b[c] + k, 8);
          bits += __builtin_popcountll(x ^ y);
        }
        for (; k < bytes; ++k) bits += __builtin_popcount(static_cast<unsigned>(a[r][k] ^ b[c][k]));
        out[r][c] = static_cast<float>(bits);
      }
  }
  static float finish(float d) { return d; }
};

template <class Distance>
[[gnu::always_inline]] inline void scan(const cv::Mat& a, const cv::Mat& b, TwoNearestBothWays& out) {
  using T = typename Distance::T;
  const Distance distance;
  const int dims = a.cols;
  const T* ra[kTileA];
  const T* rb[kTileB];
  float d[kTileA][kTileB];
  for (int i0 = 0; i0 < a.rows; i0 += kTileA) {
    const int na = std::min(kTileA, a.rows - i0);
    for (int r = 0; r < na; ++r) ra[r] = a.ptr<T>(i0 + r);
    for (int j0 = 0; j0 < b.rows; j0 += kTileB) {
      const int nb = std::min(kTileB, b.rows - j0);
      for (int c = 0; c < nb; ++c) rb[c] = b.ptr<T>(j0 + c);
      distance(ra, na, rb, nb, dims, d);
      for (int r = 0; r < na; ++r)
        for (int c = 0; c < nb; ++c) {
          offer(out.forward[i0 + r], d[r][c], j0 + c);
          offer(out.backward[j0 + c], d[r][c], i0 + r);
        }
    }
  }
}

#if TANGO_HAVE_X86_DISPATCH
template <class Distance>
[[gnu::target("avx2,popcnt")]] void scanAvx2(const cv::Mat& a, const cv::Mat& b, TwoNearestBothWays& out) {
  scan<Distance>(a, b, out);
}
#endif

// The scan for this CPU, then distances as reported (L2 from squared L2).
template <class Distance>
void nearestBothWays(const cv::Mat& a, const cv::Mat& b, TwoNearestBothWays& out) {
#if TANGO_HAVE_X86_DISPATCH
  static const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("popcnt");
  if (avx2)
    scanAvx2<Distance>(a, b, out);
  else
#endif
    scan<Distance>(a, b, out);
  for (auto* side : {&out.forward, &out.backward})
    for (TwoNearest& t : *side) {
      t.d1 = Distance::finish(t.d1);
      t.d2 = Distance::finish(t.d2);
    }
}

}  // namespace

TwoNearestBothWays twoNearestBothWays(const cv::Mat& a, const cv::Mat& b) {
  require(a.type() == b.type() && (a.type() == CV_32FC1 || a.type() == CV_8UC1),
          "descriptor matching: descriptor types {} and {}: expected both CV_32FC1 (L2) or both CV_8UC1 (Hamming)",
          a.type(), b.type());
  require(a.empty() || b.empty() || a.cols == b.cols, "descriptor matching: {} and {} columns: expected the same",
          a.cols, b.cols);
  TwoNearestBothWays out;
  out.forward.resize(static_cast<std::size_t>(a.rows));
  out.backward.resize(static_cast<std::size_t>(b.rows));
  if (a.empty() || b.empty()) return out;
  if (a.type() == CV_32FC1)
    nearestBothWays<SquaredL2>(a, b, out);
  else
    nearestBothWays<Hamming>(a, b, out);
  return out;
}

}  // namespace tango::perception
