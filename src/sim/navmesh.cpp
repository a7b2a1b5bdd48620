// NavMesh queries over Detour. Query semantics follow habitat-sim's PathFinder
// (projectToPoly search box, island check before findPath, tryStep's height fix and
// thin-wall nudge); sampling is our own so that it depends on the seed only.
#include "sim/navmesh.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "core/error.hpp"
#include "sim/navmesh_impl.hpp"

namespace tango::sim {
namespace detail {

namespace {
constexpr int kMaxNodes = 4096;  // A* node pool per query object (habitat: 2048)
constexpr int kMaxPolys = 2048;  // corridor length
}  // namespace

QueryPool::Lease QueryPool::acquire() const {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!free_.empty()) {
      auto ws = std::move(free_.back());
      free_.pop_back();
      return Lease(*this, std::move(ws));
    }
  }
  auto ws = std::make_unique<QueryWorkspace>();
  ws->query.reset(dtAllocNavMeshQuery());
  require(ws->query && dtStatusSucceed(ws->query->init(mesh_, kMaxNodes)), "navmesh: cannot allocate a Detour query");
  ws->polys.resize(kMaxPolys);
  ws->straight.resize(3 * kMaxPolys);
  return Lease(*this, std::move(ws));
}

void QueryPool::release(std::unique_ptr<QueryWorkspace> ws) const {
  std::lock_guard<std::mutex> lock(mutex_);
  free_.push_back(std::move(ws));
}

}  // namespace detail

namespace {

using detail::QueryWorkspace;

struct Projection {
  dtPolyRef ref = 0;
  Vec3f point = Vec3f::Zero();
};

Vec3f toFloat(const Vec3d& p) { return p.cast<float>(); }
Vec3d toDouble(const float* p) { return {p[0], p[1], p[2]}; }

void requireFinite(const Vec3d& p, const char* what) {
  // Detour works in float: keep coordinates well inside its range.
  require(p.allFinite() && p.cwiseAbs().maxCoeff() < 1e7,
          "navmesh {}: point ({}, {}, {}): expected finite, |x| < 1e7 m", what, p.x(), p.y(), p.z());
}

// habitat's projectToPoly: nearest polygon in a box of half extents 2 m (xz), 4 m (y).
std::optional<Projection> project(const QueryWorkspace& ws, const dtQueryFilter& filter, const Vec3f& p) {
  static constexpr float kHalfExtents[3] = {2.0f, 4.0f, 2.0f};
  Projection out;
  out.point.setConstant(std::numeric_limits<float>::quiet_NaN());
  const dtStatus status = ws.query->findNearestPoly(p.data(), kHalfExtents, &filter, &out.ref, out.point.data());
  if (dtStatusFailed(status) || out.ref == 0 || std::isnan(out.point.x())) return std::nullopt;
  return out;
}

// Corridor and straight path between two projected points; number of corners, or 0 if
// there is no complete path (different islands, partial A* result, buffers exhausted).
int straightPath(const detail::NavMeshState& impl, QueryWorkspace& ws, const Projection& a, const Projection& b) {
  const int island = impl.islandOf(a.ref);
  if (island < 0 || island != impl.islandOf(b.ref)) return 0;
  int npolys = 0;
  dtStatus status = ws.query->findPath(a.ref, b.ref, a.point.data(), b.point.data(), &impl.filter, ws.polys.data(),
                                       &npolys, static_cast<int>(ws.polys.size()));
  if (status != DT_SUCCESS || npolys == 0) return 0;
  int ncorners = 0;
  status = ws.query->findStraightPath(a.point.data(), b.point.data(), ws.polys.data(), npolys, ws.straight.data(),
                                      nullptr, nullptr, &ncorners, static_cast<int>(ws.polys.size()));
  if (status != DT_SUCCESS) return 0;
  return ncorners;
}

bool isNavigableWith(const detail::NavMeshState& impl, const QueryWorkspace& ws, const Vec3d& p,
                     double max_vertical_m) {
  const auto proj = project(ws, impl.filter, toFloat(p));
  if (!proj) return false;
  const Vec3d q = proj->point.cast<double>();
  return std::abs(q.y() - p.y()) <= max_vertical_m && Vec2d(q.x() - p.x(), q.z() - p.z()).norm() <= 1e-2;
}

// Uniform double in [0, 1) from 53 random bits (portable, unlike std distributions).
double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

Vec3d samplePoint(const detail::NavMeshState& impl, std::size_t begin, std::size_t end, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const double lo = begin == 0 ? 0.0 : impl.cumulative_area[begin - 1];
  const double hi = impl.cumulative_area[end - 1];
  const double pick = lo + uniform01(rng) * (hi - lo);
  auto it = std::upper_bound(impl.cumulative_area.begin() + begin, impl.cumulative_area.begin() + end, pick);
  const std::size_t t = std::min<std::size_t>(it - impl.cumulative_area.begin(), end - 1);
  const auto& tri = impl.triangles[t];
  const double s = std::sqrt(uniform01(rng));
  const double r = uniform01(rng);
  return (1.0 - s) * tri.a.cast<double>() + s * (1.0 - r) * tri.b.cast<double>() + s * r * tri.c.cast<double>();
}

}  // namespace

