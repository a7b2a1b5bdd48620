#pragma once
// Per-episode outcome and the navigation metrics of the paper and of habitat:
// success within a geodesic radius, SPL (Anderson et al. 2018, the correct formula —
// the reference's evaluation script inverts it, docs/reference.md §15.2) and path length.
#include <span>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "topomap/index_filter.hpp"

namespace tango::eval {

// Why an episode ended. An expected outcome, counted by the report.
enum class Outcome { kSuccess, kExceededSteps, kError };
const char* outcomeName(Outcome outcome);
Outcome outcomeFromName(const std::string& name);  // tango::Error on unknown names

// Sum of the xz displacements between consecutive positions (metres); height changes on
// the navmesh are not travel.
double pathLength(const std::vector<Vec3d>& positions);

// Success weighted by path length: success · shortest / max(shortest, travelled).
// 0 for failures; tango::Error on negative or non-finite lengths.
double spl(bool success, double shortest_m, double travelled_m);

// Localisation is correct within this many teach images of the true one (no-gt runs and
// `tango perception check`).
inline constexpr int kLocalizationToleranceImages = topomap::kEstimateToleranceImages;
// In nearestTeachPose, one radian of heading difference weighs as much as this many metres.
inline constexpr double kTeachPoseYawWeightMPerRad = 0.5;

// The index of the teach pose among teach[0..last] nearest `pose`: planar (xz) distance plus
// kTeachPoseYawWeightMPerRad per radian of heading difference, the lowest index on ties.
// Teach runs turn in place, so several poses share a position and only the heading tells
// them apart; a robot off the teach path gets the pose whose view is most like its own.
// tango::Error if teach is empty or last is outside it.
int nearestTeachPose(std::span<const Pose> teach, const Pose& pose, int last);

// Soft SPL-like progress: 1 for success, else max(0, 1 - final / start) (docs/reference.md §15.2).
double progress(bool success, double start_geodesic_m, double final_geodesic_m);

}  // namespace tango::eval
