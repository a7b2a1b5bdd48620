#pragma once
// Dijkstra on the 8-connected BEV cost grid (docs/reference.md §11.5). Every cell is a node, so any
// two in-grid cells are connected and a path always exists. A GridPlanner keeps its
// scratch (distances, heap, path) between calls: repeated plans on grids of the same
// size allocate nothing.
#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <vector>

#include "control/bev.hpp"

namespace tango::control {

enum class EdgeCostRule {
  // Moving into cell b costs cost[b] + step length (1 or sqrt 2): the path minimises the
  // summed cost of the cells it enters.
  kEnteredCell,
  // The reference's networkx graph: an edge's weight is cost[the endpoint with the smaller
  // row-major index] + step length (how its repeated add_edge calls resolve; symmetric).
  kReferenceLowerIndex,
};

class GridPlanner {
 public:
  // Shortest path from `start` to `goal` (inclusive) on `cost` (CV_32FC1, finite, >= 0).
  // Ties resolve as networkx's dijkstra_path: heap ordered by (distance, push counter), a
  // distance updated only when strictly smaller, neighbours of (col x, row y) scanned in
  // the order (x-1,y-1), (x,y-1), (x+1,y-1), (x-1,y), (x,y+1), (x+1,y), (x+1,y+1), (x-1,y+1).
  // The returned reference stays valid until the next call. tango::Error if the grid is
  // empty, of another type, holds a negative or non-finite cost, or a cell is outside it.
  const std::vector<BevCell>& plan(const cv::Mat& cost, BevCell start, BevCell goal, EdgeCostRule rule);

  double pathCost() const { return path_cost_; }   // summed edge weights of the last path
  int expansions() const { return expansions_; }   // cells settled by the last call

 private:
  // An indexed binary heap keyed by (dist_, counter_) with decrease-key: it pops in the
  // same order as networkx's lazy heap (its live entries are exactly these keys).
  bool before(std::int32_t a, std::int32_t b) const {
    return dist_[a] < dist_[b] || (dist_[a] == dist_[b] && counter_[a] < counter_[b]);
  }
  void siftUp(std::int32_t node);
  std::int32_t popMin();

  // Per cell of the grid padded by one cell on each side (border cells have distance
  // -inf, so no relaxation ever enters them: no bounds checks in the inner loop).
  std::vector<double> dist_;
  std::vector<std::uint32_t> counter_;
  std::vector<std::int32_t> pred_;
  std::vector<std::int32_t> heap_pos_;  // -1: not queued
  std::vector<float> cost_;             // padded copy of the cost grid
  std::vector<std::int32_t> heap_;
  std::vector<BevCell> path_;
  double path_cost_ = 0.0;
  int expansions_ = 0;
};

}  // namespace tango::control