int detail::NavMeshState::islandOf(dtPolyRef ref) const {
  if (ref == 0) return -1;
  const unsigned int ip = mesh->decodePolyIdPoly(ref);
  return ip < poly_island.size() ? poly_island[ip] : -1;
}

NavMesh::NavMesh() : impl_(std::make_unique<Impl>()) {}
NavMesh::~NavMesh() = default;
NavMesh::NavMesh(NavMesh&&) noexcept = default;
NavMesh& NavMesh::operator=(NavMesh&&) noexcept = default;

const NavMeshConfig& NavMesh::config() const { return impl_->config; }

bool NavMesh::isNavigable(const Vec3d& p, double max_vertical_m) const {
  requireFinite(p, "isNavigable");
  require(std::isfinite(max_vertical_m) && max_vertical_m >= 0.0,
          "navmesh isNavigable: max_vertical_m = {}: expected finite and >= 0", max_vertical_m);
  auto ws = impl_->pool->acquire();
  return isNavigableWith(*impl_, *ws, p, max_vertical_m);
}

std::optional<Vec3d> NavMesh::snap(const Vec3d& p) const {
  requireFinite(p, "snap");
  auto ws = impl_->pool->acquire();
  const auto proj = project(*ws, impl_->filter, toFloat(p));
  if (!proj) return std::nullopt;
  return proj->point.cast<double>();
}

double NavMesh::geodesicDistance(const Vec3d& a, const Vec3d& b) const {
  requireFinite(a, "geodesicDistance");
  requireFinite(b, "geodesicDistance");
  constexpr double kInf = std::numeric_limits<double>::infinity();
  auto ws = impl_->pool->acquire();
  const auto pa = project(*ws, impl_->filter, toFloat(a));
  const auto pb = project(*ws, impl_->filter, toFloat(b));
  if (!pa || !pb) return kInf;
  if (pa->point == pb->point) return 0.0;
  const int n = straightPath(*impl_, *ws, *pa, *pb);
  if (n == 0) return kInf;
  double length = 0.0;
  for (int i = 1; i < n; ++i) length += (toDouble(&ws->straight[3 * i]) - toDouble(&ws->straight[3 * i - 3])).norm();
  return length;
}

std::vector<Vec3d> NavMesh::shortestPath(const Vec3d& a, const Vec3d& b) const {
  requireFinite(a, "shortestPath");
  requireFinite(b, "shortestPath");
  auto ws = impl_->pool->acquire();
  const auto pa = project(*ws, impl_->filter, toFloat(a));
  const auto pb = project(*ws, impl_->filter, toFloat(b));
  if (!pa || !pb) return {};
  if (pa->point == pb->point) return {pa->point.cast<double>(), pb->point.cast<double>()};
  const int n = straightPath(*impl_, *ws, *pa, *pb);
  std::vector<Vec3d> points;
  points.reserve(n);
  for (int i = 0; i < n; ++i) points.push_back(toDouble(&ws->straight[3 * i]));
  return points;
}

Vec3d NavMesh::randomPoint(std::uint64_t seed) const { return samplePoint(*impl_, 0, impl_->triangles.size(), seed); }

Vec3d NavMesh::randomPoint(std::uint64_t seed, int island) const {
  require(island >= 0 && island < impl_->island_count, "navmesh randomPoint: island = {}: expected in [0, {})", island,
          impl_->island_count);
  require(impl_->island_begin[island] < impl_->island_begin[island + 1],
          "navmesh randomPoint: island {} has no area to sample", island);
  return samplePoint(*impl_, impl_->island_begin[island], impl_->island_begin[island + 1], seed);
}

int NavMesh::island(const Vec3d& p) const {
  requireFinite(p, "island");
  auto ws = impl_->pool->acquire();
  const auto proj = project(*ws, impl_->filter, toFloat(p));
  return proj ? impl_->islandOf(proj->ref) : -1;
}

