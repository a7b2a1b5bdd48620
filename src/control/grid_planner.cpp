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

  dist_.assign(n, std::numeric_limits<double>::infinity());
  pred_.assign(n, -1);
  settled_.assign(n, 0);
  heap_.clear();
  if (heap_.capacity() < static_cast<std::size_t>(8 * n + 1)) heap_.reserve(8 * n + 1);
  path_.clear();
  if (path_.capacity() < static_cast<std::size_t>(n)) path_.reserve(n);

  static constexpr int kDx[8] = {-1, 0, 1, -1, 0, 1, 1, -1};
  static constexpr int kDy[8] = {-1, -1, -1, 0, 1, 0, 1, 1};
  const double diagonal = std::sqrt(2.0);
  // Min-heap on (distance, counter): std heap algorithms keep the "largest" on top.
  auto later = [](const HeapEntry& a, const HeapEntry& b) {
    return a.dist > b.dist || (a.dist == b.dist && a.counter > b.counter);
  };
  const int s = start.row * cols + start.col, g = goal.row * cols + goal.col;
  std::uint32_t counter = 0;
  dist_[s] = 0.0;
  heap_.push_back({0.0, counter++, s});
  expansions_ = 0;
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), later);
    const HeapEntry top = heap_.back();
    heap_.pop_back();
    const int v = top.node;
    if (settled_[v]) continue;
    settled_[v] = 1;
    ++expansions_;
    if (v == g) break;
    const int vx = v % cols, vy = v / cols;
    for (int k = 0; k < 8; ++k) {
      const int ux = vx + kDx[k], uy = vy + kDy[k];
      if (ux < 0 || ux >= cols || uy < 0 || uy >= rows) continue;
      const int u = uy * cols + ux;
      if (settled_[u]) continue;
      const double step = (kDx[k] != 0 && kDy[k] != 0) ? diagonal : 1.0;
      const int charged = rule == EdgeCostRule::kEnteredCell ? u : std::min(u, v);
      const double weight = static_cast<double>(w[charged]) + step;
      const double d = top.dist + weight;
      if (d < dist_[u]) {
        dist_[u] = d;
        pred_[u] = v;
        heap_.push_back({d, counter++, u});
        std::push_heap(heap_.begin(), heap_.end(), later);
      }
    }
  }
  path_cost_ = dist_[g];
  for (int v = g; v != -1; v = pred_[v]) path_.push_back({v / cols, v % cols});
  std::reverse(path_.begin(), path_.end());
  return path_;
}

}  // namespace tango::control
