#pragma once
// Denser versions of a scene, as scans are: every triangle split into n² congruent
// triangles (n per triangle from its longest edge). Positions, uvs and vertex colours are
// interpolated and procedural textures are functions of the world point, so the dense
// scene looks the same; benchmarks and tests use it to stand in for scan-sized meshes.
#include "sim/scene.hpp"

namespace tango::sim {

// Each triangle split n = ceil(longest edge / max_edge_m) times per edge (n² triangles).
// tango::Error unless max_edge_m is finite and > 0, or if the result would exceed 2^31
// triangles.
Scene subdivideScene(const Scene& scene, double max_edge_m);

// subdivideScene with the largest max_edge_m that gives at least `triangles` triangles
// (bisection; the result lands within a few percent above the target).
Scene subdivideToTriangles(const Scene& scene, std::size_t triangles);

}  // namespace tango::sim
