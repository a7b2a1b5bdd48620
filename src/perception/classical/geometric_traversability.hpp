#pragma once
// Geometric traversability: a pixel is floor if its 3-D point (from metric depth) lies
// within a tolerance of the ground plane, known from the camera's height above the floor
// and its pitch, optionally refined by a RANSAC plane fit around that prior. Given
// segments, each segment is floor or not as a whole, by majority of its pixels with
// depth. No learned weights. Uses square-pixel intrinsics from the hfov even when
// camera.reference_intrinsics is set: depth is physical, the fy quirk is a reference BEV detail.
#include <memory>
#include <optional>

#include "core/camera.hpp"
#include "perception/classical/classical_config.hpp"
#include "perception/traversability.hpp"

namespace tango::perception {

// Camera-frame plane {P : normal · P = offset_m}, normal a unit vector pointing down (to the floor).
struct GroundPlane {
  Vec3d normal{0.0, 1.0, 0.0};
  double offset_m = 0.0;  // camera height above the plane along the normal
};

// The floor seen by a camera `height_m` above it, pitched down by `pitch_deg`.
GroundPlane priorGroundPlane(double height_m, double pitch_deg);

// CV_8UC1, 1 where depth (CV_32FC1 metres, 0 = unknown) puts the pixel within `tolerance_m`
// of the plane and no farther than `max_range_m`.
cv::Mat floorMask(const cv::Mat& depth, const Intrinsics& intrinsics, const GroundPlane& plane, double tolerance_m,
                  double max_range_m);

// RANSAC plane through pixels near the prior (fitted by least squares on its inliers);
// nullopt when too few points or the best plane tilts / shifts beyond the config's limits.
std::optional<GroundPlane> refineGroundPlane(const cv::Mat& depth, const Intrinsics& intrinsics,
                                             const GroundPlane& prior, const GeometricTraversabilityConfig& config);

// Sets each segment's pixels (smallest covering segment, as Segments::labelImage) to 1 if more
// than `majority` of its pixels with depth > 0 are 1 in `mask`, else to 0; other pixels keep `mask`.
// Segments whose floor fraction is within `mixed_band` of `majority` (they straddle the floor
// edge) keep `mask` as well.
cv::Mat segmentMajority(const cv::Mat& mask, const cv::Mat& depth, const Segments& segments, double majority,
                        double mixed_band = 0.0);

// The whole back-end as a function. tango::Error on an empty or non-CV_32FC1 depth, NaN /
// infinite / negative depth, or a depth size other than camera.width × camera.height.
cv::Mat geometricTraversable(const cv::Mat& depth, const Segments& segments, const CameraConfig& camera,
                             const GeometricTraversabilityConfig& config);
// The same with the camera's own intrinsics (a calibrated robot camera) mounted
// `camera_height_m` above the floor; the depth must be intrinsics.width × height.
cv::Mat geometricTraversable(const cv::Mat& depth, const Segments& segments, const Intrinsics& intrinsics,
                             double camera_height_m, const GeometricTraversabilityConfig& config);

// Validates both configs (tango::Error). traversable() also requires rgb and depth of one size.
// `intrinsics`, when given, replace the camera's square-pixel ones (same image size).
std::unique_ptr<Traversability> makeGeometricTraversability(const GeometricTraversabilityConfig& config,
                                                            const CameraConfig& camera,
                                                            const std::optional<Intrinsics>& intrinsics = std::nullopt);

}  // namespace tango::perception
