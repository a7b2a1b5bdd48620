#include "perception/classical/graph_segmenter.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <opencv2/imgproc.hpp>
#include <queue>
#include <unordered_map>

#include "core/error.hpp"
#include "perception/classical/felzenszwalb.hpp"

namespace tango::perception {
namespace {

// Region adjacency graph with union-find; merged regions keep summed statistics.
class RegionGraph {
 public:
  RegionGraph(const cv::Mat& labels, const cv::Mat& lab, int n)
      : parent_(n), area_(n, 0), perimeter_(n, 0), sum_(n), adj_(n) {
    std::iota(parent_.begin(), parent_.end(), 0);
    for (auto& s : sum_) s = cv::Vec3d(0, 0, 0);
    for (int r = 0; r < labels.rows; ++r) {
      const int* row = labels.ptr<int>(r);
      const int* below = r + 1 < labels.rows ? labels.ptr<int>(r + 1) : nullptr;
      const cv::Vec3f* colour = lab.ptr<cv::Vec3f>(r);
      for (int c = 0; c < labels.cols; ++c) {
        const int a = row[c];
        ++area_[a];
        sum_[a] += cv::Vec3d(colour[c]);
        perimeter_[a] += (r == 0) + (r + 1 == labels.rows) + (c == 0) + (c + 1 == labels.cols);
        if (c + 1 < labels.cols && row[c + 1] != a) link(a, row[c + 1]);
        if (below && below[c] != a) link(a, below[c]);
      }
    }
    alive_ = n;
  }

  int find(int a) {
    while (parent_[a] != a) a = parent_[a] = parent_[parent_[a]];
    return a;
  }
  int area(int a) const { return area_[a]; }
  // Mean width of a region, pixels: 2·area / perimeter (a w-wide strip gives about w).
  double thickness(int a) const { return 2.0 * area_[a] / std::max(1, perimeter_[a]); }
  int alive() const { return alive_; }
  const std::unordered_map<int, int>& neighbours(int a) const { return adj_[a]; }

  double distance(int a, int b) const {
    const cv::Vec3d d = sum_[a] / area_[a] - sum_[b] / area_[b];
    return std::sqrt(d.dot(d));
  }

  // Merges roots a and b; returns the surviving root.
  int merge(int a, int b) {
    if (adj_[a].size() < adj_[b].size()) std::swap(a, b);
    parent_[b] = a;
    const auto shared = adj_[a].find(b);
    perimeter_[a] += perimeter_[b] - 2 * (shared == adj_[a].end() ? 0 : shared->second);
    area_[a] += area_[b];
    sum_[a] += sum_[b];
    adj_[a].erase(b);
    for (const auto& [n, border] : adj_[b]) {
      if (n == a) continue;
      adj_[a][n] += border;
      auto& back = adj_[n];
      back.erase(b);
      back[a] += border;
    }
    adj_[b].clear();
    --alive_;
    return a;
  }

