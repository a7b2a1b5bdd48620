// Deferred z-buffer rasterizer. Pass 1 rasterizes every visible triangle into a "key"
// buffer (a value affine in screen space that grows towards the viewer: 1/z for the
// pinhole camera, height for the top-down view) and a triangle-rank buffer, by
// scanline spans from edge functions (raster_fill.hpp). Depth comes from the triangle's
// plane, not from interpolated vertex values, so it is exact for planes however they are
// clipped. Pass 2 shades each pixel once from the world point it sees, span by span
// (frame_shading.hpp). Clusters of triangles (render_scene.hpp) are culled against the
// frustum and, for pinhole views, against a coarse tile buffer of what was drawn,
// visiting the nearest first; so are the triangles of the clusters drawn. The older instance culling (whole
// instances; the room around the camera drawn first as the occluder) stays selectable:
// both give the same images, because equal keys go to the lower rank either way.
#include "sim/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "sim/raster.hpp"
#include "sim/raster_fill.hpp"
#include "sim/render_scene.hpp"
#include "sim/frame_shading.hpp"
#include "sim/texture.hpp"

namespace tango::sim {
namespace {

constexpr float kNearM = 0.01f;         // perspective near plane
constexpr int kMaxTopDownSide = 8192;  // pixels
// Cluster culling rebuilds the tile buffer each time this many more triangles were drawn:
// early enough that what was drawn nearest first hides what lies behind it (clusters, and
// the triangles of the clusters drawn, are tested against it), rarely enough to cost little.
constexpr std::uint32_t kTileRebuildTriangles = 1024;
// ... or each time the fill tested as many pixels as this fraction of the image (houses:
// large triangles, few of them, and much of the screen filled after the first few).
constexpr std::size_t kTileRebuildImageFraction = 2;
// Slack on an occlusion test's nearest key: a triangle's key at a pixel is rounded from its
// plane, so it may exceed the exact 1/z of its box's nearest corner by a few ulps.
constexpr float kKeySlack = 1.0f + 1e-4f;
// Pixels of slack on a triangle's column range when skipping it by its pixel box.
constexpr float kPixelSlack = 0.01f;

using raster::Tri;

struct Scratch {
  std::vector<float> key;
  std::vector<std::int32_t> tri;        // rank (+ rank offset) of the triangle seen, -1 none
  std::vector<std::int32_t> cls;        // its shade class (Tri::shade_class; -1: shade it on its own)
  // View-space vertices and their pixel coordinates: instance culling, of the whole scene
  // (each instance's range when it is drawn); cluster culling, of the cluster being drawn
  // only (so they stay in cache), indexed from its first vertex.
  std::vector<Vec3f> cam;
  std::vector<Vec2f> proj;  // clusters wholly in front
  std::vector<std::uint32_t> deferred;  // instances drawn after the occluders (instance culling)
  std::vector<std::uint32_t> stack;     // hierarchy nodes still to visit (cluster culling)
  raster::TileKeys tiles;
};

Scratch& threadScratch() {
  thread_local Scratch s;
  return s;
}

void allocate(cv::Mat& m, int rows, int cols, int type) {
  if (m.rows != rows || m.cols != cols || m.type() != type || !m.isContinuous()) m.create(rows, cols, type);
}

}  // namespace

void RenderConfig::validate(const ConfigKey& key) const {
  require(std::isfinite(ambient) && ambient >= 0 && ambient <= 1, "{} = {}: expected in [0, 1]", key("ambient"),
          ambient);
  require(std::isfinite(diffuse) && diffuse >= 0 && diffuse <= 1, "{} = {}: expected in [0, 1]", key("diffuse"),
          diffuse);
}

struct Renderer::Impl {
  const Scene* scene = nullptr;
  RenderConfig config;
  raster::RenderScene rs;

  Impl(const Scene& s, const RenderConfig& c)
      : scene(&s), config(c), rs(validated(s, c), static_cast<float>(c.ambient), static_cast<float>(c.diffuse)) {}
  static const Scene& validated(const Scene& s, const RenderConfig& c) {
    c.validate();
    s.validate();
    return s;
  }

