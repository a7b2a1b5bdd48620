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
  std::vector<int> label(static_cast<std::size_t>(rows) * cols, -1);
  std::vector<int> stack;
  std::vector<SegmentCost> out;
  for (int p0 = 0; p0 < rows * cols; ++p0) {
    if (label[p0] >= 0) continue;
    const float value = goal_mask.at<float>(p0 / cols, p0 % cols);
    require(std::isfinite(value), "goal mask at (row {}, col {}) = {}: expected a finite cost", p0 / cols, p0 % cols,
            value);
    const int id = static_cast<int>(out.size());
    double sum_r = 0, sum_c = 0;
    long long n = 0;
    stack.assign(1, p0);
    label[p0] = id;
    while (!stack.empty()) {
      const int p = stack.back();
      stack.pop_back();
      const int r = p / cols, c = p % cols;
      sum_r += r;
      sum_c += c;
      ++n;
      const int nr[4] = {r - 1, r + 1, r, r}, nc[4] = {c, c, c - 1, c + 1};
      for (int k = 0; k < 4; ++k) {
        if (nr[k] < 0 || nr[k] >= rows || nc[k] < 0 || nc[k] >= cols) continue;
        const int q = nr[k] * cols + nc[k];
        if (label[q] < 0 && goal_mask.at<float>(nr[k], nc[k]) == value) {
          label[q] = id;
          stack.push_back(q);
        }
      }
    }
    out.push_back({value, sum_c / n, sum_r / n});
  }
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
