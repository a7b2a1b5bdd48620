#include "topomap/delaunay.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"

namespace tango::topomap {
namespace {

using Edges = std::vector<std::pair<int, int>>;

void addEdge(Edges& edges, int a, int b) {
  if (a == b) return;
  edges.emplace_back(std::min(a, b), std::max(a, b));
}

void sortUnique(Edges& edges) {
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
}

// All points on one line (relative to the spread of the set)?  Then the Delaunay graph
// is the chain of points sorted along that line.
bool chainIfCollinear(const std::vector<cv::Point2d>& p, Edges& edges) {
  const std::size_t n = p.size();
  std::size_t far = 0;
  double best = -1;
  for (std::size_t i = 1; i < n; ++i) {
    const double d = cv::norm(p[i] - p[0]);
    if (d > best) best = d, far = i;
  }
  const cv::Point2d dir = (p[far] - p[0]) * (1.0 / std::max(best, 1e-12));
  for (std::size_t i = 1; i < n; ++i) {
    const cv::Point2d q = p[i] - p[0];
    if (std::abs(dir.x * q.y - dir.y * q.x) > 1e-6 * std::max(best, 1.0)) return false;
  }
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return (p[a] - p[0]).dot(dir) < (p[b] - p[0]).dot(dir); });
  for (std::size_t k = 1; k < n; ++k) addEdge(edges, order[k - 1], order[k]);
  return true;
}

}  // namespace

std::vector<std::pair<int, int>> delaunayEdges(const std::vector<Vec2f>& points) {
  const int n = static_cast<int>(points.size());
  for (int i = 0; i < n; ++i)
    require(points[i].allFinite(), "delaunay: point {} ({}, {}) is not finite", i, points[i].x(), points[i].y());
  Edges edges;
  if (n <= 3) {  // docs/reference.md §7.3: complete graph on <= 3 segments
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) edges.emplace_back(i, j);
    return edges;
  }
  // Exact duplicates (segments with equal centroids) would make Subdiv2D's point
  // location fail; shift the k-th copy by k·1e-3 px along a fixed diagonal.
  std::vector<cv::Point2d> p(n);
  std::map<std::pair<float, float>, int> seen;
  for (int i = 0; i < n; ++i) {
    const int k = seen[{points[i].x(), points[i].y()}]++;
    p[i] = cv::Point2d(points[i].x() + 1e-3 * k, points[i].y() + 0.7e-3 * k);
  }
  if (chainIfCollinear(p, edges)) {
    sortUnique(edges);
    return edges;
  }
  double x0 = p[0].x, x1 = p[0].x, y0 = p[0].y, y1 = p[0].y;
  for (const auto& q : p) x0 = std::min(x0, q.x), x1 = std::max(x1, q.x), y0 = std::min(y0, q.y), y1 = std::max(y1, q.y);
  // Keep every point strictly inside the rectangle: a margin of one spread (>= 1 px).
  const double margin = std::max({x1 - x0, y1 - y0, 1.0});
  const cv::Rect2f rect(static_cast<float>(x0 - margin), static_cast<float>(y0 - margin),
                        static_cast<float>(x1 - x0 + 2 * margin), static_cast<float>(y1 - y0 + 2 * margin));
  cv::Subdiv2D subdiv(rect);
  std::map<std::pair<float, float>, int> index_of;  // inserted coordinates → point index
  std::vector<int> refused;
  for (int i = 0; i < n; ++i) {
    const cv::Point2f q(static_cast<float>(p[i].x), static_cast<float>(p[i].y));
    if (index_of.count({q.x, q.y})) {  // collapsed to an existing float: treat as refused
      refused.push_back(i);
      continue;
    }
    try {
      subdiv.insert(q);
      index_of[{q.x, q.y}] = i;
    } catch (const cv::Exception&) {  // PTLOC_ERROR on near-duplicates (OpenCV 4.6)
      refused.push_back(i);
    }
  }
  std::vector<cv::Vec4f> list;
  subdiv.getEdgeList(list);
  for (const auto& e : list) {
    auto a = index_of.find({e[0], e[1]});
    auto b = index_of.find({e[2], e[3]});
    if (a == index_of.end() || b == index_of.end()) continue;  // touches a virtual outer vertex
    addEdge(edges, a->second, b->second);
  }
  // Subdiv2D's outer triangle is finite, so a hull edge whose circumcircle reaches a
  // virtual vertex can be missing; every convex-hull edge is a Delaunay edge, so add
  // them (unless another point lies on the edge, where the edge is split).
  std::vector<cv::Point2f> inserted;
  std::vector<int> inserted_index;
  for (const auto& [xy, i] : index_of) inserted.emplace_back(xy.first, xy.second), inserted_index.push_back(i);
  std::vector<int> hull;
  cv::convexHull(inserted, hull, false, false);
  for (std::size_t h = 0; h < hull.size(); ++h) {
    const int a = inserted_index[hull[h]], b = inserted_index[hull[(h + 1) % hull.size()]];
    const cv::Point2d ab = p[b] - p[a];
    const double len2 = ab.dot(ab);
    bool split = false;
    for (const auto& [xy, m] : index_of) {
      if (m == a || m == b) continue;
      const cv::Point2d am = p[m] - p[a];
      const double t = am.dot(ab) / std::max(len2, 1e-12);
      if (t > 0 && t < 1 && std::abs(ab.x * am.y - ab.y * am.x) < 1e-9 * std::max(len2, 1.0)) split = true;
    }
    if (!split) addEdge(edges, a, b);
  }
  for (int i : refused) {
    int best = -1;
    double best_d = 0;
    for (const auto& [xy, j] : index_of) {
      const double d = cv::norm(p[i] - p[j]);
      if (best < 0 || d < best_d) best = j, best_d = d;
    }
    if (best >= 0) addEdge(edges, i, best);
  }
  sortUnique(edges);
  return edges;
}

}  // namespace tango::topomap
