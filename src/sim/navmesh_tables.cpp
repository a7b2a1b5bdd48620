// NavMesh::build: runs the Recast pipeline, then computes once what queries reuse:
// zero-area polygons disabled (as habitat does, they break moveAlongSurface), islands
// (connected components over polygon links), and the detail triangles with their
// xz areas for area-weighted sampling.
#include <algorithm>
#include <numeric>

#include "core/error.hpp"
#include "sim/navmesh_impl.hpp"

namespace tango::sim {
namespace {

using detail::SurfaceTriangle;

// The detail-mesh triangles of one polygon (the polygon's own vertices come first in
// the detail indexing, then the extra detail vertices).
std::vector<SurfaceTriangle> polyTriangles(const dtMeshTile& tile, const dtPoly& poly) {
  const auto ip = static_cast<std::size_t>(&poly - tile.polys);
  const dtPolyDetail& pd = tile.detailMeshes[ip];
  auto vertex = [&](unsigned char k) -> Vec3f {
    const float* v = k < poly.vertCount ? &tile.verts[3 * poly.verts[k]]
                                        : &tile.detailVerts[3 * (pd.vertBase + (k - poly.vertCount))];
    return {v[0], v[1], v[2]};
  };
  std::vector<SurfaceTriangle> out;
  for (int j = 0; j < pd.triCount; ++j) {
    const unsigned char* t = &tile.detailTris[4 * (pd.triBase + j)];
    out.push_back({vertex(t[0]), vertex(t[1]), vertex(t[2])});
  }
  return out;
}

double areaXz(const SurfaceTriangle& t) {
  const Vec3f u = t.b - t.a, w = t.c - t.a;
  return 0.5 * std::abs(static_cast<double>(u.x()) * w.z() - static_cast<double>(u.z()) * w.x());
}

double area3d(const SurfaceTriangle& t) { return 0.5 * (t.b - t.a).cross(t.c - t.a).cast<double>().norm(); }

// dtQueryFilter::passFilter is inline in Detour's .cpp (not exported); same test for our
// filter (include kPolyFlagWalk, exclude nothing).
bool walkable(const dtPoly& poly) { return (poly.flags & detail::kPolyFlagWalk) != 0; }

// Depth-first flood over links between polygons that pass the filter.
void labelIslands(detail::NavMeshState& impl, const dtMeshTile& tile) {
  const dtNavMesh& mesh = *impl.mesh;
  const int npolys = tile.header->polyCount;
  impl.poly_island.assign(npolys, -1);
  std::vector<int> stack;
  for (int seed = 0; seed < npolys; ++seed) {
    if (impl.poly_island[seed] >= 0 || !walkable(tile.polys[seed])) continue;
    const int id = impl.island_count++;
    impl.poly_island[seed] = id;
    stack.assign(1, seed);
    while (!stack.empty()) {
      const dtPoly& poly = tile.polys[stack.back()];
      stack.pop_back();
      for (unsigned int l = poly.firstLink; l != DT_NULL_LINK; l = tile.links[l].next) {
        const dtPolyRef nref = tile.links[l].ref;
        const dtMeshTile* ntile = nullptr;
        const dtPoly* npoly = nullptr;
        if (nref == 0 || dtStatusFailed(mesh.getTileAndPolyByRef(nref, &ntile, &npoly))) continue;
        const auto n = static_cast<int>(mesh.decodePolyIdPoly(nref));
        if (impl.poly_island[n] >= 0 || !walkable(*npoly)) continue;
        impl.poly_island[n] = id;
        stack.push_back(n);
      }
    }
  }
}

}  // namespace

NavMesh NavMesh::build(const Scene& scene, const NavMeshConfig& config) {
  config.validate();
  scene.validate();
  NavMesh nav;
  Impl& impl = *nav.impl_;
  impl.config = config;
  impl.mesh = detail::buildDetourNavMesh(scene, config);
  impl.filter.setIncludeFlags(detail::kPolyFlagWalk);
  impl.filter.setExcludeFlags(0);

  const dtNavMesh& mesh = *impl.mesh;
  const dtMeshTile* tile = mesh.getTile(0);
  require(tile && tile->header, "scene '{}': Detour navmesh has no tile", scene.source);
  const int npolys = tile->header->polyCount;

  std::vector<std::vector<SurfaceTriangle>> poly_tris(npolys);
  for (int p = 0; p < npolys; ++p) {
    const dtPoly& poly = tile->polys[p];
    if (poly.getType() != DT_POLYTYPE_GROUND) continue;
    poly_tris[p] = polyTriangles(*tile, poly);
    double area = 0.0;
    for (const auto& t : poly_tris[p]) area += area3d(t);
    if (area < 1e-5) impl.mesh->setPolyFlags(mesh.encodePolyId(tile->salt, 0, p), detail::kPolyFlagDisabled);
  }
  labelIslands(impl, *tile);

  // Triangles grouped by island so that one island's sampling range is contiguous.
  std::vector<int> order(npolys);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return impl.poly_island[a] < impl.poly_island[b]; });
  impl.island_area.assign(impl.island_count, 0.0);
  impl.island_begin.assign(impl.island_count + 1, 0);
  double total = 0.0;
  for (int p : order) {
    const int island = impl.poly_island[p];
    if (island < 0) continue;
    for (const auto& t : poly_tris[p]) {
      const double a = areaXz(t);
      if (a <= 0.0) continue;
      total += a;
      impl.island_area[island] += a;
      impl.triangles.push_back(t);
      impl.cumulative_area.push_back(total);
    }
    impl.island_begin[island + 1] = impl.triangles.size();
  }
  for (int i = 1; i <= impl.island_count; ++i)
    impl.island_begin[i] = std::max(impl.island_begin[i], impl.island_begin[i - 1]);
  require(impl.island_count > 0 && total > 0.0, "scene '{}' yields no navigable polygons of non-zero area",
          scene.source);
  impl.pool = std::make_unique<detail::QueryPool>(impl.mesh.get());
  return nav;
}

}  // namespace tango::sim
