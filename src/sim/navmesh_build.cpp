// NavMeshConfig validation and the Recast build pipeline, in the order habitat-sim's
// PathFinder runs it (rasterize, filter, compact, erode, watershed regions, contours,
// polygon mesh, detail mesh, Detour data), single tile.
#include <DetourNavMeshBuilder.h>
#include <Recast.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/error.hpp"
#include "sim/navmesh_impl.hpp"

namespace tango::sim {

void NavMeshConfig::validate(const ConfigKey& key) const {
  auto finite_in = [](double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; };
  require(finite_in(agent_radius_m, 0.0, 10.0), "{} = {}: expected in [0, 10]", key("agent_radius_m"), agent_radius_m);
  require(finite_in(agent_height_m, 1e-3, 100.0), "{} = {}: expected in (0, 100]", key("agent_height_m"),
          agent_height_m);
  require(finite_in(agent_max_climb_m, 0.0, 100.0), "{} = {}: expected in [0, 100]", key("agent_max_climb_m"),
          agent_max_climb_m);
  require(finite_in(agent_max_slope_deg, 0.0, 89.9), "{} = {}: expected in [0, 90)", key("agent_max_slope_deg"),
          agent_max_slope_deg);
  require(finite_in(cell_size_m, 1e-3, 10.0), "{} = {}: expected in [0.001, 10]", key("cell_size_m"), cell_size_m);
  require(finite_in(cell_height_m, 1e-3, 10.0), "{} = {}: expected in [0.001, 10]", key("cell_height_m"),
          cell_height_m);
  require(finite_in(region_min_size, 0.0, 1e4), "{} = {}: expected in [0, 10000]", key("region_min_size"),
          region_min_size);
  require(finite_in(region_merge_size, 0.0, 1e4), "{} = {}: expected in [0, 10000]", key("region_merge_size"),
          region_merge_size);
  require(finite_in(edge_max_len_m, 0.0, 1e4), "{} = {}: expected in [0, 10000]", key("edge_max_len_m"),
          edge_max_len_m);
  require(finite_in(edge_max_error, 0.1, 100.0), "{} = {}: expected in [0.1, 100]", key("edge_max_error"),
          edge_max_error);
  require(verts_per_poly >= 3 && verts_per_poly <= DT_VERTS_PER_POLYGON, "{} = {}: expected in [3, {}]",
          key("verts_per_poly"), verts_per_poly, DT_VERTS_PER_POLYGON);
  require(finite_in(detail_sample_dist, 0.0, 1e4), "{} = {}: expected in [0, 10000]", key("detail_sample_dist"),
          detail_sample_dist);
  require(finite_in(detail_sample_max_error, 0.0, 1e4), "{} = {}: expected in [0, 10000]",
          key("detail_sample_max_error"), detail_sample_max_error);
}

namespace detail {
namespace {

// Recast intermediates, freed in any exit path.
struct RecastWorkspace {
  rcHeightfield* solid = nullptr;
  rcCompactHeightfield* chf = nullptr;
  rcContourSet* cset = nullptr;
  rcPolyMesh* pmesh = nullptr;
  rcPolyMeshDetail* dmesh = nullptr;
  ~RecastWorkspace() {
    rcFreeHeightField(solid);
    rcFreeCompactHeightfield(chf);
    rcFreeContourSet(cset);
    rcFreePolyMesh(pmesh);
    rcFreePolyMeshDetail(dmesh);
  }
};

// Voxel counts are derived in float, as habitat does, so the rounding matches it.
rcConfig recastConfig(const NavMeshConfig& c) {
  rcConfig cfg;
  std::memset(&cfg, 0, sizeof(cfg));
  const auto f = [](double v) { return static_cast<float>(v); };
  cfg.cs = f(c.cell_size_m);
  cfg.ch = f(c.cell_height_m);
  cfg.walkableSlopeAngle = f(c.agent_max_slope_deg);
  cfg.walkableHeight = static_cast<int>(std::ceil(f(c.agent_height_m) / cfg.ch));
  cfg.walkableClimb = static_cast<int>(std::floor(f(c.agent_max_climb_m) / cfg.ch));
  cfg.walkableRadius = static_cast<int>(std::ceil(f(c.agent_radius_m) / cfg.cs));
  cfg.maxEdgeLen = static_cast<int>(f(c.edge_max_len_m) / cfg.cs);
  cfg.maxSimplificationError = f(c.edge_max_error);
  cfg.minRegionArea = static_cast<int>(rcSqr(f(c.region_min_size)));  // size² cells
  cfg.mergeRegionArea = static_cast<int>(rcSqr(f(c.region_merge_size)));
  cfg.maxVertsPerPoly = c.verts_per_poly;
  cfg.detailSampleDist = c.detail_sample_dist < 0.9 ? 0.0f : cfg.cs * f(c.detail_sample_dist);
  cfg.detailSampleMaxError = cfg.ch * f(c.detail_sample_max_error);
  return cfg;
}

}  // namespace

DtNavMeshPtr buildDetourNavMesh(const Scene& scene, const NavMeshConfig& config) {
  static_assert(sizeof(Vec3f) == 3 * sizeof(float), "Scene::vertices must be packed xyz floats");
  const std::string& name = scene.source;
  rcConfig cfg = recastConfig(config);
  const Eigen::AlignedBox3f box = scene.bounds();
  for (int k = 0; k < 3; ++k) {
    cfg.bmin[k] = box.min()[k];
    cfg.bmax[k] = box.max()[k];
  }
  // Recast reports a walkable surface at the top of its voxel, so a floor lying exactly on
  // a voxel boundary comes out one cell height (0.2 m) high and every camera placed on the
  // navmesh would sit that much too high. Shifting the grid origin so that the lowest
  // surface lies kFloorLift below a voxel top keeps it (and thin rugs on it) within
  // kFloorLift of the true height.
  constexpr float kFloorLift = 0.02f;
  cfg.bmin[1] = box.min().y() - cfg.ch + std::min(kFloorLift, 0.5f * cfg.ch);
  rcCalcGridSize(cfg.bmin, cfg.bmax, cfg.cs, &cfg.width, &cfg.height);
  constexpr double kMaxCells = 1e8;  // the span grid alone costs 8 bytes a cell
  require(static_cast<double>(cfg.width) * cfg.height <= kMaxCells,
          "scene '{}': navmesh grid {}x{} cells at navmesh.cell_size_m = {}: expected at most {} cells", name,
          cfg.width, cfg.height, config.cell_size_m, kMaxCells);
  cfg.width = std::max(cfg.width, 1);
  cfg.height = std::max(cfg.height, 1);

  const float* verts = scene.vertices.front().data();
  const int nverts = static_cast<int>(scene.vertices.size());
  const int ntris = static_cast<int>(scene.triangles.size());
  std::vector<int> tris(3 * scene.triangles.size());
  for (std::size_t t = 0; t < scene.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) tris[3 * t + k] = static_cast<int>(scene.triangles[t][k]);

  rcContext ctx(false);
  RecastWorkspace ws;
  auto check = [&](bool ok, const char* step) {
    require(ok, "scene '{}': Recast step '{}' failed (grid {}x{})", name, step, cfg.width, cfg.height);
  };
  ws.solid = rcAllocHeightfield();
  check(ws.solid && rcCreateHeightfield(&ctx, *ws.solid, cfg.width, cfg.height, cfg.bmin, cfg.bmax, cfg.cs, cfg.ch),
        "create heightfield");
  std::vector<unsigned char> areas(scene.triangles.size(), 0);
  rcMarkWalkableTriangles(&ctx, cfg.walkableSlopeAngle, verts, nverts, tris.data(), ntris, areas.data());
  require(std::find(areas.begin(), areas.end(), RC_WALKABLE_AREA) != areas.end(),
          "scene '{}' has no walkable triangle (none faces up within navmesh.agent_max_slope_deg = {})", name,
          config.agent_max_slope_deg);
  check(rcRasterizeTriangles(&ctx, verts, nverts, tris.data(), areas.data(), ntris, *ws.solid, cfg.walkableClimb),
        "rasterize");

  if (config.filter_low_hanging_obstacles) rcFilterLowHangingWalkableObstacles(&ctx, cfg.walkableClimb, *ws.solid);
  if (config.filter_ledge_spans) rcFilterLedgeSpans(&ctx, cfg.walkableHeight, cfg.walkableClimb, *ws.solid);
  if (config.filter_walkable_low_height_spans) rcFilterWalkableLowHeightSpans(&ctx, cfg.walkableHeight, *ws.solid);

  ws.chf = rcAllocCompactHeightfield();
  check(ws.chf && rcBuildCompactHeightfield(&ctx, cfg.walkableHeight, cfg.walkableClimb, *ws.solid, *ws.chf),
        "compact heightfield");
  check(rcErodeWalkableArea(&ctx, cfg.walkableRadius, *ws.chf), "erode");
  check(rcBuildDistanceField(&ctx, *ws.chf), "distance field");
  check(rcBuildRegions(&ctx, *ws.chf, 0, cfg.minRegionArea, cfg.mergeRegionArea), "watershed regions");
  ws.cset = rcAllocContourSet();
  check(ws.cset && rcBuildContours(&ctx, *ws.chf, cfg.maxSimplificationError, cfg.maxEdgeLen, *ws.cset), "contours");
  ws.pmesh = rcAllocPolyMesh();
  check(ws.pmesh && rcBuildPolyMesh(&ctx, *ws.cset, cfg.maxVertsPerPoly, *ws.pmesh), "polygon mesh");
  require(ws.pmesh->npolys > 0,
          "scene '{}' yields no navigable polygons (walkable area too small or too narrow for "
          "navmesh.agent_radius_m = {})",
          name, config.agent_radius_m);
  ws.dmesh = rcAllocPolyMeshDetail();
  check(ws.dmesh &&
            rcBuildPolyMeshDetail(&ctx, *ws.pmesh, *ws.chf, cfg.detailSampleDist, cfg.detailSampleMaxError, *ws.dmesh),
        "detail mesh");

  for (int i = 0; i < ws.pmesh->npolys; ++i)
    ws.pmesh->flags[i] = ws.pmesh->areas[i] == RC_WALKABLE_AREA ? kPolyFlagWalk : 0;

  dtNavMeshCreateParams params;
  std::memset(&params, 0, sizeof(params));
  params.verts = ws.pmesh->verts;
  params.vertCount = ws.pmesh->nverts;
  params.polys = ws.pmesh->polys;
  params.polyAreas = ws.pmesh->areas;
  params.polyFlags = ws.pmesh->flags;
  params.polyCount = ws.pmesh->npolys;
  params.nvp = ws.pmesh->nvp;
  params.detailMeshes = ws.dmesh->meshes;
  params.detailVerts = ws.dmesh->verts;
  params.detailVertsCount = ws.dmesh->nverts;
  params.detailTris = ws.dmesh->tris;
  params.detailTriCount = ws.dmesh->ntris;
  params.walkableHeight = static_cast<float>(config.agent_height_m);
  params.walkableRadius = static_cast<float>(config.agent_radius_m);
  params.walkableClimb = static_cast<float>(config.agent_max_climb_m);
  rcVcopy(params.bmin, ws.pmesh->bmin);
  rcVcopy(params.bmax, ws.pmesh->bmax);
  params.cs = cfg.cs;
  params.ch = cfg.ch;
  params.buildBvTree = true;

  unsigned char* data = nullptr;
  int data_size = 0;
  require(dtCreateNavMeshData(&params, &data, &data_size),
          "scene '{}': Detour rejected the navmesh ({} vertices, {} polygons; Detour allows < 65535 vertices: "
          "raise navmesh.cell_size_m)",
          name, ws.pmesh->nverts, ws.pmesh->npolys);
  DtNavMeshPtr mesh(dtAllocNavMesh());
  if (!mesh) dtFree(data);
  check(mesh != nullptr, "allocate Detour navmesh");
  if (dtStatusFailed(mesh->init(data, data_size, DT_TILE_FREE_DATA))) {
    dtFree(data);
    check(false, "init Detour navmesh");
  }
  return mesh;
}

}  // namespace detail
}  // namespace tango::sim
