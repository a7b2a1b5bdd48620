#include "control/grid_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace tango::control {

const std::vector<BevCell>& GridPlanner::plan(const cv::Mat& cost, BevCell start, BevCell goal, EdgeCostRule rule) {
  require(!cost.empty() && cost.type() == CV_32FC1 && cost.isContinuous(),
          "GridPlanner: expected a non-empty continuous CV_32FC1 cost grid");
  const int rows = cost.rows, cols = cost.cols, n = rows * cols;
  auto inside = [&](BevCell c) { return c.row >= 0 && c.row < rows && c.col >= 0 && c.col < cols; };
  require(inside(start), "GridPlanner: start cell (row {}, col {}) outside the {}x{} grid", start.row, start.col, rows,
          cols);
  require(inside(goal), "GridPlanner: goal cell (row {}, col {}) outside the {}x{} grid", goal.row, goal.col, rows,
          cols);
  const float* w = cost.ptr<float>();
  for (int i = 0; i < n; ++i)
    require(w[i] >= 0.f && w[i] <= std::numeric_limits<float>::max(),
            "GridPlanner: cost at (row {}, col {}) = {}: expected finite and >= 0", i / cols, i % cols, w[i]);

  const int pc = cols + 2, pn = (rows + 2) * pc;  // padded grid
  dist_.assign(pn, -std::numeric_limits<double>::infinity());
  cost_.assign(pn, 0.f);
  for (int r = 0; r < rows; ++r) {
    std::fill_n(dist_.begin() + (r + 1) * pc + 1, cols, std::numeric_limits<double>::infinity());
    std::copy_n(w + r * cols, cols, cost_.begin() + (r + 1) * pc + 1);
  }
  counter_.assign(pn, 0);
  pred_.assign(pn, -1);
  heap_pos_.assign(pn, -1);
  heap_.clear();
  if (heap_.capacity() < static_cast<std::size_t>(n)) heap_.reserve(n);
  path_.clear();
  if (path_.capacity() < static_cast<std::size_t>(n)) path_.reserve(n);

  // Neighbour scan order of networkx's adjacency (docs/reference.md §11.5) as padded-index offsets.
  const int offset[8] = {-pc - 1, -pc, -pc + 1, -1, pc, 1, pc + 1, pc - 1};
  const double diagonal = std::sqrt(2.0);
  const double step[8] = {diagonal, 1.0, diagonal, 1.0, 1.0, 1.0, diagonal, diagonal};
  const bool entered = rule == EdgeCostRule::kEnteredCell;
  const int s = (start.row + 1) * pc + start.col + 1, g = (goal.row + 1) * pc + goal.col + 1;
  std::uint32_t counter = 0;
  dist_[s] = 0.0;
  counter_[s] = counter++;
  heap_pos_[s] = 0;
  heap_.push_back(s);
  expansions_ = 0;
  while (!heap_.empty()) {
    const int v = popMin();
    ++expansions_;
    if (v == g) break;
    const double dv = dist_[v];
    for (int k = 0; k < 8; ++k) {
      const int u = v + offset[k];
      // Settled cells and the border never improve (costs >= 0; the border is at -inf),
      // as networkx skips settled nodes. Padded order is row-major order, so min(u, v)
      // is the lower-index endpoint of the reference's graph.
      const double weight = static_cast<double>(cost_[entered ? u : std::min(u, v)]) + step[k];
      const double d = dv + weight;
      if (d < dist_[u]) {
        dist_[u] = d;
        counter_[u] = counter++;
        pred_[u] = v;
        if (heap_pos_[u] < 0) {
          heap_pos_[u] = static_cast<std::int32_t>(heap_.size());
          heap_.push_back(u);
        }
        siftUp(u);
      }
    }
  }
  path_cost_ = dist_[g];
  for (int v = g; v != -1; v = pred_[v]) path_.push_back({v / pc - 1, v % pc - 1});
  std::reverse(path_.begin(), path_.end());
  return path_;
}

void GridPlanner::siftUp(std::int32_t node) {
  std::int32_t i = heap_pos_[node];
  while (i > 0) {
    const std::int32_t parent = (i - 1) / 2;
    const std::int32_t p = heap_[parent];
    if (!before(node, p)) break;
    heap_[i] = p;
    heap_pos_[p] = i;
    i = parent;
  }
  heap_[i] = node;
  heap_pos_[node] = i;
}

std::int32_t GridPlanner::popMin() {
  const std::int32_t top = heap_[0];
  heap_pos_[top] = -1;
  const std::int32_t last = heap_.back();
  heap_.pop_back();
  const std::int32_t size = static_cast<std::int32_t>(heap_.size());
  if (size > 0) {
    std::int32_t i = 0;
    while (true) {
      std::int32_t child = 2 * i + 1;
      if (child >= size) break;
      if (child + 1 < size && before(heap_[child + 1], heap_[child])) ++child;
      if (!before(heap_[child], last)) break;
      heap_[i] = heap_[child];
      heap_pos_[heap_[i]] = i;
      i = child;
    }
    heap_[i] = last;
    heap_pos_[last] = i;
  }
  return top;
}

}  // namespace tango::control
