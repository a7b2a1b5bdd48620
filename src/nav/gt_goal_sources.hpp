#pragma once
// The ground-truth goal sources (simulator knowledge): gt-metric (geodesic distance of
// every visible instance, docs/reference.md §10.1) and gt-topological (the map built from instance ids,
// the view associated by id, docs/reference.md §10.2). Both read NavFrame::instances; gt-metric also
// NavFrame::pose and a GeodesicOracle.
#include <cstdint>
#include <memory>
#include <vector>

#include "nav/goal_source.hpp"
#include "topomap/gt_metric.hpp"

namespace tango::nav {

// `goal_instance_id` (0 = unknown) only decides `at_goal_image` / `goal_pixels` (arrival);
// the costs come from the oracle. `excluded_ids` cost 99 (GtMetricConfig::excluded_categories).
std::unique_ptr<GoalSource> makeGtMetricSource(const topomap::GtMetricConfig& config, GeodesicOracle& oracle,
                                               std::vector<std::uint32_t> excluded_ids,
                                               std::uint32_t goal_instance_id);

// The goal is the last map node showing `goal_instance_id`; `bad_goal_ids` (ceilings)
// cost 99. tango::Error if no node shows it. Keeps a reference to `graph`.
std::unique_ptr<GoalSource> makeGtTopologicalSource(const topomap::ObjectGraph& graph, std::uint32_t goal_instance_id,
                                                    const std::vector<std::uint32_t>& bad_goal_ids);

// CV_8UC1 mask of `id` in `instances` when `mask` lists it as visible, else empty.
cv::Mat visibleInstancePixels(const cv::Mat& instances, std::uint32_t id, const topomap::GoalMask& mask);

}  // namespace tango::nav
