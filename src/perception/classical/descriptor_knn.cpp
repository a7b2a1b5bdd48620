#include "perception/classical/descriptor_knn.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "core/error.hpp"
#include "core/simd.hpp"

#if TANGO_HAVE_X86_DISPATCH
#include <immintrin.h>
#endif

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

#if TANGO_HAVE_X86_DISPATCH
// Packed rows (packDescriptors: byte-valued, as int16, zero-padded to whole 512-bit blocks
// and whole tiles of rows): |a − b|² = |a|² + |b|² − 2 a·b is exact in int32, and
// madd_epi16 makes 16 (AVX2) or 32 (AVX-512) products per instruction. The float scan's
// sums are exact too (integers below 2^24): the same distances, the same neighbours.
constexpr int kIntTile = 4;     // rows per tile are padded to this
constexpr int kIntBlock = 32;   // row length is padded to this many int16 (one 512-bit register)

// Offers a tile row's squared distances from its dot products with up to four b rows.
inline void offerDots(const PackedDescriptors& a, const PackedDescriptors& b, int i, int j0, int nb,
                      const std::int32_t dot[4], TwoNearestBothWays& out) {
  for (int c = 0; c < nb; ++c) {
    const float d = static_cast<float>(a.norms[i] + b.norms[j0 + c] - 2 * dot[c]);
    offer(out.forward[i], d, j0 + c);
    offer(out.backward[j0 + c], d, i);
  }
}

// Lane c of the result is the sum of the 8 lanes of h[c].
[[gnu::target("avx2")]] inline __m128i sum4(const __m256i h[4]) {
  const __m256i s = _mm256_hadd_epi32(_mm256_hadd_epi32(h[0], h[1]), _mm256_hadd_epi32(h[2], h[3]));
  return _mm_add_epi32(_mm256_castsi256_si128(s), _mm256_extracti128_si256(s, 1));
}

// Squared L2 of byte-valued rows by int16 dot products, tile by tile in the float scan's
// order (the same ties): 2 × 4 rows, whose 8 accumulators and 6 loads fit AVX2's 16 registers.
[[gnu::target("avx2")]] void scanInt16Avx2(const PackedDescriptors& a, int rows_a, const PackedDescriptors& b,
                                           int rows_b, TwoNearestBothWays& out) {
  constexpr int kA = 2;
  const int blocks = a.stride / 16;
  for (int i0 = 0; i0 < rows_a; i0 += kA) {
    for (int j0 = 0; j0 < rows_b; j0 += kIntTile) {
      __m256i acc[kA][kIntTile];
      for (auto& row : acc)
        for (auto& x : row) x = _mm256_setzero_si256();
      for (int k = 0; k < blocks; ++k) {
        __m256i vb[kIntTile];
        for (int c = 0; c < kIntTile; ++c)
          vb[c] = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(b.row(j0 + c) + 16 * k));
        for (int r = 0; r < kA; ++r) {
          const __m256i va = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(a.row(i0 + r) + 16 * k));
          for (int c = 0; c < kIntTile; ++c) acc[r][c] = _mm256_add_epi32(acc[r][c], _mm256_madd_epi16(va, vb[c]));
        }
      }
      for (int r = 0; r < std::min(kA, rows_a - i0); ++r) {
        alignas(16) std::int32_t dot[4];
        _mm_store_si128(reinterpret_cast<__m128i*>(dot), sum4(acc[r]));
        offerDots(a, b, i0 + r, j0, std::min(kIntTile, rows_b - j0), dot, out);
      }
    }
  }
}

// Lanes 4r + c of a 4 × 4 tile with r < rows and c < cols.
inline __mmask16 tileMask(int rows, int cols) {
  const unsigned row = (1u << std::min(cols, 4)) - 1u;
  unsigned mask = 0;
  for (int r = 0; r < std::min(rows, 4); ++r) mask |= row << (4 * r);
  return static_cast<__mmask16>(mask);
}

