#pragma once
// Navigation mesh built with Recast from a Scene's triangles, queried with Detour
// (the library habitat-sim's PathFinder uses). Recast/Detour types stay in the .cpp.
// All const queries are safe to call concurrently from several threads.
//
// What Recast makes of a scene (as in habitat):
// - Every triangle is an obstacle; a triangle is also floor if it faces up, i.e. its
//   normal (v1-v0)×(v2-v0) is within agent_max_slope_deg of +y (counter-clockwise seen
//   from above). Ceilings must face down.
// - The walkable area shrinks by agent_radius_m plus about one cell (cell_size_m) from
//   every wall and floor edge; regions under region_min_size² cells are dropped.
// - Navmesh heights lie on top of the floor voxel: up to cell_height_m (0.2 m by
//   default) above the floor geometry. Snapped points, random points and tryStep results
//   carry that height.
// Queries project points onto the mesh as habitat's projectToPoly does: the nearest
// polygon within ±2 m in x and z and ±4 m in y.
#include <cstdint>
#include <memory>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <vector>

#include "core/config_key.hpp"
#include "core/geometry.hpp"
#include "sim/scene.hpp"

namespace tango::sim {

// habitat-sim's NavMeshSettings defaults.
struct NavMeshConfig {
  double agent_radius_m = 0.1;
  double agent_height_m = 1.5;
  double agent_max_climb_m = 0.2;
  double agent_max_slope_deg = 45.0;
  double cell_size_m = 0.05;
  double cell_height_m = 0.2;
  double region_min_size = 20.0;       // Recast region min area, in cells
  double region_merge_size = 20.0;     // in cells
  double edge_max_len_m = 12.0;
  double edge_max_error = 1.3;
  int verts_per_poly = 6;
  double detail_sample_dist = 6.0;     // in cells
  double detail_sample_max_error = 1.0;
  bool filter_low_hanging_obstacles = true;
  bool filter_ledge_spans = true;
  bool filter_walkable_low_height_spans = true;
  void validate(const ConfigKey& key = {}) const;
  template <class V>
  void visit(V&& v) {
    v("agent_radius_m", agent_radius_m, "agent radius, metres");
    v("agent_height_m", agent_height_m, "agent height, metres");
    v("agent_max_climb_m", agent_max_climb_m, "highest step the agent climbs, metres");
    v("agent_max_slope_deg", agent_max_slope_deg, "steepest walkable slope, degrees");
    v("cell_size_m", cell_size_m, "voxel edge in xz, metres");
    v("cell_height_m", cell_height_m, "voxel height, metres");
    v("region_min_size", region_min_size, "smallest region kept, cells");
    v("region_merge_size", region_merge_size, "regions smaller than this merge, cells");
    v("edge_max_len_m", edge_max_len_m, "longest polygon edge, metres");
    v("edge_max_error", edge_max_error, "contour simplification error, cells");
    v("verts_per_poly", verts_per_poly, "max vertices per polygon (3..6)");
    v("detail_sample_dist", detail_sample_dist, "detail mesh sample spacing, cells");
    v("detail_sample_max_error", detail_sample_max_error, "detail mesh max error, cells");
    v("filter_low_hanging_obstacles", filter_low_hanging_obstacles, "Recast filter");
    v("filter_ledge_spans", filter_ledge_spans, "Recast filter");
    v("filter_walkable_low_height_spans", filter_walkable_low_height_spans, "Recast filter");
  }
};

struct StepResult {
  Vec3d position;         // where the agent ends up (slid along boundaries)
  bool collided = false;  // moved less than intended: |end-start|² + 1e-5 < |target-start|² (docs/reference.md §3.3)
};

class NavMesh {
 public:
  // tango::Error if the config or scene is invalid, the grid would exceed 1e8 cells, or the
  // scene yields no navigable polygons.
  static NavMesh build(const Scene& scene, const NavMeshConfig& config = {});
  ~NavMesh();
  NavMesh(NavMesh&&) noexcept;
  NavMesh& operator=(NavMesh&&) noexcept;

  // Point within `max_vertical_m` above/below a navmesh polygon that contains it in xz
  // (within 1 cm, habitat's isNavigable).
  bool isNavigable(const Vec3d& p, double max_vertical_m = 0.5) const;
  // Nearest navmesh point (search box ±2 m in x/z, ±4 m in y); nullopt if none.
  std::optional<Vec3d> snap(const Vec3d& p) const;
  // Geodesic (shortest path) length between the snapped points; +inf if either point does
  // not snap, they lie on different islands, or Detour returns only a partial path.
  double geodesicDistance(const Vec3d& a, const Vec3d& b) const;
  // Straight-path corner points from a to b (empty if unreachable).
  std::vector<Vec3d> shortestPath(const Vec3d& a, const Vec3d& b) const;
  // Uniform (area-weighted over the xz-projected detail triangles) random navigable point;
  // the same seed gives the same point on every platform.
  Vec3d randomPoint(std::uint64_t seed) const;
  Vec3d randomPoint(std::uint64_t seed, int island) const;  // restricted to an island; Error if out of range
  // Connected region id (0..islandCount()-1, numbered at build) of the polygon p snaps to;
  // -1 if p does not snap.
  int island(const Vec3d& p) const;
  int islandCount() const;
  double islandArea(int island) const;  // m², xz-projected; Error if out of range
  double navigableArea() const;         // m², all islands
  // Moves from `from` towards `to` along the surface, sliding along boundaries
  // (Detour moveAlongSurface), as habitat's tryStep: the end point is put on the surface
  // height; if `from` or `to` does not snap, or they snap to different islands, the agent
  // stays at `from`. Query points with non-finite coordinates throw tango::Error.
  StepResult tryStep(const Vec3d& from, const Vec3d& to) const;
  // Top-down navigability grid (CV_8UC1, 255 navigable) of the box [x_min,x_max]×[z_min,z_max],
  // rows = +z, cols = +x, floor((max-min)/metres_per_pixel) pixels each way, sampled at pixel
  // centres with isNavigable(p, 0.5) at height y_m (like habitat's get_topdown_view).
  // Save it with tango::writeImageAtomic(path.png, grid). Error on an empty/inverted box,
  // metres_per_pixel <= 0 or more than 1e8 pixels.
  cv::Mat topDownGrid(double x_min, double z_min, double x_max, double z_max, double metres_per_pixel,
                      double y_m) const;
  const NavMeshConfig& config() const;

 private:
  NavMesh();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tango::sim
