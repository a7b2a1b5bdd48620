#include "perception/classical/felzenszwalb.hpp"

#include <cmath>
#include <cstring>
#include <numeric>
#include <vector>

#include "core/error.hpp"

namespace tango::perception {
namespace {

struct Edge {
  std::uint32_t key;  // float weight bits: for weights >= 0 their order is the float order
  std::int32_t a, b;
};

// Stable LSD radix sort by key, 11 bits per pass (3 passes cover 32 bits).
void radixSort(std::vector<Edge>& edges) {
  constexpr int kBits = 11, kBuckets = 1 << kBits;
  std::vector<Edge> tmp(edges.size());
  std::vector<std::uint32_t> count(kBuckets);
  for (int shift = 0; shift < 32; shift += kBits) {
    std::fill(count.begin(), count.end(), 0u);
    for (const Edge& e : edges) ++count[(e.key >> shift) & (kBuckets - 1)];
    std::uint32_t sum = 0;
    for (auto& c : count) {
      const std::uint32_t n = c;
      c = sum;
      sum += n;
    }
    for (const Edge& e : edges) tmp[count[(e.key >> shift) & (kBuckets - 1)]++] = e;
    edges.swap(tmp);
  }
}

class Forest {
 public:
  explicit Forest(int n) : parent_(n), size_(n, 1) { std::iota(parent_.begin(), parent_.end(), 0); }
  int find(int a) {
    while (parent_[a] != a) a = parent_[a] = parent_[parent_[a]];
    return a;
  }
  int size(int a) const { return size_[a]; }
  // Joins roots a and b; returns the new root (the larger component's, the lower on ties).
  int join(int a, int b) {
    if (size_[a] < size_[b] || (size_[a] == size_[b] && b < a)) std::swap(a, b);
    parent_[b] = a;
    size_[a] += size_[b];
    return a;
  }

 private:
  std::vector<int> parent_;
  std::vector<int> size_;
};

}  // namespace

cv::Mat felzenszwalbLabels(const cv::Mat& image, double k, int min_size) {
  require(!image.empty() && image.type() == CV_32FC3, "felzenszwalb: image type {}: expected non-empty CV_32FC3",
          image.type());
  require(std::isfinite(k) && k > 0, "felzenszwalb: k = {}: expected > 0", k);
  require(min_size >= 1, "felzenszwalb: min_size = {}: expected >= 1", min_size);
  const int rows = image.rows, cols = image.cols, n = rows * cols;
  std::vector<Edge> edges;
  edges.reserve(static_cast<std::size_t>(2 * n));
  const auto weight = [](const cv::Vec3f& p, const cv::Vec3f& q) {
    const float d0 = p[0] - q[0], d1 = p[1] - q[1], d2 = p[2] - q[2];
    const float w = std::sqrt(d0 * d0 + d1 * d1 + d2 * d2);
    std::uint32_t bits;
    std::memcpy(&bits, &w, sizeof bits);
    return bits;
  };
  for (int r = 0; r < rows; ++r) {
    const auto* row = image.ptr<cv::Vec3f>(r);
    const auto* below = r + 1 < rows ? image.ptr<cv::Vec3f>(r + 1) : nullptr;
    for (int c = 0; c < cols; ++c) {
      const int i = r * cols + c;
      if (c + 1 < cols) edges.push_back({weight(row[c], row[c + 1]), i, i + 1});
      if (below) edges.push_back({weight(row[c], below[c]), i, i + cols});
    }
  }
  for (const Edge& e : edges)  // a NaN colour would sort as a huge weight and merge nothing: refuse it
    require((e.key & 0x7f800000u) != 0x7f800000u, "felzenszwalb: the image has non-finite values");
  radixSort(edges);

  Forest forest(n);
  std::vector<float> threshold(static_cast<std::size_t>(n), static_cast<float>(k));
  for (const Edge& e : edges) {
    const int a = forest.find(e.a), b = forest.find(e.b);
    if (a == b) continue;
    float w;
    std::memcpy(&w, &e.key, sizeof w);
    if (w > threshold[a] || w > threshold[b]) continue;
    const int m = forest.join(a, b);
    threshold[m] = w + static_cast<float>(k / forest.size(m));
  }
  for (const Edge& e : edges) {
    const int a = forest.find(e.a), b = forest.find(e.b);
    if (a != b && (forest.size(a) < min_size || forest.size(b) < min_size)) forest.join(a, b);
  }

  cv::Mat labels(rows, cols, CV_32SC1);
  std::vector<int> id(static_cast<std::size_t>(n), -1);
  int next = 0;
  auto* out = labels.ptr<int>();  // freshly allocated: continuous
  for (int i = 0; i < n; ++i) {
    int& l = id[forest.find(i)];
    if (l < 0) l = next++;
    out[i] = l;
  }
  return labels;
}

}  // namespace tango::perception