  // Rasterizes what `view` (raster::PerspectiveView / TopDownView) can see into scratch:
  // scratch.tri holds, per pixel, the rank of the triangle seen (+ rankOffset for
  // triangles of instances drawn after the occluders), -1 for none.
  template <class View>
  void rasterize(const View& view, Scratch& scratch) const;
  // Instance culling: the instances around the viewer (its room), then the others that
  // the tile buffer does not prove hidden, each triangle by triangle in rank order.
  template <class View>
  void rasterizeInstances(const View& view, Scratch& scratch) const;
  // Cluster culling: the hierarchy nearest first, rebuilding the tile buffer as it fills.
  template <class View>
  void rasterizeClusters(const View& view, Scratch& scratch) const;
  // Rasterizes triangles [begin, end) of rs.tris whose view-space vertices are in scratch.cam,
  // vertex v at v - vert_base (kProjected: in front of the near plane, pixel coordinates in
  // scratch.proj likewise; triangles whose pixel box holds no pixel centre are skipped before
  // any set-up, and those that `tiles` (if not null) proves hidden before they are filled).
  // Returns what it tested.
  template <bool kRanked, bool kProjected = false, class View, class RankOf>
  raster::FillCount drawTriangles(const View& view, Scratch& scratch, std::uint32_t vert_base, std::uint32_t begin,
                                  std::uint32_t end, const RankOf& rank_of,
                                  const raster::TileKeys* tiles = nullptr) const;
  // Pinhole views draw the instances around the viewer first: on equal depth their
  // triangles win, as if they were drawn first (ranks of the others are offset).
  template <class View>
  std::int32_t rankOffset(const View& view, const raster::Inst& inst) const {
    return View::kOcclusionCulling && !view.surrounds(inst.box) ? static_cast<std::int32_t>(rs.tris.size()) : 0;
  }
};

template <bool kRanked, bool kProjected, class View, class RankOf>
TANGO_SIMD_CLONES raster::FillCount Renderer::Impl::drawTriangles(const View& view, Scratch& scratch,
                                                                  std::uint32_t vert_base, std::uint32_t begin,
                                                                  std::uint32_t end, const RankOf& rank_of,
                                                                  const raster::TileKeys* tiles) const {
  const bool cull = config.cull_back_faces;
  const float w = static_cast<float>(view.width), h = static_cast<float>(view.height);
  raster::FillCount tested;
  for (std::uint32_t k = begin; k < end; ++k) {
    const std::uint32_t ti = rank_of.triangle(k);
    const Tri& t = rs.tris[ti];
    const float side = view.frontSide(t.n, t.d);  // > 0: the viewer sees the front
    if (side == 0.0f || (cull && side < 0.0f)) continue;
    Vec2f poly[4];
    int m = 3;
    int c_lo = 0, c_hi = 0, r_lo = 0, r_hi = 0;  // kProjected: the rows it fills, its columns and one more each side
    if constexpr (kProjected) {
      const Vec2f* proj = scratch.proj.data();
      poly[0] = proj[t.v[0] - vert_base], poly[1] = proj[t.v[1] - vert_base], poly[2] = proj[t.v[2] - vert_base];
      // fillConvex fills the rows ceil(y_lo)..floor(y_hi) exactly; its column bounds come
      // from edge intersections, rounded: kPixelSlack keeps this skip conservative.
      const float y_lo = std::min({poly[0].y(), poly[1].y(), poly[2].y()}),
                  y_hi = std::max({poly[0].y(), poly[1].y(), poly[2].y()});
      const float x_lo = std::min({poly[0].x(), poly[1].x(), poly[2].x()}) - kPixelSlack,
                  x_hi = std::max({poly[0].x(), poly[1].x(), poly[2].x()}) + kPixelSlack;
      if (std::ceil(y_lo) > std::floor(y_hi) || std::ceil(x_lo) > std::floor(x_hi) || x_hi < 0.0f || y_hi < 0.0f ||
          x_lo > w - 1.0f || y_lo > h - 1.0f)
        continue;
      // Rounded edge crossings stray far less than a pixel beyond the vertices' columns.
      c_lo = std::max(0, static_cast<int>(std::ceil(x_lo)) - 1), c_hi = std::min(view.width - 1, static_cast<int>(std::floor(x_hi)) + 1);
      r_lo = std::max(0, static_cast<int>(std::ceil(y_lo))), r_hi = std::min(view.height - 1, static_cast<int>(std::floor(y_hi)));
    }
    raster::KeyPlane plane;
    if (!view.keyPlane(t.n, t.d, plane)) continue;
    if constexpr (kProjected)
      if (tiles && tiles->hidesPlane(c_lo, r_lo, c_hi, r_hi, plane)) continue;
    if constexpr (!kProjected) {
      const Vec3f* cam = scratch.cam.data();
      const Vec3f tri_view[3] = {cam[t.v[0] - vert_base], cam[t.v[1] - vert_base], cam[t.v[2] - vert_base]};
      m = view.clipAndProject(tri_view, poly);
      if (m < 3) continue;
    }
    const std::int32_t cls = cull ? t.shade_class : -1;  // two-sided shading: per triangle
    tested.add(raster::fillConvex<kRanked>(poly, m, plane, rank_of.rank(k, t), cls, view.width, view.height,
                                           scratch.key.data(), scratch.tri.data(), scratch.cls.data()));
  }
  return tested;
}

template <class View>
void Renderer::Impl::rasterize(const View& view, Scratch& scratch) const {
  const std::size_t n = static_cast<std::size_t>(view.width) * view.height;
  scratch.key.assign(n + raster::kFillPadding, View::kEmptyKey);
  scratch.tri.assign(n + raster::kFillPadding, -1);
  scratch.cls.assign(n + raster::kFillPadding, -1);
  const std::size_t verts = config.cluster_culling ? rs.max_cluster_verts : rs.verts.size();
  if (scratch.cam.size() < verts) scratch.cam.resize(verts);
  if (config.cluster_culling && scratch.proj.size() < verts) scratch.proj.resize(verts);  // instance culling: unused
  if (config.cluster_culling)
    rasterizeClusters(view, scratch);
  else
    rasterizeInstances(view, scratch);
}

template <class View>
void Renderer::Impl::rasterizeInstances(const View& view, Scratch& scratch) const {
  auto draw = [&](const raster::Inst& inst) {
    for (std::uint32_t v = inst.vert_begin; v < inst.vert_end; ++v) scratch.cam[v] = view.toView(rs.verts[v]);
    // Rank order, which was the triangle order before clusters; the first drawn wins ties.
    struct ByRank {
      const raster::RenderScene& rs;
      std::uint32_t triangle(std::uint32_t rank) const { return rs.tri_of_rank[rank]; }
      std::int32_t rank(std::uint32_t rank, const Tri&) const { return static_cast<std::int32_t>(rank); }
    };
    drawTriangles<false>(view, scratch, 0, inst.rank_begin, inst.rank_begin + (inst.tri_end - inst.tri_begin),
                         ByRank{rs});
  };
  scratch.deferred.clear();
  for (std::uint32_t i = 0; i < rs.insts.size(); ++i) {
    const raster::Inst& inst = rs.insts[i];
    if (inst.tri_begin == inst.tri_end || !view.boxVisible(inst.box)) continue;
    if (View::kOcclusionCulling && !view.surrounds(inst.box))
      scratch.deferred.push_back(i);
    else
      draw(inst);
  }
  if (scratch.deferred.empty()) return;
  scratch.tiles.build(scratch.key.data(), view.width, view.height);
  for (std::uint32_t i : scratch.deferred) {
    int c0, r0, c1, r1;
    float max_key;
    if (view.screenBounds(rs.insts[i].box, c0, r0, c1, r1, max_key) && scratch.tiles.hides(c0, r0, c1, r1, max_key))
      continue;
    draw(rs.insts[i]);
  }
}

template <class View>
void Renderer::Impl::rasterizeClusters(const View& view, Scratch& scratch) const {
  if (rs.bvh.empty()) return;
  bool tiles_built = false;
  std::uint32_t drawn = 0, next_build = kTileRebuildTriangles;
  const std::size_t rebuild_pixels = static_cast<std::size_t>(view.width) * view.height / kTileRebuildImageFraction;
  std::size_t tested = 0, next_build_tested = rebuild_pixels;
  raster::FillCount since_build;  // rows changed since the last build: the tiles to update
  // Hidden: the box (grown by a pixel) lies behind every tile it covers.
  auto hidden = [&](const Eigen::AlignedBox3f& box) {
    if (!View::kOcclusionCulling || !tiles_built) return false;
    int c0, r0, c1, r1;
    float max_key;
    if (!view.screenBounds(box, c0, r0, c1, r1, max_key)) return false;
    return scratch.tiles.hides(std::max(c0 - 1, 0), std::max(r0 - 1, 0), std::min(c1 + 1, view.width - 1),
                               std::min(r1 + 1, view.height - 1), max_key * kKeySlack);
  };
  auto distance2 = [&](const Eigen::AlignedBox3f& box) {
    if constexpr (View::kOcclusionCulling) return (box.center() - view.origin).squaredNorm();
    return 0.0f;
  };
  struct ByPosition {
    std::int32_t offset;
    std::uint32_t triangle(std::uint32_t k) const { return k; }
    std::int32_t rank(std::uint32_t, const Tri& t) const { return static_cast<std::int32_t>(t.rank) + offset; }
  };
  scratch.stack.clear();
  scratch.stack.push_back(0);
  while (!scratch.stack.empty()) {
    const raster::BvhNode& node = rs.bvh[scratch.stack.back()];
    scratch.stack.pop_back();
    if (!view.boxVisible(node.box) || hidden(node.box)) continue;
    if (node.cluster < 0) {  // nearer child on top of the stack
      const bool left_first = distance2(rs.bvh[node.left].box) <= distance2(rs.bvh[node.right].box);
      scratch.stack.push_back(left_first ? node.right : node.left);
      scratch.stack.push_back(left_first ? node.left : node.right);
      continue;
    }
    const raster::Cluster& cluster = rs.clusters[static_cast<std::size_t>(node.cluster)];
    if constexpr (View::kOcclusionCulling)  // pinhole views: clusters seen from behind
      if (config.cull_back_faces && cluster.backFacing(view.origin)) continue;
    const ByPosition ranks{rankOffset(view, rs.insts[cluster.inst])};
    // Scan-sized scenes: the cluster's triangles are not in cache; fetch them while its
    // vertices are transformed.
    const auto* tri_bytes = reinterpret_cast<const char*>(rs.tris.data() + cluster.tri_begin);
    const std::size_t tri_size = sizeof(Tri) * (cluster.tri_end - cluster.tri_begin);
    for (std::size_t b = 0; b < tri_size; b += 64) __builtin_prefetch(tri_bytes + b);
    const std::uint32_t vn = cluster.vert_end - cluster.vert_begin;
    const Vec3f* world = rs.verts.data() + cluster.vert_begin;
    for (std::uint32_t v = 0; v < vn; ++v) scratch.cam[v] = view.toView(world[v]);
    if (view.boxInFront(cluster.box)) {
      for (std::uint32_t v = 0; v < vn; ++v) scratch.proj[v] = view.project(scratch.cam[v]);
      since_build.add(drawTriangles<true, true>(view, scratch, cluster.vert_begin, cluster.tri_begin, cluster.tri_end,
                                                ranks,
                                                View::kOcclusionCulling && tiles_built ? &scratch.tiles : nullptr));
    } else {
      since_build.add(
          drawTriangles<true>(view, scratch, cluster.vert_begin, cluster.tri_begin, cluster.tri_end, ranks));
    }
    drawn += cluster.tri_end - cluster.tri_begin;
    if (View::kOcclusionCulling &&
        (drawn >= next_build || tested + static_cast<std::size_t>(since_build.pixels) >= next_build_tested)) {
      if (tiles_built)
        scratch.tiles.update(scratch.key.data(), view.width, view.height, since_build.row_lo, since_build.row_hi);
      else
        scratch.tiles.build(scratch.key.data(), view.width, view.height);
      tiles_built = true;
      tested += static_cast<std::size_t>(since_build.pixels);
      since_build = {};
      next_build = drawn + kTileRebuildTriangles;
      next_build_tested = tested + rebuild_pixels;
    }
  }
}

Renderer::Renderer(const Scene& scene, RenderConfig config) : impl_(std::make_unique<Impl>(scene, config)) {}
Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;

Observation Renderer::render(const Pose& pose, const CameraConfig& camera) const {
  Observation out;
  render(pose, camera, out);
  return out;
}

void Renderer::render(const Pose& pose, const CameraConfig& camera, Observation& out) const {
  require(pose.position.allFinite() && std::isfinite(pose.yaw_rad), "Renderer::render: pose ({}, {}, {}) yaw {} is not finite",
          pose.position.x(), pose.position.y(), pose.position.z(), pose.yaw_rad);
  const Intrinsics k = Intrinsics::fromConfig(camera);  // validates
  const raster::PerspectiveView view(worldFromCamera(pose, camera.height_m), k, kNearM);
  Scratch& scratch = threadScratch();
  impl_->rasterize(view, scratch);
  allocate(out.rgb, k.height, k.width, CV_8UC3);
  allocate(out.depth, k.height, k.width, CV_32FC1);
  allocate(out.instances, k.height, k.width, CV_32SC1);
  raster::shadeFrame(impl_->rs, impl_->config.cull_back_faces, view,
                     {scratch.key.data(), scratch.tri.data(), scratch.cls.data()}, static_cast<float>(camera.max_depth_m),
                     out);
}

Observation Renderer::renderTopDown(double x_min, double z_min, double x_max, double z_max, double metres_per_pixel,
                                    double max_height_m) const {
  require(std::isfinite(x_min) && std::isfinite(z_min) && std::isfinite(x_max) && std::isfinite(z_max) &&
              x_max > x_min && z_max > z_min,
          "Renderer::renderTopDown: box [{}, {}] x [{}, {}]: expected finite with min < max", x_min, x_max, z_min,
          z_max);
  require(std::isfinite(metres_per_pixel) && metres_per_pixel > 0,
          "Renderer::renderTopDown: metres_per_pixel = {}: expected > 0", metres_per_pixel);
  require(std::isfinite(max_height_m), "Renderer::renderTopDown: max_height_m = {}: expected finite", max_height_m);
  const double cols = std::ceil((x_max - x_min) / metres_per_pixel), rows = std::ceil((z_max - z_min) / metres_per_pixel);
  require(cols <= kMaxTopDownSide && rows <= kMaxTopDownSide,
          "Renderer::renderTopDown: {} x {} pixels: expected at most {} per side (raise metres_per_pixel)", cols, rows,
          kMaxTopDownSide);
  const raster::TopDownView view(static_cast<float>(x_min), static_cast<float>(z_min),
                                 static_cast<float>(metres_per_pixel), static_cast<float>(max_height_m),
                                 static_cast<int>(cols), static_cast<int>(rows));
  Scratch& scratch = threadScratch();
  impl_->rasterize(view, scratch);
  Observation out;
  out.rgb.create(view.height, view.width, CV_8UC3);
  out.depth.create(view.height, view.width, CV_32FC1);
  out.instances.create(view.height, view.width, CV_32SC1);
  const Impl& im = *impl_;
  for (int r = 0; r < view.height; ++r) {
    auto* rgb = out.rgb.ptr<std::uint8_t>(r);
    auto* depth = out.depth.ptr<float>(r);
    auto* ids = out.instances.ptr<std::int32_t>(r);
    for (int c = 0; c < view.width; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * view.width + c;
      if (scratch.tri[i] < 0) {
        rgb[3 * c] = rgb[3 * c + 1] = rgb[3 * c + 2] = 0;
        depth[c] = 0.0f;
        ids[c] = 0;
        continue;
      }
      const Tri& t = raster::triOfValue(im.rs, scratch.tri[i]);
      const Vec3f p = view.worldPoint(c, r, scratch.key[i]);
      const auto col = im.rs.color(t, p, t.n.y() > 0.0f);
      for (int ch = 0; ch < 3; ++ch) rgb[3 * c + ch] = static_cast<std::uint8_t>(std::min(col[ch], 255.0f) + 0.5f);
      depth[c] = p.y();
      ids[c] = im.rs.insts[t.inst].id;
    }
  }
  return out;
}

}  // namespace tango::sim