 private:
  void link(int a, int b) {
    ++adj_[a][b];
    ++adj_[b][a];
    ++perimeter_[a];
    ++perimeter_[b];
  }
  std::vector<int> parent_;
  std::vector<int> area_;
  std::vector<int> perimeter_;  // pixel edges on the region's boundary (neighbours and image border)
  std::vector<cv::Vec3d> sum_;
  std::vector<std::unordered_map<int, int>> adj_;
  int alive_ = 0;
};

// Greedy agglomeration: the closest adjacent pair in mean colour merges first, while closer than `limit`.
void mergeSimilar(RegionGraph& g, int n, double limit) {
  struct Edge {
    double d;
    int a, b, va, vb;
    bool operator>(const Edge& o) const { return d > o.d || (d == o.d && (a > o.a || (a == o.a && b > o.b))); }
  };
  std::vector<int> version(n, 0);
  std::priority_queue<Edge, std::vector<Edge>, std::greater<>> queue;
  for (int a = 0; a < n; ++a)
    for (const auto& [b, border] : g.neighbours(a))
      if (a < b) queue.push({g.distance(a, b), a, b, 0, 0});
  while (!queue.empty() && queue.top().d < limit) {
    const Edge e = queue.top();
    queue.pop();
    if (g.find(e.a) != e.a || g.find(e.b) != e.b || version[e.a] != e.va || version[e.b] != e.vb) continue;
    const int m = g.merge(e.a, e.b);
    ++version[m];
    for (const auto& [b, border] : g.neighbours(m)) queue.push({g.distance(m, b), std::min(m, b), std::max(m, b),
                                                                 version[std::min(m, b)], version[std::max(m, b)]});
  }
}

// Smallest region first merges into its most similar neighbour until all reach `min_area` and
// `min_thickness` (thin strips are the blurred boundaries between two regions, not objects).
void mergeSmall(RegionGraph& g, int n, int min_area, double min_thickness) {
  using Item = std::pair<int, int>;  // (area, root)
  const auto small = [&](int a) { return g.area(a) < min_area || g.thickness(a) < min_thickness; };
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  for (int a = 0; a < n; ++a)
    if (small(a)) queue.push({g.area(a), a});
  while (!queue.empty()) {
    const auto [area, a] = queue.top();
    queue.pop();
    if (g.find(a) != a || g.area(a) != area || g.neighbours(a).empty()) continue;
    int best = -1;
    double best_d = 0;
    for (const auto& [b, border] : g.neighbours(a)) {
      const double d = g.distance(a, b);
      if (best < 0 || d < best_d || (d == best_d && b < best)) {
        best = b;
        best_d = d;
      }
    }
    const int m = g.merge(a, best);
    if (small(m)) queue.push({g.area(m), m});
  }
}

class GraphSegmenter final : public Segmenter {
 public:
  explicit GraphSegmenter(const GraphSegmenterConfig& config) : config_(config) {
    // OpenCV builds its RGB -> Lab tables on the first conversion and keeps them for the
    // process. Built here, on the thread that makes the segmenter, rather than on a worker of
    // a parallel map build, whose exit leaves them unreachable (LeakSanitizer reports them).
    cv::Mat lab;
    cv::cvtColor(cv::Mat(1, 1, CV_32FC3, cv::Scalar(0.5f, 0.5f, 0.5f)), lab, cv::COLOR_RGB2Lab);
  }
  Segments segment(const Observation& obs) const override {
    validateObservation(obs, "classical segmenter");
    return graphSegment(obs.rgb, config_);
  }

