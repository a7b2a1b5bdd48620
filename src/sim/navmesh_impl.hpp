#pragma once
// Private to src/sim/navmesh*.cpp: the Detour objects behind sim::NavMesh, owned
// through RAII deleters, and the tables computed once at build time (islands,
// surface triangles for area-weighted sampling). Not a public header.
#include <DetourNavMesh.h>
#include <DetourNavMeshQuery.h>

#include <memory>
#include <mutex>
#include <vector>

#include "sim/navmesh.hpp"

namespace tango::sim::detail {

// Polygon flags (habitat's PathFinder uses the same values).
inline constexpr unsigned short kPolyFlagWalk = 0x01;
inline constexpr unsigned short kPolyFlagDisabled = 0x04;  // zero-area polygons

struct DtNavMeshDeleter {
  void operator()(dtNavMesh* mesh) const { dtFreeNavMesh(mesh); }
};
struct DtQueryDeleter {
  void operator()(dtNavMeshQuery* query) const { dtFreeNavMeshQuery(query); }
};
using DtNavMeshPtr = std::unique_ptr<dtNavMesh, DtNavMeshDeleter>;
using DtQueryPtr = std::unique_ptr<dtNavMeshQuery, DtQueryDeleter>;

// Runs the Recast pipeline on the scene's triangles and returns a single-tile Detour
// navmesh (zero-area polygons not yet disabled). tango::Error if nothing is walkable.
DtNavMeshPtr buildDetourNavMesh(const Scene& scene, const NavMeshConfig& config);

// A dtNavMeshQuery with its scratch buffers. dtNavMeshQuery keeps its search state in
// member node pools, so one instance must never serve two threads at once.
struct QueryWorkspace {
  DtQueryPtr query;
  std::vector<dtPolyRef> polys;  // findPath / moveAlongSurface corridor
  std::vector<float> straight;   // findStraightPath corners, xyz
};

// Hands out workspaces, one per concurrent caller; grows to the peak thread count.
class QueryPool {
 public:
  class Lease {
   public:
    Lease(const QueryPool& pool, std::unique_ptr<QueryWorkspace> ws) : pool_(&pool), ws_(std::move(ws)) {}
    ~Lease() { pool_->release(std::move(ws_)); }
    Lease(const Lease&) = delete;
    Lease& operator=(const Lease&) = delete;
    QueryWorkspace& operator*() const { return *ws_; }
    QueryWorkspace* operator->() const { return ws_.get(); }

   private:
    const QueryPool* pool_;
    std::unique_ptr<QueryWorkspace> ws_;
  };

  explicit QueryPool(const dtNavMesh* mesh) : mesh_(mesh) {}
  Lease acquire() const;

 private:
  void release(std::unique_ptr<QueryWorkspace> ws) const;
  const dtNavMesh* mesh_;
  mutable std::mutex mutex_;
  mutable std::vector<std::unique_ptr<QueryWorkspace>> free_;
};

// One triangle of the detail mesh, for area-weighted sampling.
struct SurfaceTriangle {
  Vec3f a, b, c;
};

// Everything a NavMesh owns (NavMesh::Impl is this; free helpers take it by reference).
struct NavMeshState {
  NavMeshConfig config;
  detail::DtNavMeshPtr mesh;
  dtQueryFilter filter;
  std::unique_ptr<detail::QueryPool> pool;
  std::vector<int> poly_island;  // by polygon index in the single tile; -1 = disabled
  int island_count = 0;
  std::vector<double> island_area;                 // m², xz-projected
  std::vector<detail::SurfaceTriangle> triangles;  // sorted by island
  std::vector<double> cumulative_area;             // inclusive prefix sums over `triangles`
  std::vector<std::size_t> island_begin;           // island i owns triangles [begin[i], begin[i+1])

  int islandOf(dtPolyRef ref) const;
};

}  // namespace tango::sim::detail

namespace tango::sim {
struct NavMesh::Impl : detail::NavMeshState {};
}  // namespace tango::sim
