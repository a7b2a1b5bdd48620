// Deferred z-buffer rasterizer. Pass 1 rasterizes every visible triangle into a "key"
// buffer (a value affine in screen space that grows towards the viewer: 1/z for the
// pinhole camera, height for the top-down view) and a triangle-index buffer, by
// scanline spans from edge functions. Depth comes from the triangle's plane, not from
// interpolated vertex values, so it is exact for planes however they are clipped.
// Pass 2 shades each pixel once from the world point it sees, span by span (runs of
// one triangle along a row; span_shading.hpp). Instances are culled by their boxes
// against the frustum and, for pinhole views, against a coarse tile buffer filled by
// the objects around the camera (its room), which hides most of the other rooms.
#include "sim/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "sim/raster.hpp"
#include "sim/span_shading.hpp"
#include "sim/texture.hpp"

namespace tango::sim {

namespace {

constexpr float kNearM = 0.01f;         // perspective near plane
constexpr int kMaxTopDownSide = 8192;  // pixels

struct Tri {
  std::array<std::uint32_t, 3> v{};  // into Impl::verts
  Vec3f n;                           // world unit normal of the front face
  float d = 0;                       // n · p on the plane
  std::uint32_t inst = 0;            // into Impl::insts
  std::uint32_t attr = kNoAttr;      // into Impl::attrs (vertex colours / uvs)
  float shade_front = 1, shade_back = 1;
  std::uint8_t axis = 1;             // dominant normal axis: texture plane
  static constexpr std::uint32_t kNoAttr = 0xffffffffU;
};

// Barycentric and attribute data of a triangle whose instance uses vertex attributes.
struct Attr {
  Vec3f a, d1, d2;  // barycentrics of p: b1 = d1·(p - a), b2 = d2·(p - a)
  std::array<Vec3f, 3> color;
  std::array<Vec2f, 3> uv;
};

struct Inst {
  std::uint32_t tri_begin = 0, tri_end = 0, vert_begin = 0, vert_end = 0;
  Eigen::AlignedBox3f box;
  std::int32_t id = 0;
  PreparedTexture tex;
  const cv::Mat* image = nullptr;  // kImage
};

struct Scratch {
  std::vector<float> key;
  std::vector<std::int32_t> tri;
  std::vector<Vec3f> cam;  // view-space vertices (only ranges of visible instances)
  std::vector<std::uint32_t> deferred;  // instances drawn after the occluders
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

void RenderConfig::validate() const {
  require(std::isfinite(ambient) && ambient >= 0 && ambient <= 1, "render.ambient = {}: expected in [0, 1]", ambient);
  require(std::isfinite(diffuse) && diffuse >= 0 && diffuse <= 1, "render.diffuse = {}: expected in [0, 1]", diffuse);
}

struct Renderer::Impl {
  const Scene* scene = nullptr;
  RenderConfig config;
  std::vector<Vec3f> verts;
  std::vector<Tri> tris;
  std::vector<Attr> attrs;
  std::vector<Inst> insts;

  Impl(const Scene& s, const RenderConfig& c);

