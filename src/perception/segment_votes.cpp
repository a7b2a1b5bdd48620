#include <algorithm>
#include <cmath>

#include "perception/segment_matcher.hpp"

namespace tango::perception {
namespace {

// Indices of the segments containing pixel (x, y).
void segmentsAt(const Segments& segs, const Vec2f& p, std::vector<int>& out) {
  out.clear();
  const int col = static_cast<int>(p.x()), row = static_cast<int>(p.y());
  for (std::size_t i = 0; i < segs.items.size(); ++i)
    if (segs.items[i].contains(row, col)) out.push_back(static_cast<int>(i));
}

}  // namespace

std::vector<SegmentMatch> voteSegmentMatches(const std::vector<PixelMatch>& pixel_matches, const Segments& source,
                                             const Segments& target, bool match_area, double min_area_ratio) {
  const std::size_t ns = source.size(), nt = target.size();
  std::vector<int> votes(ns * nt, 0);
  std::vector<int> in_source, in_target;
  for (const auto& m : pixel_matches) {
    segmentsAt(source, m.source, in_source);
    if (in_source.empty()) continue;
    segmentsAt(target, m.target, in_target);
    for (int i : in_source)
      for (int j : in_target) ++votes[i * nt + j];
  }
  std::vector<SegmentMatch> out;
  for (std::size_t i = 0; i < ns; ++i) {
    double best = -1.0;
    int best_j = -1;
    for (std::size_t j = 0; j < nt; ++j) {
      const int v = votes[i * nt + j];
      double score = v;
      if (match_area) {
        const double ai = source.items[i].area, aj = target.items[j].area;
        score *= std::min(ai / aj, aj / ai);
      }
      if (score > best) {
        best = score;
        best_j = static_cast<int>(j);
      }
    }
    if (best_j < 0) continue;
    const int v = votes[i * nt + best_j];
    bool any = false;
    for (std::size_t j = 0; j < nt; ++j) any |= votes[i * nt + j] != 0;
    if (!any) continue;
    if (match_area) {
      const double ai = source.items[i].area, aj = target.items[best_j].area;
      if (!(std::min(ai / aj, aj / ai) > min_area_ratio)) continue;
    }
    out.push_back({static_cast<int>(i), best_j, best, v});
  }
  return out;
}

}  // namespace tango::perception
