#include "topomap/gt_metric.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/error.hpp"

namespace tango::topomap {

void GtMetricConfig::validate(const ConfigKey& key) const {
  require(samples_per_instance >= 1 && samples_per_instance <= 10000, "{} = {}: expected 1..10000",
          key("samples_per_instance"), samples_per_instance);
  require(std::isfinite(min_area_fraction) && min_area_fraction >= 0 && min_area_fraction < 1,
          "{} = {}: expected a fraction in [0, 1)", key("min_area_fraction"), min_area_fraction);
  require(std::isfinite(closer_tolerance_m) && closer_tolerance_m >= 0, "{} = {}: expected >= 0",
          key("closer_tolerance_m"), closer_tolerance_m);
}

namespace {

struct Sampling {
  int area = 0;
  std::vector<int> ranks;   // wanted ranks among the instance's pixels (row-major)
  std::vector<int> pixels;  // their pixel indices r·W + c, filled in the second pass
  std::size_t next = 0;
  int seen = 0;
};

}  // namespace

std::vector<InstanceCost> gtMetricInstanceCosts(const GtMetricView& view, const SnapFn& snap,
                                                const GeodesicToGoalFn& geodesic, const GtMetricConfig& config) {
  config.validate();
  require(!view.instances.empty() && view.instances.type() == CV_32SC1, "gt-metric: expected CV_32SC1 instance ids");
  require(view.depth.type() == CV_32FC1 && view.depth.size() == view.instances.size(),
          "gt-metric: depth must be CV_32FC1 of the instance image's size");
  require(view.intrinsics.width == view.instances.cols && view.intrinsics.height == view.instances.rows,
          "gt-metric: intrinsics are for {}x{}, images are {}x{}", view.intrinsics.width, view.intrinsics.height,
          view.instances.cols, view.instances.rows);
  require(snap && geodesic, "gt-metric: snap and geodesic callbacks are required");
  const int rows = view.instances.rows, cols = view.instances.cols;
  std::map<std::int32_t, Sampling> inst;
  for (int r = 0; r < rows; ++r) {
    const auto* row = view.instances.ptr<std::int32_t>(r);
    for (int c = 0; c < cols; ++c) ++inst[row[c]].area;
  }
  // docs/reference.md §10.1 step 1: ranks floor(linspace(0, n-1, k)), duplicates allowed.
  const int k = config.samples_per_instance;
  for (auto& [id, s] : inst)
    for (int i = 0; i < k; ++i)
      s.ranks.push_back(k == 1 ? 0 : static_cast<int>(std::floor(static_cast<double>(i) * (s.area - 1) / (k - 1))));
  for (int r = 0; r < rows; ++r) {
    const auto* row = view.instances.ptr<std::int32_t>(r);
    for (int c = 0; c < cols; ++c) {
      Sampling& s = inst[row[c]];
      while (s.next < s.ranks.size() && s.ranks[s.next] == s.seen) s.pixels.push_back(r * cols + c), ++s.next;
      ++s.seen;
    }
  }
  const int min_area = static_cast<int>(std::ceil(config.min_area_fraction * rows * cols));
  std::vector<InstanceCost> out;
  for (const auto& [id, s] : inst) {
    InstanceCost ic{static_cast<std::uint32_t>(std::max(id, 0)), s.area, 0, kUnknownCost};
    const bool excluded = std::find(view.excluded_ids.begin(), view.excluded_ids.end(),
                                    static_cast<std::uint32_t>(std::max(id, 0))) != view.excluded_ids.end();
    if (id <= 0 || s.area <= min_area || excluded) {  // step 7
      out.push_back(ic);
      continue;
    }
    double best = std::numeric_limits<double>::infinity();
    for (int p : s.pixels) {
      const int r = p / cols, c = p % cols;
      const float d = view.depth.at<float>(r, c);
      if (!(std::isfinite(d) && d > 0.f)) continue;
      const Vec3d p_w = view.world_from_camera * view.intrinsics.unproject(c, r, d);
      const std::optional<Vec3d> q_w = snap(p_w);
      if (!q_w || !q_w->allFinite()) continue;
      // Step 5: the navigable point must be closer to the agent than the surface point.
      if (!((view.agent_position - *q_w).norm() < (view.agent_position - p_w).norm() + config.closer_tolerance_m))
        continue;
      ++ic.kept_samples;
      const double g = geodesic(*q_w);
      if (std::isfinite(g) && g >= 0) best = std::min(best, g);
    }
    if (std::isfinite(best)) ic.cost = static_cast<float>(best);
    out.push_back(ic);
  }
  return out;
}

GoalMask gtMetricGoalMask(const GtMetricView& view, const SnapFn& snap, const GeodesicToGoalFn& geodesic,
                          const GtMetricConfig& config) {
  const std::vector<InstanceCost> costs = gtMetricInstanceCosts(view, snap, geodesic, config);
  std::map<std::int32_t, float> cost_of;
  for (const auto& ic : costs) cost_of[static_cast<std::int32_t>(ic.id)] = ic.cost;
  GoalMask out;
  out.costs.create(view.instances.size(), CV_32FC1);
  struct Acc {
    double sx = 0, sy = 0;
    int n = 0;
  };
  std::map<std::int32_t, Acc> acc;
  for (int r = 0; r < view.instances.rows; ++r) {
    const auto* in = view.instances.ptr<std::int32_t>(r);
    auto* o = out.costs.ptr<float>(r);
    std::int32_t run_id = 0;
    float run_cost = kUnknownCost;
    Acc* run_acc = nullptr;
    for (int c = 0; c < view.instances.cols; ++c) {
      if (c == 0 || in[c] != run_id) {  // one lookup per run of equal ids
        run_id = in[c];
        run_cost = run_id > 0 ? cost_of.at(run_id) : kUnknownCost;
        run_acc = run_id > 0 ? &acc[run_id] : nullptr;
      }
      o[c] = run_cost;
      if (run_acc) run_acc->sx += c, run_acc->sy += r, ++run_acc->n;
    }
  }
  for (const auto& [id, a] : acc)
    out.segments.push_back({-1, static_cast<std::uint32_t>(id), cost_of.at(id),
                            Vec2f(static_cast<float>(static_cast<int>(a.sx / a.n)),
                                  static_cast<float>(static_cast<int>(a.sy / a.n)))});
  return out;
}

}  // namespace tango::topomap
