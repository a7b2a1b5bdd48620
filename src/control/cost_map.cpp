#include "control/cost_map.hpp"

#include <algorithm>
#include <vector>

#include "core/error.hpp"

namespace tango::control {

namespace {
// BORDER_REFLECT_101 index (mirror without repeating the edge); needs n > radius.
inline int reflect101(int i, int n) {
  if (i < 0) return -i;
  if (i >= n) return 2 * n - 2 - i;
  return i;
}
}  // namespace

int erodeGrid(const cv::Mat& free, int k, cv::Mat& eroded) {
  require(!free.empty() && free.type() == CV_8UC1, "erodeGrid: expected a non-empty CV_8UC1 grid");
  require(k >= 1, "erodeGrid: kernel {} cells: expected >= 1", k);
  const int rows = free.rows, cols = free.cols, o = k / 2;
  // A box minimum is separable: rows first, then columns, each over the in-grid part of
  // the window (the geodesic border never erodes).
  std::vector<std::uint8_t> horiz(static_cast<std::size_t>(rows) * cols);
  for (int r = 0; r < rows; ++r) {
    const std::uint8_t* in = free.ptr<std::uint8_t>(r);
    std::uint8_t* h = &horiz[static_cast<std::size_t>(r) * cols];
    for (int c = 0; c < cols; ++c) {
      const int c0 = std::max(0, c - o), c1 = std::min(cols - 1, c - o + k - 1);
      std::uint8_t m = 1;
      for (int j = c0; j <= c1; ++j) m &= static_cast<std::uint8_t>(in[j] != 0);
      h[c] = m;
    }
  }
  eroded.create(rows, cols, CV_8UC1);
  int count = 0;
  for (int r = 0; r < rows; ++r) {
    const int r0 = std::max(0, r - o), r1 = std::min(rows - 1, r - o + k - 1);
    std::uint8_t* out = eroded.ptr<std::uint8_t>(r);
    std::fill(out, out + cols, std::uint8_t{1});
    for (int i = r0; i <= r1; ++i) {
      const std::uint8_t* h = &horiz[static_cast<std::size_t>(i) * cols];
      for (int c = 0; c < cols; ++c) out[c] &= h[c];
    }
    for (int c = 0; c < cols; ++c) count += out[c];
  }
  return count;
}

void costFromEroded(const cv::Mat& eroded, int k, double cost_scale, cv::Mat& cost) {
  require(!eroded.empty() && eroded.type() == CV_8UC1, "costFromEroded: expected a non-empty CV_8UC1 grid");
  require(k >= 1 && k % 2 == 1, "costFromEroded: blur {} cells: expected odd >= 1", k);
  const int rows = eroded.rows, cols = eroded.cols, h = k / 2;
  require(rows > h && cols > h, "costFromEroded: grid {}x{} smaller than the blur radius {}", cols, rows, h);
  // Exact window counts (separable sliding sums over reflected indices), so the mean is one
  // correctly rounded count / k^2; the cost of each count comes from a table.
  std::vector<int> horiz(static_cast<std::size_t>(rows) * cols), padded(cols + 2 * h);
  for (int r = 0; r < rows; ++r) {
    const std::uint8_t* in = eroded.ptr<std::uint8_t>(r);
    for (int j = 0; j < cols + 2 * h; ++j) padded[j] = in[reflect101(j - h, cols)] != 0;
    int* hr = &horiz[static_cast<std::size_t>(r) * cols];
    int s = 0;
    for (int j = 0; j < k; ++j) s += padded[j];
    hr[0] = s;
    for (int c = 1; c < cols; ++c) {
      s += padded[c + k - 1] - padded[c - 1];
      hr[c] = s;
    }
  }
  std::vector<float> table(k * k + 1);
  const float area = static_cast<float>(k * k), scale = static_cast<float>(cost_scale);
  for (int n = 0; n <= k * k; ++n) table[n] = (1.0f - static_cast<float>(n) / area) * scale + 1.0f;
  std::vector<int> counts(static_cast<std::size_t>(rows) * cols);
  int most = 0;
  for (int r = 0; r < rows; ++r) {
    int* out = &counts[static_cast<std::size_t>(r) * cols];
    std::fill(out, out + cols, 0);
    for (int i = r - h; i <= r + h; ++i) {
      const int* hr = &horiz[static_cast<std::size_t>(reflect101(i, rows)) * cols];
      for (int c = 0; c < cols; ++c) out[c] += hr[c];
    }
    for (int c = 0; c < cols; ++c) most = std::max(most, out[c]);
  }
  const float lowest = table[most];  // the cost falls as the count grows
  cost.create(rows, cols, CV_32FC1);
  for (int r = 0; r < rows; ++r) {
    float* out = cost.ptr<float>(r);
    const int* cnt = &counts[static_cast<std::size_t>(r) * cols];
    for (int c = 0; c < cols; ++c) out[c] = table[cnt[c]] - lowest;
  }
}

}  // namespace tango::control
