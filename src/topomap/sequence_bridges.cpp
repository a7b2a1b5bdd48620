#include "topomap/sequence_bridges.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

#include <opencv2/core.hpp>

#include "topomap/topo_map.hpp"

namespace tango::topomap {
namespace {

struct DisjointSets {
  std::vector<int> parent;
  explicit DisjointSets(int n) : parent(static_cast<std::size_t>(n)) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void join(int a, int b) { parent[find(a)] = find(b); }
};

int overlapPixels(const perception::Segment& a, const perception::Segment& b) {
  const cv::Rect box = a.bbox & b.bbox;
  if (box.empty()) return 0;
  const cv::Mat ma = a.mask(box - a.bbox.tl()), mb = b.mask(box - b.bbox.tl());
  int n = 0;
  for (int r = 0; r < box.height; ++r) {
    const std::uint8_t* pa = ma.ptr<std::uint8_t>(r);
    const std::uint8_t* pb = mb.ptr<std::uint8_t>(r);
    for (int c = 0; c < box.width; ++c) n += (pa[c] != 0) & (pb[c] != 0);
  }
  return n;
}

// The segment of `other` that shares the most pixels with `s`; the nearest centroid when
// none does (masks need not cover the image).
int bestPartner(const perception::Segment& s, const perception::Segments& other) {
  int best = 0, most = 0;
  float nearest = std::numeric_limits<float>::infinity();
  for (int k = 0; k < static_cast<int>(other.size()); ++k) {
    const int n = overlapPixels(s, other.items[k]);
    if (n > most) most = n, best = k;
    if (most == 0) {
      const float d = (other.items[k].centroid - s.centroid).squaredNorm();
      if (d < nearest) nearest = d, best = k;
    }
  }
  return best;
}

}  // namespace

std::vector<MapEdge> sequenceBridges(const std::vector<perception::Segments>& segments,
                                     const std::vector<MapEdge>& edges) {
  const int images = static_cast<int>(segments.size());
  const std::vector<int> first = firstNodeIds(segments);
  DisjointSets sets(first.back());
  for (const MapEdge& e : edges) sets.join(e.a, e.b);
  std::vector<MapEdge> bridges;
  std::vector<int> roots;
  for (int i = 0; i + 1 < images; ++i) {
    const perception::Segments &here = segments[i], &next = segments[i + 1];
    if (here.empty() || next.empty()) continue;
    roots.clear();
    for (int n = first[i]; n < first[i + 1]; ++n) roots.push_back(sets.find(n));
    bool joined = false;
    for (int n = first[i + 1]; n < first[i + 2] && !joined; ++n)
      joined = std::find(roots.begin(), roots.end(), sets.find(n)) != roots.end();
    if (joined) continue;
    const auto bridge = [&](int a, int b) {
      bridges.push_back({a, b, EdgeKind::kSequence});
      sets.join(a, b);
    };
    for (int s = 0; s < static_cast<int>(here.size()); ++s)
      bridge(first[i] + s, first[i + 1] + bestPartner(here.items[s], next));
    for (int s = 0; s < static_cast<int>(next.size()); ++s)
      bridge(first[i] + bestPartner(next.items[s], here), first[i + 1] + s);
  }
  return bridges;
}

}  // namespace tango::topomap
