#include "control/cost_map.hpp"

#include <algorithm>
#include <vector>

#include "core/error.hpp"

namespace tango::control {

int erodeGrid(const cv::Mat& free, int k, cv::Mat& eroded) {
  require(!free.empty() && free.type() == CV_8UC1, "erodeGrid: expected a non-empty CV_8UC1 grid");
  require(k >= 1, "erodeGrid: kernel {} cells: expected >= 1", k);
  const int rows = free.rows, cols = free.cols, o = k / 2;
  eroded.create(rows, cols, CV_8UC1);
  int count = 0;
  for (int r = 0; r < rows; ++r) {
    const int r0 = std::max(0, r - o), r1 = std::min(rows - 1, r - o + k - 1);
    std::uint8_t* out = eroded.ptr<std::uint8_t>(r);
    for (int c = 0; c < cols; ++c) {
      const int c0 = std::max(0, c - o), c1 = std::min(cols - 1, c - o + k - 1);
      std::uint8_t m = 1;
      for (int i = r0; i <= r1 && m; ++i) {
        const std::uint8_t* in = free.ptr<std::uint8_t>(i);
        for (int j = c0; j <= c1; ++j) m &= in[j] != 0;
      }
      out[c] = m;
      count += m;
    }
  }
  return count;
}

namespace {
// BORDER_REFLECT_101 index (mirror without repeating the edge); needs n > radius.
inline int reflect101(int i, int n) {
  if (i < 0) return -i;
  if (i >= n) return 2 * n - 2 - i;
  return i;
}
}  // namespace

void costFromEroded(const cv::Mat& eroded, int k, double cost_scale, cv::Mat& cost) {
  require(!eroded.empty() && eroded.type() == CV_8UC1, "costFromEroded: expected a non-empty CV_8UC1 grid");
  require(k >= 1 && k % 2 == 1, "costFromEroded: blur {} cells: expected odd >= 1", k);
  const int rows = eroded.rows, cols = eroded.cols, h = k / 2;
  require(rows > h && cols > h, "costFromEroded: grid {}x{} smaller than the blur radius {}", cols, rows, h);
  // Separable window counts (exact integers), so the mean is one correctly rounded division.
  std::vector<int> horiz(static_cast<std::size_t>(rows) * cols);
  for (int r = 0; r < rows; ++r) {
    const std::uint8_t* in = eroded.ptr<std::uint8_t>(r);
    int* hr = &horiz[static_cast<std::size_t>(r) * cols];
    for (int c = 0; c < cols; ++c) {
      int s = 0;
      for (int j = c - h; j <= c + h; ++j) s += in[reflect101(j, cols)] != 0;
      hr[c] = s;
    }
  }
  cost.create(rows, cols, CV_32FC1);
  const float area = static_cast<float>(k * k);
  const float scale = static_cast<float>(cost_scale);
  float lowest = 0.f;
  for (int r = 0; r < rows; ++r) {
    float* out = cost.ptr<float>(r);
    for (int c = 0; c < cols; ++c) {
      int s = 0;
      for (int i = r - h; i <= r + h; ++i) s += horiz[static_cast<std::size_t>(reflect101(i, rows)) * cols + c];
      const float blur = static_cast<float>(s) / area;
      const float v = (1.0f - blur) * scale + 1.0f;
      out[c] = v;
      lowest = (r == 0 && c == 0) ? v : std::min(lowest, v);
    }
  }
  for (int r = 0; r < rows; ++r) {
    float* out = cost.ptr<float>(r);
    for (int c = 0; c < cols; ++c) out[c] = out[c] - lowest;
  }
}

}  // namespace tango::control
