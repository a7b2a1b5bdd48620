#pragma once
// `gt-metric` goal source (docs/reference.md §10.1): every visible instance costs the simulator
// geodesic distance from its navigable surroundings to the goal position. The maths is
// a free function on callbacks (snap a point to the navmesh, geodesic to the goal), so
// it needs no simulator; eval/navmesh_oracle.hpp binds them to a navmesh.
#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/camera.hpp"
#include "core/config_key.hpp"
#include "topomap/goal_mask.hpp"

namespace tango::topomap {

struct GtMetricConfig {
  int samples_per_instance = 20;     // pixels sampled per instance (docs/reference.md §10.1 step 1)
  double min_area_fraction = 0.001;  // instances of <= ceil(fraction·H·W) px cost 99
  // A sample is kept when its snapped point is closer to the agent than the surface
  // point (docs/reference.md §10.1 step 5) up to this slack, so points already on the navmesh (the
  // floor, snapped onto themselves) pass; the reference's strict test rejects them.
  double closer_tolerance_m = 1e-3;
  // Categories that are never goals: their instances cost 99 (the caller turns them into
  // GtMetricView::excluded_ids). The reference sets ceilings to 99 only in gt-topological
  // (docs/reference.md §10.2) and lets floors be goals; see docs/results.md for why floors are
  // excluded by default here.
  std::vector<std::string> excluded_categories{"ceiling", "ceiling lower"};
  void validate(const ConfigKey& key = {}) const;
  template <class V>
  void visit(V&& v) {
    v("samples_per_instance", samples_per_instance, "pixels sampled per instance");
    v("min_area_fraction", min_area_fraction, "smallest instance costed, fraction of the image");
    v("closer_tolerance_m", closer_tolerance_m, "slack of the 'snapped point closer' test, metres");
    v("excluded_categories", excluded_categories, "categories that are never goals (cost 99)");
  }
};

// The current view and where it was taken.
struct GtMetricView {
  cv::Mat instances;                    // CV_32SC1 instance ids (0 = none)
  cv::Mat depth;                        // CV_32FC1 planar depth, metres (0 = no hit)
  Intrinsics intrinsics;                // of the camera that took them
  Eigen::Isometry3d world_from_camera;  // camera pose (worldFromCamera(pose, height_m))
  Vec3d agent_position;                 // agent base, world
  std::vector<std::uint32_t> excluded_ids;  // instances that cost 99 (GtMetricConfig::excluded_categories)
};

using SnapFn = std::function<std::optional<Vec3d>(const Vec3d&)>;  // nearest navigable point
using GeodesicToGoalFn = std::function<double(const Vec3d&)>;      // metres, +inf if unreachable

struct InstanceCost {
  std::uint32_t id = 0;
  int area = 0;          // pixels in the view
  int kept_samples = 0;  // samples that passed the closer test
  float cost = kUnknownCost;
};

// Cost of every instance id in the view (ascending id, 0 included), docs/reference.md §10.1 steps
// 1-7. Samples without valid depth are skipped (the reference unprojects them to the
// camera centre). The world point uses the camera pose given (the reference uses the
// agent base without the camera height, docs/reference.md §18.19: pass worldFromCamera(pose, 0) to
// reproduce it). tango::Error on bad sizes or types.
std::vector<InstanceCost> gtMetricInstanceCosts(const GtMetricView& view, const SnapFn& snap,
                                                const GeodesicToGoalFn& geodesic, const GtMetricConfig& config = {});

// The goal mask: every pixel painted with its instance's cost; one SegmentCost per
// visible instance other than 0.
GoalMask gtMetricGoalMask(const GtMetricView& view, const SnapFn& snap, const GeodesicToGoalFn& geodesic,
                          const GtMetricConfig& config = {});

}  // namespace tango::topomap