 private:
  GraphSegmenterConfig config_;
};

}  // namespace

cv::Mat mergeRegions(const cv::Mat& labels, const cv::Mat& lab, double merge_distance, int min_area_px,
                     double min_thickness_px) {
  require(labels.type() == CV_32SC1 && !labels.empty(), "mergeRegions: labels type {}: expected non-empty CV_32SC1",
          labels.type());
  require(lab.type() == CV_32FC3 && lab.size() == labels.size(), "mergeRegions: colours must be CV_32FC3 of {}x{}",
          labels.cols, labels.rows);
  double lo = 0, hi = 0;
  cv::minMaxLoc(labels, &lo, &hi);
  require(lo >= 0 && hi < static_cast<double>(labels.total()), "mergeRegions: labels in [{}, {}]: expected 0..{}", lo,
          hi, labels.total() - 1);
  const int n = static_cast<int>(hi) + 1;
  RegionGraph g(labels, lab, n);
  if (merge_distance > 0) mergeSimilar(g, n, merge_distance);
  if (min_area_px > 1 || min_thickness_px > 0) mergeSmall(g, n, min_area_px, min_thickness_px);

  // Relabel roots by descending area (ties by root index: deterministic).
  std::vector<int> roots;
  for (int a = 0; a < n; ++a)
    if (g.find(a) == a && g.area(a) > 0) roots.push_back(a);
  std::stable_sort(roots.begin(), roots.end(), [&](int a, int b) { return g.area(a) > g.area(b); });
  std::vector<int> new_label(n, -1);
  for (std::size_t i = 0; i < roots.size(); ++i) new_label[roots[i]] = static_cast<int>(i);
  for (int a = 0; a < n; ++a) new_label[a] = new_label[g.find(a)];
  cv::Mat out(labels.size(), CV_32SC1);
  for (int r = 0; r < labels.rows; ++r) {
    const int* in = labels.ptr<int>(r);
    int* o = out.ptr<int>(r);
    for (int c = 0; c < labels.cols; ++c) o[c] = new_label[in[c]];
  }
  return out;
}

Segments graphSegment(const cv::Mat& rgb, const GraphSegmenterConfig& config) {
  require(!rgb.empty() && rgb.type() == CV_8UC3, "graphSegment: image type {} size {}x{}: expected non-empty CV_8UC3",
          rgb.type(), rgb.cols, rgb.rows);
  // Lab in its natural units (L 0..100, a/b about -128..127), so `k` and the merge distance are
  // perceptual colour differences rather than RGB steps.
  cv::Mat rgb_f, lab;
  rgb.convertTo(rgb_f, CV_32FC3, 1.0 / 255.0);
  cv::cvtColor(rgb_f, lab, cv::COLOR_RGB2Lab);

  // One blur feeds the graph and the merging colours (so texture does not dominate the means).
  cv::Mat lab_blur;
  if (config.sigma > 0)
    cv::GaussianBlur(lab, lab_blur, cv::Size(0, 0), config.sigma);
  else
    lab_blur = lab;
  const cv::Mat fh_labels = felzenszwalbLabels(lab_blur, config.k, config.graph_min_size_px);
  const int image_area = rgb.rows * rgb.cols;
  const int min_area = std::max(1, static_cast<int>(std::ceil(config.min_area_fraction * image_area)));
  const cv::Mat labels = mergeRegions(fh_labels, lab_blur, config.merge_lab_distance, min_area, config.min_thickness_px);

  // One pass for boxes, areas and centroids of the kept (largest) labels, one to fill the masks.
  double hi = 0;
  cv::minMaxLoc(labels, nullptr, &hi);
  const int kept = std::min(static_cast<int>(hi) + 1, config.max_segments);
  std::vector<int> x0(kept, rgb.cols), y0(kept, rgb.rows), x1(kept, -1), y1(kept, -1), area(kept, 0);
  std::vector<double> sx(kept, 0), sy(kept, 0);
  for (int r = 0; r < labels.rows; ++r) {
    const int* row = labels.ptr<int>(r);
    for (int c = 0; c < labels.cols; ++c) {
      const int l = row[c];
      if (l >= kept) continue;
      x0[l] = std::min(x0[l], c);
      x1[l] = std::max(x1[l], c);
      y0[l] = std::min(y0[l], r);
      y1[l] = std::max(y1[l], r);
      ++area[l];
      sx[l] += c;
      sy[l] += r;
    }
  }
  Segments out;
  out.width = rgb.cols;
  out.height = rgb.rows;
  for (int l = 0; l < kept; ++l) {
    if (area[l] < min_area) continue;  // only a region with no neighbour to merge into (thin ones are kept)
    Segment s;
    s.bbox = cv::Rect(x0[l], y0[l], x1[l] - x0[l] + 1, y1[l] - y0[l] + 1);
    s.mask = (labels(s.bbox) == l);
    s.area = area[l];
    s.centroid = Vec2f(static_cast<float>(sx[l] / area[l]), static_cast<float>(sy[l] / area[l]));
    out.items.push_back(std::move(s));
  }
  sortByAreaDescending(out);
  return out;
}

std::unique_ptr<Segmenter> makeGraphSegmenter(const GraphSegmenterConfig& config) {
  config.validate();
  return std::make_unique<GraphSegmenter>(config);
}

}  // namespace tango::perception
