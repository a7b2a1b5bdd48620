#include "nav/gt_goal_sources.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "topomap/gt_topological.hpp"

namespace tango::nav {

cv::Mat visibleInstancePixels(const cv::Mat& instances, std::uint32_t id, const topomap::GoalMask& mask) {
  if (id == 0 || instances.empty()) return {};
  const bool visible = std::any_of(mask.segments.begin(), mask.segments.end(),
                                   [&](const topomap::SegmentCost& s) { return s.instance_id == id; });
  if (!visible) return {};  // the common case costs no image pass
  return instances == static_cast<int>(id);
}

namespace {

void requireInstances(const GoalFrame& frame, const char* what) {
  require(!frame.obs.instances.empty(), "{}: the frame has no instance ids (simulator frames only)", what);
}

class GtMetricSource final : public GoalSource {
 public:
  GtMetricSource(const topomap::GtMetricConfig& config, GeodesicOracle& oracle, std::vector<std::uint32_t> excluded,
                 std::uint32_t goal_id)
      : config_(config), oracle_(&oracle), excluded_(std::move(excluded)), goal_id_(goal_id) {
    config_.validate();
  }
  bool needsSegments() const override { return false; }
  bool pairsSteer() const override { return false; }
  void reset(std::optional<int>) override {}

  GoalStep step(const GoalFrame& frame) override {
    requireInstances(frame, "gt-metric");
    require(frame.pose.has_value(), "gt-metric: the frame has no agent pose (simulator frames only)");
    require(!frame.obs.depth.empty(), "gt-metric: the frame has no depth");
    const topomap::GtMetricView view{frame.obs.instances,
                                     frame.obs.depth,
                                     frame.intrinsics,
                                     worldFromCamera(*frame.pose, frame.camera_height_m),
                                     frame.pose->position,
                                     excluded_};
    GoalStep out;
    out.mask = topomap::gtMetricGoalMask(
        view, [this](const Vec3d& p) { return oracle_->snap(p); },
        [this](const Vec3d& p) { return oracle_->geodesicToGoal(p); }, config_);
    out.goal_pixels = visibleInstancePixels(frame.obs.instances, goal_id_, out.mask);
    out.at_goal_image = !out.goal_pixels.empty();
    return out;
  }

 private:
  topomap::GtMetricConfig config_;
  GeodesicOracle* oracle_;
  std::vector<std::uint32_t> excluded_;
  std::uint32_t goal_id_;
};

class GtTopologicalSource final : public GoalSource {
 public:
  GtTopologicalSource(const topomap::ObjectGraph& graph, std::uint32_t goal_id, const std::vector<std::uint32_t>& bad)
      : goal_(graph, goal_id, bad), goal_id_(goal_id) {}
  bool needsSegments() const override { return false; }
  bool pairsSteer() const override { return false; }
  void reset(std::optional<int>) override {}

  GoalStep step(const GoalFrame& frame) override {
    requireInstances(frame, "gt-topological");
    GoalStep out;
    out.mask = goal_.goalMask(frame.obs.instances);
    float best = topomap::kUnknownCost;
    for (const auto& s : out.mask.segments) best = std::min(best, s.cost);
    if (best < topomap::kUnknownCost) out.path_length = static_cast<int>(best);
    // Association by id: "localised" whenever a map object is in view.
    out.status = out.path_length ? LocalizationStatus::kLocalized : LocalizationStatus::kLost;
    out.goal_pixels = visibleInstancePixels(frame.obs.instances, goal_id_, out.mask);
    out.at_goal_image = !out.goal_pixels.empty();
    return out;
  }

 private:
  topomap::GtTopologicalGoal goal_;
  std::uint32_t goal_id_;
};

}  // namespace

std::unique_ptr<GoalSource> makeGtMetricSource(const topomap::GtMetricConfig& config, GeodesicOracle& oracle,
                                               std::vector<std::uint32_t> excluded_ids,
                                               std::uint32_t goal_instance_id) {
  return std::make_unique<GtMetricSource>(config, oracle, std::move(excluded_ids), goal_instance_id);
}

std::unique_ptr<GoalSource> makeGtTopologicalSource(const topomap::ObjectGraph& graph, std::uint32_t goal_instance_id,
                                                    const std::vector<std::uint32_t>& bad_goal_ids) {
  return std::make_unique<GtTopologicalSource>(graph, goal_instance_id, bad_goal_ids);
}

}  // namespace tango::nav
