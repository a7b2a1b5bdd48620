#pragma once
// Nearest-surface lookup between two triangulations of the same surfaces, e.g. a scan's
// render mesh and its semantic mesh: for query points, the instance of the nearest
// triangle of a labelled scene, through a uniform grid over its triangles.
#include <cstdint>
#include <vector>

#include "core/geometry.hpp"
#include "sim/scene.hpp"

namespace tango::sim {

// Per point: Scene::triangle_instance of the `labelled` triangle nearest to it (exact
// point-to-triangle distance) when that distance is at most max_distance_m, else `none`.
// Equal distances go to the lower triangle index, so the result does not depend on the
// thread count (the queries run in parallel). tango::Error unless max_distance_m > 0 and
// finite and every point is finite.
std::vector<std::uint32_t> nearestSurfaceInstances(const Scene& labelled, const std::vector<Vec3f>& points,
                                                   double max_distance_m, std::uint32_t none);

// Squared distance from p to the triangle (a, b, c) (degenerate triangles: to their edges).
float pointTriangleDistance2(const Vec3f& p, const Vec3f& a, const Vec3f& b, const Vec3f& c);

}  // namespace tango::sim