// The same with 512-bit registers: 4 × 4 rows (16 accumulators and 8 loads of 32), and
// the tile's distances compared with the rows' second nearest at once.
// GCC 12's AVX-512 headers start some intrinsics from an undefined register and warn
// about it (GCC bug 105593, fixed in 13): not this code's values.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
[[gnu::target("avx2,avx512f,avx512bw")]] void scanInt16Avx512(const PackedDescriptors& a, int rows_a,
                                                              const PackedDescriptors& b, int rows_b,
                                                              TwoNearestBothWays& out) {
  const int blocks = a.stride / kIntBlock;
  const __m512i kRowLanes = _mm512_setr_epi32(0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3);
  // Each row's current second-nearest distance, padded to whole tiles.
  std::vector<float> second_nearest_a(a.norms.size(), std::numeric_limits<float>::infinity());
  std::vector<float> second_nearest_b(b.norms.size(), std::numeric_limits<float>::infinity());
  for (int i0 = 0; i0 < rows_a; i0 += kIntTile) {
    for (int j0 = 0; j0 < rows_b; j0 += kIntTile) {
      __m512i acc[kIntTile][kIntTile];
      for (auto& row : acc)
        for (auto& x : row) x = _mm512_setzero_si512();
      for (int k = 0; k < blocks; ++k) {
        __m512i vb[kIntTile];
        for (int c = 0; c < kIntTile; ++c) vb[c] = _mm512_loadu_si512(b.row(j0 + c) + kIntBlock * k);
        for (int r = 0; r < kIntTile; ++r) {
          const __m512i va = _mm512_loadu_si512(a.row(i0 + r) + kIntBlock * k);
          for (int c = 0; c < kIntTile; ++c) acc[r][c] = _mm512_add_epi32(acc[r][c], _mm512_madd_epi16(va, vb[c]));
        }
      }
      // The tile's 16 squared distances (lane 4r + c), as floats (exact below 2^24).
      alignas(64) std::int32_t dots[16];
      for (int r = 0; r < kIntTile; ++r) {
        __m256i h[kIntTile];
        for (int c = 0; c < kIntTile; ++c)
          h[c] = _mm512_castsi512_si256(_mm512_add_epi32(acc[r][c], _mm512_shuffle_i64x2(acc[r][c], acc[r][c], 0xEE)));
        _mm_store_si128(reinterpret_cast<__m128i*>(dots + 4 * r), sum4(h));
      }
      const __m512i norm_a = _mm512_permutexvar_epi32(
          kRowLanes, _mm512_castsi128_si512(_mm_loadu_si128(reinterpret_cast<const __m128i*>(&a.norms[i0]))));
      const __m512i norm_b = _mm512_broadcast_i32x4(_mm_loadu_si128(reinterpret_cast<const __m128i*>(&b.norms[j0])));
      const __m512 d = _mm512_cvtepi32_ps(
          _mm512_sub_epi32(_mm512_add_epi32(norm_a, norm_b), _mm512_slli_epi32(_mm512_load_si512(dots), 1)));
      // Most pairs are farther than both rows' second nearest so far: offer only the others.
      const __m512 second_a =
          _mm512_permutexvar_ps(kRowLanes, _mm512_castps128_ps512(_mm_loadu_ps(&second_nearest_a[i0])));
      const __m512 second_b = _mm512_broadcast_f32x4(_mm_loadu_ps(&second_nearest_b[j0]));
      __mmask16 closer = (_mm512_cmp_ps_mask(d, second_a, _CMP_LT_OQ) | _mm512_cmp_ps_mask(d, second_b, _CMP_LT_OQ)) &
                         tileMask(rows_a - i0, rows_b - j0);
      if (!closer) continue;
      alignas(64) float dist[16];
      _mm512_store_ps(dist, d);
      for (; closer; closer &= closer - 1) {  // lowest lane first: the float scan's order
        const int lane = __builtin_ctz(closer);
        const int i = i0 + lane / 4, j = j0 + lane % 4;
        offer(out.forward[i], dist[lane], j);
        offer(out.backward[j], dist[lane], i);
        second_nearest_a[i] = out.forward[i].d2;
        second_nearest_b[j] = out.backward[j].d2;
      }
    }
  }
}