int NavMesh::islandCount() const { return impl_->island_count; }

double NavMesh::islandArea(int island) const {
  require(island >= 0 && island < impl_->island_count, "navmesh islandArea: island = {}: expected in [0, {})", island,
          impl_->island_count);
  return impl_->island_area[island];
}

double NavMesh::navigableArea() const { return impl_->cumulative_area.back(); }

StepResult NavMesh::tryStep(const Vec3d& from, const Vec3d& to) const {
  requireFinite(from, "tryStep");
  requireFinite(to, "tryStep");
  StepResult result{from, false};
  auto finish = [&](const Vec3d& end) {
    result.position = end;
    result.collided = (end - from).squaredNorm() + 1e-5 < (to - from).squaredNorm();  // docs/reference.md §3.3
    return result;
  };
  auto ws = impl_->pool->acquire();
  const auto start = project(*ws, impl_->filter, toFloat(from));
  const auto goal = project(*ws, impl_->filter, toFloat(to));
  if (!start || !goal) return finish(from);
  const int island = impl_->islandOf(start->ref);
  if (island < 0 || island != impl_->islandOf(goal->ref)) return finish(from);

  Vec3f end;
  int nvisited = 0;
  const Vec3f target = toFloat(to);
  ws->query->moveAlongSurface(start->ref, start->point.data(), target.data(), &impl_->filter, end.data(),
                              ws->polys.data(), &nvisited, static_cast<int>(ws->polys.size()));
  if (nvisited == 0) return finish(from);
  const dtPolyRef last = ws->polys[nvisited - 1];
  // moveAlongSurface keeps the start height; put the point on the final polygon.
  ws->query->getPolyHeight(last, end.data(), &end.y());
  // A point on an edge shared by two islands (infinitely thin wall) may project onto
  // the other island: nudge it 0.1 mm towards the centre of the polygon we moved into.
  const auto landed = project(*ws, impl_->filter, end);
  if (!landed || impl_->islandOf(landed->ref) != island) {
    const dtMeshTile* tile = nullptr;
    const dtPoly* poly = nullptr;
    impl_->mesh->getTileAndPolyByRefUnsafe(last, &tile, &poly);
    Vec3f centre = Vec3f::Zero();
    for (int i = 0; i < poly->vertCount; ++i) centre += Vec3f(&tile->verts[3 * poly->verts[i]]);
    centre /= static_cast<float>(poly->vertCount);
    end += 1e-4f * (centre - end).normalized();
  }
  return finish(end.cast<double>());
}

cv::Mat NavMesh::topDownGrid(double x_min, double z_min, double x_max, double z_max, double metres_per_pixel,
                             double y_m) const {
  require(std::isfinite(x_min) && std::isfinite(x_max) && x_max > x_min,
          "navmesh topDownGrid: x range [{}, {}]: expected finite with x_max > x_min", x_min, x_max);
  require(std::isfinite(z_min) && std::isfinite(z_max) && z_max > z_min,
          "navmesh topDownGrid: z range [{}, {}]: expected finite with z_max > z_min", z_min, z_max);
  require(std::isfinite(metres_per_pixel) && metres_per_pixel > 0.0,
          "navmesh topDownGrid: metres_per_pixel = {}: expected > 0", metres_per_pixel);
  require(std::isfinite(y_m), "navmesh topDownGrid: y_m = {}: expected finite", y_m);
  const double cols_d = std::floor((x_max - x_min) / metres_per_pixel);
  const double rows_d = std::floor((z_max - z_min) / metres_per_pixel);
  constexpr double kMaxPixels = 1e8;
  require(cols_d >= 1 && rows_d >= 1 && cols_d * rows_d <= kMaxPixels,
          "navmesh topDownGrid: {}x{} pixels at {} m/px: expected 1 to {} pixels", rows_d, cols_d, metres_per_pixel,
          kMaxPixels);
  cv::Mat grid(static_cast<int>(rows_d), static_cast<int>(cols_d), CV_8UC1);
  auto ws = impl_->pool->acquire();
  for (int r = 0; r < grid.rows; ++r) {
    auto* row = grid.ptr<std::uint8_t>(r);
    const double z = z_min + (r + 0.5) * metres_per_pixel;
    for (int c = 0; c < grid.cols; ++c) {
      const double x = x_min + (c + 0.5) * metres_per_pixel;
      row[c] = isNavigableWith(*impl_, *ws, {x, y_m, z}, 0.5) ? 255 : 0;
    }
  }
  return grid;
}

}  // namespace tango::sim