  // Rasterizes the instances `view` (raster::PerspectiveView / TopDownView) can see
  // (frustum culled, then occlusion culled for the pinhole view) into scratch.
  template <class View>
  void rasterize(const View& view, Scratch& scratch) const;
  // Colour of triangle t at world point p.
  std::array<float, 3> color(const Tri& t, const Vec3f& p, bool front) const;
  // Shades pixels [c0, c1) of one row that all see triangle t (pinhole view).
  void shadeSpan(const raster::PerspectiveView& view, const Tri& t, const Vec3f& ray_row, const float* key, int c0,
                 int c1, float max_depth, std::uint8_t* rgb, float* depth, std::int32_t* ids) const;
};

Renderer::Impl::Impl(const Scene& s, const RenderConfig& c) : scene(&s), config(c) {
  config.validate();
  s.validate();
  const Vec3f light = Vec3f(0.35f, 0.85f, 0.4f).normalized();
  const float ambient = static_cast<float>(config.ambient), diffuse = static_cast<float>(config.diffuse);
  // Hemisphere light: surfaces facing the sky are brightest, walls differ by orientation.
  auto shade = [&](const Vec3f& n) { return ambient + diffuse * (0.6f + 0.4f * n.dot(light)); };
  // Group triangles (and copies of their vertices) by instance.
  std::vector<std::vector<std::uint32_t>> by_inst(s.instances.size());
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    const auto* inst = s.instance(s.triangle_instance[t]);
    by_inst[static_cast<std::size_t>(inst - s.instances.data())].push_back(static_cast<std::uint32_t>(t));
  }
  std::vector<std::uint32_t> local(s.vertices.size(), 0);
  std::vector<std::uint32_t> stamp(s.vertices.size(), 0xffffffffU);
  for (std::size_t i = 0; i < s.instances.size(); ++i) {
    const Instance& src = s.instances[i];
    Inst inst;
    inst.id = static_cast<std::int32_t>(src.id);
    inst.tex = prepareTexture(src.texture);
    if (src.texture.kind == SurfaceTexture::Kind::kImage) inst.image = &s.texture_images[src.texture.image];
    inst.tri_begin = static_cast<std::uint32_t>(tris.size());
    inst.vert_begin = static_cast<std::uint32_t>(verts.size());
    const bool needs_attr = src.texture.kind == SurfaceTexture::Kind::kVertexColor ||
                            src.texture.kind == SurfaceTexture::Kind::kImage;
    for (std::uint32_t t : by_inst[i]) {
      const auto& idx = s.triangles[t];
      const Vec3f a = s.vertices[idx[0]], b = s.vertices[idx[1]], cc = s.vertices[idx[2]];
      const Vec3f cross = (b - a).cross(cc - a);
      if (!(cross.norm() > 1e-12f)) continue;  // degenerate: never visible
      Tri tri;
      for (int k = 0; k < 3; ++k) {
        if (stamp[idx[k]] != i) {
          stamp[idx[k]] = static_cast<std::uint32_t>(i);
          local[idx[k]] = static_cast<std::uint32_t>(verts.size());
          verts.push_back(s.vertices[idx[k]]);
          inst.box.extend(s.vertices[idx[k]]);
        }
        tri.v[k] = local[idx[k]];
      }
      tri.n = cross.normalized();
      tri.d = tri.n.dot(a);
      tri.inst = static_cast<std::uint32_t>(insts.size());
      tri.shade_front = shade(tri.n);
      tri.shade_back = shade(-tri.n);
      tri.n.cwiseAbs().maxCoeff(&tri.axis);
      if (needs_attr) {
        Attr at;
        const Vec3f e1 = b - a, e2 = cc - a;
        const float e11 = e1.dot(e1), e12 = e1.dot(e2), e22 = e2.dot(e2), det = e11 * e22 - e12 * e12;
        at.a = a;
        at.d1 = (e22 * e1 - e12 * e2) / det;
        at.d2 = (e11 * e2 - e12 * e1) / det;
        for (int k = 0; k < 3; ++k) {
          if (!s.vertex_colors.empty())
            for (int ch = 0; ch < 3; ++ch) at.color[k][ch] = s.vertex_colors[idx[k]][ch];
          else
            at.color[k] = Vec3f(src.texture.base[0], src.texture.base[1], src.texture.base[2]);
          at.uv[k] = s.vertex_uvs.empty() ? Vec2f::Zero() : s.vertex_uvs[idx[k]];
        }
        tri.attr = static_cast<std::uint32_t>(attrs.size());
        attrs.push_back(at);
      }
      tris.push_back(tri);
    }
    inst.tri_end = static_cast<std::uint32_t>(tris.size());
    inst.vert_end = static_cast<std::uint32_t>(verts.size());
    insts.push_back(std::move(inst));
  }
}

std::array<float, 3> Renderer::Impl::color(const Tri& t, const Vec3f& p, bool front) const {
  const Inst& inst = insts[t.inst];
  std::array<float, 3> rgb;
  if (t.attr != Tri::kNoAttr) {
    const Attr& at = attrs[t.attr];
    const Vec3f w = p - at.a;
    const float b1 = at.d1.dot(w), b2 = at.d2.dot(w), b0 = 1.0f - b1 - b2;
    if (inst.image) {
      const Vec2f uv = b0 * at.uv[0] + b1 * at.uv[1] + b2 * at.uv[2];
      const cv::Mat& img = *inst.image;
      const float fu = uv.x() - std::floor(uv.x()), fv = uv.y() - std::floor(uv.y());
      const int c = std::min(img.cols - 1, static_cast<int>(fu * static_cast<float>(img.cols)));
      const int r = std::min(img.rows - 1, static_cast<int>(fv * static_cast<float>(img.rows)));
      const auto* px = img.ptr<std::uint8_t>(r) + 3 * c;
      rgb = {static_cast<float>(px[0]), static_cast<float>(px[1]), static_cast<float>(px[2])};
    } else {
      const Vec3f c = b0 * at.color[0] + b1 * at.color[1] + b2 * at.color[2];
      rgb = {c.x(), c.y(), c.z()};
    }
  } else {
    float s, u;
    if (t.axis == 0) {
      s = p.z(), u = p.y();
    } else if (t.axis == 1) {
      s = p.x(), u = p.z();
    } else {
      s = p.x(), u = p.y();
    }
    rgb = textureColor(inst.tex, s, u);
  }
  const float k = front ? t.shade_front : t.shade_back;
  return {rgb[0] * k, rgb[1] * k, rgb[2] * k};
}

template <class View>
void Renderer::Impl::rasterize(const View& view, Scratch& scratch) const {
  const int w = view.width, h = view.height;
  const std::size_t n = static_cast<std::size_t>(w) * h;
  scratch.key.assign(n, View::kEmptyKey);
  scratch.tri.assign(n, -1);
  if (scratch.cam.size() < verts.size()) scratch.cam.resize(verts.size());
  const bool cull = config.cull_back_faces;
  auto draw = [&](const Inst& inst) {
    for (std::uint32_t v = inst.vert_begin; v < inst.vert_end; ++v) scratch.cam[v] = view.toView(verts[v]);
    for (std::uint32_t ti = inst.tri_begin; ti < inst.tri_end; ++ti) {
      const Tri& t = tris[ti];
      const float side = view.frontSide(t.n, t.d);  // > 0: the viewer sees the front
      if (side == 0.0f || (cull && side < 0.0f)) continue;
      raster::KeyPlane plane;
      if (!view.keyPlane(t.n, t.d, plane)) continue;
      const Vec3f tri_view[3] = {scratch.cam[t.v[0]], scratch.cam[t.v[1]], scratch.cam[t.v[2]]};
      Vec2f poly[4];
      const int m = view.clipAndProject(tri_view, poly);
      if (m < 3) continue;
      raster::fillConvex(poly, m, plane, static_cast<std::int32_t>(ti), w, h, scratch.key.data(),
                         scratch.tri.data());
    }
  };
  // Pass 1: what surrounds the viewer (its room), the likely occluders. Pass 2: the
  // rest, skipping objects the coarse tile buffer proves hidden.
  scratch.deferred.clear();
  for (std::uint32_t i = 0; i < insts.size(); ++i) {
    const Inst& inst = insts[i];
    if (inst.tri_begin == inst.tri_end || !view.boxVisible(inst.box)) continue;
    if (View::kOcclusionCulling && !view.surrounds(inst.box))
      scratch.deferred.push_back(i);
    else
      draw(inst);
  }
  if (scratch.deferred.empty()) return;
  scratch.tiles.build(scratch.key.data(), w, h);
  for (std::uint32_t i : scratch.deferred) {
    int c0, r0, c1, r1;
    float max_key;
    if (view.screenBounds(insts[i].box, c0, r0, c1, r1, max_key) && scratch.tiles.hides(c0, r0, c1, r1, max_key))
      continue;
    draw(insts[i]);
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
  const float max_depth = static_cast<float>(camera.max_depth_m);
  const Impl& im = *impl_;
  for (int r = 0; r < k.height; ++r) {
    auto* rgb = out.rgb.ptr<std::uint8_t>(r);
    auto* depth = out.depth.ptr<float>(r);
    auto* ids = out.instances.ptr<std::int32_t>(r);
    const float* key = scratch.key.data() + static_cast<std::size_t>(r) * k.width;
    const std::int32_t* tri = scratch.tri.data() + static_cast<std::size_t>(r) * k.width;
    const Vec3f ray_row = view.ray0 + view.ray_dv * static_cast<float>(r);
    for (int c = 0; c < k.width;) {
      const std::int32_t t = tri[c];
      int e = c + 1;
      while (e < k.width && tri[e] == t) ++e;
      if (t < 0) {
        std::fill(rgb + 3 * c, rgb + 3 * e, std::uint8_t{0});
        std::fill(depth + c, depth + e, 0.0f);
        std::fill(ids + c, ids + e, 0);
      } else {
        im.shadeSpan(view, im.tris[static_cast<std::size_t>(t)], ray_row, key, c, e, max_depth, rgb, depth, ids);
      }
      c = e;
    }
  }
}

void Renderer::Impl::shadeSpan(const raster::PerspectiveView& view, const Tri& t, const Vec3f& ray_row,
                               const float* key, int c0, int c1, float max_depth, std::uint8_t* rgb, float* depth,
                               std::int32_t* ids) const {
  const bool front = config.cull_back_faces || view.frontSide(t.n, t.d) > 0.0f;
  const Inst& inst = insts[t.inst];
  if (t.attr != Tri::kNoAttr) {  // vertex colours / images: per pixel
    for (int c = c0; c < c1; ++c) {
      const float z = 1.0f / key[c];
      const Vec3f p = view.origin + z * (ray_row + view.ray_du * static_cast<float>(c));
      const auto col = color(t, p, front);
      for (int ch = 0; ch < 3; ++ch) rgb[3 * c + ch] = static_cast<std::uint8_t>(std::min(col[ch], 255.0f) + 0.5f);
      const bool in_range = z <= max_depth;
      depth[c] = in_range ? z : 0.0f;
      ids[c] = in_range ? inst.id : 0;
    }
    return;
  }
  // Texture plane axes (as in color()): normal x -> (z, y), y -> (x, z), z -> (x, y).
  const int as = t.axis == 0 ? 2 : 0, at = t.axis == 1 ? 2 : 1;
  const float shade = front ? t.shade_front : t.shade_back;
  raster::SpanConstants k{view.origin[as], ray_row[as], view.ray_du[as], view.origin[at], ray_row[at], view.ray_du[at],
                  {}, {}, inst.id, max_depth};
  for (int ch = 0; ch < 3; ++ch) {
    k.base[ch] = inst.tex.base[ch] * shade;
    k.delta[ch] = inst.tex.delta[ch] * shade;
  }
  using Kind = SurfaceTexture::Kind;
  switch (inst.tex.kind) {
    case Kind::kStripes: raster::shadeProceduralSpan<Kind::kStripes>(inst.tex, k, key, c0, c1, rgb, depth, ids); break;
    case Kind::kChecker: raster::shadeProceduralSpan<Kind::kChecker>(inst.tex, k, key, c0, c1, rgb, depth, ids); break;
    case Kind::kWood: raster::shadeProceduralSpan<Kind::kWood>(inst.tex, k, key, c0, c1, rgb, depth, ids); break;
    case Kind::kSpots: raster::shadeProceduralSpan<Kind::kSpots>(inst.tex, k, key, c0, c1, rgb, depth, ids); break;
    default: raster::shadeProceduralSpan<Kind::kNoise>(inst.tex, k, key, c0, c1, rgb, depth, ids); break;
  }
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
      const Tri& t = im.tris[static_cast<std::size_t>(scratch.tri[i])];
      const Vec3f p = view.worldPoint(c, r, scratch.key[i]);
      const auto col = im.color(t, p, t.n.y() > 0.0f);
      for (int ch = 0; ch < 3; ++ch) rgb[3 * c + ch] = static_cast<std::uint8_t>(std::min(col[ch], 255.0f) + 0.5f);
      depth[c] = p.y();
      ids[c] = im.insts[t.inst].id;
    }
  }
  return out;
}

}  // namespace tango::sim