#pragma GCC diagnostic pop

bool haveAvx2() {
  static const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("popcnt");
  return avx2;
}

// The int16 scan for this CPU; false (nothing done) for rows that do not pack.
bool scanBytes(const cv::Mat& a, const cv::Mat& b, const PackedDescriptors* packed_a,
               const PackedDescriptors* packed_b, KnnScan which, TwoNearestBothWays& out) {
  static const bool have_avx512 = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw");
  const bool avx512 = have_avx512 && which == KnnScan::kAuto;
  if (which == KnnScan::kFloat) return false;
  PackedDescriptors own_a, own_b;
  if (!packed_a) packed_a = &(own_a = packDescriptors(a));
  if (!packed_a->valid) return false;
  if (!packed_b) packed_b = &(own_b = packDescriptors(b));
  if (!packed_b->valid) return false;
  require(packed_a->rows == a.rows && packed_b->rows == b.rows,
          "descriptor matching: packed rows {} and {} for {} and {} descriptors: expected the same", packed_a->rows,
          packed_b->rows, a.rows, b.rows);
  if (avx512)
    scanInt16Avx512(*packed_a, a.rows, *packed_b, b.rows, out);
  else
    scanInt16Avx2(*packed_a, a.rows, *packed_b, b.rows, out);
  return true;
}
#endif

// The scan for this CPU, then distances as reported (L2 from squared L2).
template <class Distance>
void nearestBothWays(const cv::Mat& a, const cv::Mat& b, const PackedDescriptors* packed_a,
                     const PackedDescriptors* packed_b, KnnScan which, TwoNearestBothWays& out) {
#if TANGO_HAVE_X86_DISPATCH
  // SIFT's byte-valued rows take the int16 scan; the rest the one for their type.
  if (std::is_same_v<Distance, SquaredL2> && scanBytes(a, b, packed_a, packed_b, which, out)) {
  } else if (haveAvx2()) {
    scanAvx2<Distance>(a, b, out);
  } else {
    scan<Distance>(a, b, out);
  }
#else
  (void)packed_a, (void)packed_b, (void)which;
  scan<Distance>(a, b, out);
#endif
  for (auto* side : {&out.forward, &out.backward})
    for (TwoNearest& t : *side) {
      t.d1 = Distance::finish(t.d1);
      t.d2 = Distance::finish(t.d2);
    }
}

}  // namespace

PackedDescriptors packDescriptors(const cv::Mat& m) {
  PackedDescriptors out;
#if TANGO_HAVE_X86_DISPATCH
  if (m.type() != CV_32FC1 || !haveAvx2()) return out;
  out.rows = m.rows;
  out.stride = (m.cols + kIntBlock - 1) / kIntBlock * kIntBlock;
  const int rows = (m.rows + kIntTile - 1) / kIntTile * kIntTile;
  out.data.assign(static_cast<std::size_t>(rows) * out.stride, 0);
  out.norms.assign(static_cast<std::size_t>(rows), 0);
  for (int r = 0; r < m.rows; ++r) {
    const float* src = m.ptr<float>(r);
    std::int16_t* dst = out.data.data() + static_cast<std::size_t>(r) * out.stride;
    std::int32_t norm = 0;
    for (int c = 0; c < m.cols; ++c) {
      if (!(src[c] >= 0.f && src[c] <= 255.f)) return {};  // NaN too
      dst[c] = static_cast<std::int16_t>(src[c]);
      if (static_cast<float>(dst[c]) != src[c]) return {};
      norm += dst[c] * dst[c];
    }
    out.norms[r] = norm;
  }
  out.valid = true;
#endif
  return out;
}

TwoNearestBothWays twoNearestBothWays(const cv::Mat& a, const cv::Mat& b, const PackedDescriptors* packed_a,
                                      const PackedDescriptors* packed_b, KnnScan which) {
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
    nearestBothWays<SquaredL2>(a, b, packed_a, packed_b, which, out);
  else
    nearestBothWays<Hamming>(a, b, nullptr, nullptr, which, out);
  return out;
}

}  // namespace tango::perception
