#include "control/robohop_controller.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/error.hpp"

namespace tango::control {

namespace {

void requireGoalMask(const cv::Mat& goal_mask) {
  require(!goal_mask.empty() && goal_mask.type() == CV_32FC1,
          "goal mask: expected a non-empty CV_32FC1 image of path-length costs, got type {}", goal_mask.type());
}

}  // namespace

std::vector<SegmentCost> segmentsFromInstances(const cv::Mat& instances, const cv::Mat& goal_mask) {
  requireGoalMask(goal_mask);
  require(!instances.empty() && instances.type() == CV_32SC1, "instances: expected a non-empty CV_32SC1 image");
  require(instances.size() == goal_mask.size(), "instances are {}x{}, goal mask {}x{}: expected the same size",
          instances.cols, instances.rows, goal_mask.cols, goal_mask.rows);
  struct Acc {
    double sum_r = 0, sum_c = 0;
    long long n = 0;
    float first_cost = 0;
  };
  std::map<int, Acc> acc;
  for (int r = 0; r < instances.rows; ++r) {
    const int* ids = instances.ptr<int>(r);
    const float* g = goal_mask.ptr<float>(r);
    for (int c = 0; c < instances.cols; ++c) {
      Acc& a = acc[ids[c]];
      if (a.n == 0) a.first_cost = g[c];
      a.sum_r += r;
      a.sum_c += c;
      ++a.n;
    }
  }
  std::vector<SegmentCost> out;
  out.reserve(acc.size());
  for (const auto& [id, a] : acc) {
    require(std::isfinite(a.first_cost), "goal mask cost of instance {} = {}: expected finite", id, a.first_cost);
    out.push_back({a.first_cost, a.sum_c / a.n, a.sum_r / a.n});
  }
  return out;
}

std::vector<SegmentCost> segmentsFromGoalMask(const cv::Mat& goal_mask) {
  requireGoalMask(goal_mask);
  const int rows = goal_mask.rows, cols = goal_mask.cols;
  // Run-based labelling: runs of equal value per row, united with the equal-valued runs
  // of the previous row they touch (4-connectivity). The root of a region is its first
  // run in scan order, i.e. the one holding its first pixel in row-major order.
  struct Run {
    int row, c0, c1;  // inclusive columns
    float value;
    int parent;
  };
  std::vector<Run> runs;
  runs.reserve(static_cast<std::size_t>(rows) * 4);
  auto find = [&](int i) {
    while (runs[i].parent != i) {
      runs[i].parent = runs[runs[i].parent].parent;
      i = runs[i].parent;
    }
    return i;
  };
  int prev_begin = 0, prev_end = 0;
  for (int r = 0; r < rows; ++r) {
    const float* g = goal_mask.ptr<float>(r);
    const int begin = static_cast<int>(runs.size());
    for (int c = 0; c < cols;) {
      const float v = g[c];
      require(std::isfinite(v), "goal mask at (row {}, col {}) = {}: expected a finite cost", r, c, v);
      int e = c;
      while (e + 1 < cols && g[e + 1] == v) ++e;
      const int id = static_cast<int>(runs.size());
      runs.push_back({r, c, e, v, id});
      c = e + 1;
    }
    const int end = static_cast<int>(runs.size());
    for (int i = begin, j = prev_begin; i < end; ++i) {
      while (j < prev_end && runs[j].c1 < runs[i].c0) ++j;
      for (int k = j; k < prev_end && runs[k].c0 <= runs[i].c1; ++k) {
        if (runs[k].value != runs[i].value) continue;
        const int a = find(i), b = find(k);
        if (a != b) runs[std::max(a, b)].parent = std::min(a, b);
      }
    }
    prev_begin = begin;
    prev_end = end;
  }
  struct Acc {
    double sum_r = 0, sum_c = 0;
    long long n = 0;
  };
  std::vector<Acc> acc(runs.size());
  for (int i = 0; i < static_cast<int>(runs.size()); ++i) {
    const Run& run = runs[i];
    const long long len = run.c1 - run.c0 + 1;
    Acc& a = acc[find(i)];
    a.n += len;
    a.sum_r += static_cast<double>(run.row) * len;
    a.sum_c += 0.5 * static_cast<double>(run.c0 + run.c1) * len;
  }
  std::vector<SegmentCost> out;
  for (int i = 0; i < static_cast<int>(runs.size()); ++i)
    if (runs[i].parent == i) out.push_back({runs[i].value, acc[i].sum_c / acc[i].n, acc[i].sum_r / acc[i].n});
  return out;
}

Command roboHopCommand(const std::vector<SegmentCost>& segments, int image_width, const RoboHopConfig& config,
                       bool reference_compat, RoboHopDebug& debug) {
  require(image_width >= 2, "RoboHop: image width {}: expected >= 2", image_width);
  debug = RoboHopDebug{};
  debug.segments = segments;
  debug.weights.assign(segments.size(), 0.0);
  double lo = 0, hi = 0;
  for (const SegmentCost& s : segments) {
    require(std::isfinite(s.cost) && std::isfinite(s.x) && std::isfinite(s.y),
            "RoboHop segment cost {} centroid ({}, {}): expected finite values", s.cost, s.x, s.y);
    // A centroid is a mean pixel, so it lies in the image; one outside would steer
    // without bound (yaw grows with the offset).
    require(s.x >= 0 && s.x <= image_width - 1 && s.y >= 0, "RoboHop segment centroid ({}, {}): expected a pixel "
            "inside the image (0 <= x <= {}, y >= 0)", s.x, s.y, image_width - 1);
    if (s.cost >= config.outlier_cost) continue;
    lo = debug.inliers == 0 ? s.cost : std::min(lo, s.cost);
    hi = debug.inliers == 0 ? s.cost : std::max(hi, s.cost);
    ++debug.inliers;
  }
  if (debug.inliers <= 1) {
    debug.degenerate = true;
    return {config.degenerate_v_m, config.degenerate_yaw_rad};
  }
  const bool all_equal = lo == hi;
  double total = 0;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    if (segments[i].cost >= config.outlier_cost) continue;
    const double w = all_equal ? 1.0 : std::exp(config.tau * (1.0 - (segments[i].cost - lo) / (hi - lo)));
    debug.weights[i] = w;
    total += w;
  }
  if (!all_equal || !reference_compat)
    for (double& w : debug.weights) w /= total;
  const int half = image_width / 2;  // W // 2
  const double centre = reference_compat ? static_cast<double>(half) : (image_width - 1) / 2.0;
  const double norm = reference_compat ? static_cast<double>(half) : image_width / 2.0;
  double x_off = 0;
  for (std::size_t i = 0; i < segments.size(); ++i) x_off += debug.weights[i] * (segments[i].x - centre);
  debug.x_offset_px = x_off;
  return {config.v_m, config.gain * x_off / norm};
}

std::vector<SegmentCost> roboHopSegments(const ControlInput& input) {
  if (input.segments) return *input.segments;
  if (!input.instances.empty()) return segmentsFromInstances(input.instances, input.goal_mask);
  return segmentsFromGoalMask(input.goal_mask);
}

RoboHopController::RoboHopController(RoboHopConfig config, bool reference_compat)
    : config_(config), reference_compat_(reference_compat) {
  config_.validate();
}

ControlOutput RoboHopController::step(const ControlInput& input) const {
  requireGoalMask(input.goal_mask);
  ControlOutput out;
  out.acting = ActingController::kRoboHop;
  out.reason = StepReason::kRoboHopOnly;
  out.command = roboHopCommand(roboHopSegments(input), input.goal_mask.cols, config_, reference_compat_, out.robohop);
  return out;
}

}  // namespace tango::control
