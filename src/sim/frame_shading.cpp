#include "sim/frame_shading.hpp"

#include <algorithm>

#include "sim/span_shading.hpp"

namespace tango::sim::raster {
namespace {

// shadeProceduralSpan for the texture's kind.
template <bool kPerPixelShade>
void shadeTexture(const PreparedTexture& tex, const SpanConstants& k, const float* key, int c0, int c1,
                  std::uint8_t* rgb, float* depth, std::int32_t* ids) {
  using Kind = SurfaceTexture::Kind;
  switch (tex.kind) {
    case Kind::kStripes: shadeProceduralSpan<Kind::kStripes, kPerPixelShade>(tex, k, key, c0, c1, rgb, depth, ids); break;
    case Kind::kChecker: shadeProceduralSpan<Kind::kChecker, kPerPixelShade>(tex, k, key, c0, c1, rgb, depth, ids); break;
    case Kind::kWood: shadeProceduralSpan<Kind::kWood, kPerPixelShade>(tex, k, key, c0, c1, rgb, depth, ids); break;
    case Kind::kSpots: shadeProceduralSpan<Kind::kSpots, kPerPixelShade>(tex, k, key, c0, c1, rgb, depth, ids); break;
    default: shadeProceduralSpan<Kind::kNoise, kPerPixelShade>(tex, k, key, c0, c1, rgb, depth, ids); break;
  }
}

// One row's spans: pixels [c0, c1) of the row whose ray (camera z = 1) at column 0 is ray_row.
struct RowShader {
  const RenderScene& rs;
  bool cull_back_faces;
  const PerspectiveView& view;
  float max_depth;
  Vec3f ray_row;
  const float* key;
  std::uint8_t* rgb;
  float* depth;
  std::int32_t* ids;

  // Pixels that all see triangle t.
  void triangle(const Tri& t, int c0, int c1) const {
    const bool front = cull_back_faces || view.frontSide(t.n, t.d) > 0.0f;
    if (t.attr == Tri::kNoAttr) {
      procedural(t.inst, t.axis, front ? t.shade_front : t.shade_back, nullptr, c0, c1);
      return;
    }
    const std::int32_t id = rs.insts[t.inst].id;
    for (int c = c0; c < c1; ++c) {  // vertex colours / images: per pixel
      const float z = 1.0f / key[c];
      const Vec3f p = view.origin + z * (ray_row + view.ray_du * static_cast<float>(c));
      const auto col = rs.color(t, p, front);
      for (int ch = 0; ch < 3; ++ch) rgb[3 * c + ch] = static_cast<std::uint8_t>(std::min(col[ch], 255.0f) + 0.5f);
      const bool in_range = z <= max_depth;
      depth[c] = in_range ? z : 0.0f;
      ids[c] = in_range ? id : 0;
    }
  }

  // Pixels that all see procedural triangles of one instance and texture plane axis, with
  // `shade`, or pixel by pixel that of their class in `cls` (the row's classes) if not null.
  void procedural(std::uint32_t inst_index, int axis, float shade, const std::int32_t* cls, int c0, int c1) const {
    const Inst& inst = rs.insts[inst_index];
    // Texture plane axes (as in color()): normal x -> (z, y), y -> (x, z), z -> (x, y).
    const int as = axis == 0 ? 2 : 0, at = axis == 1 ? 2 : 1;
    SpanConstants k{view.origin[as], ray_row[as], view.ray_du[as], view.origin[at], ray_row[at], view.ray_du[at],
                    {}, {}, inst.id, max_depth, cls, rs.shade_classes.data()};
    for (int ch = 0; ch < 3; ++ch) {  // per-pixel shading: unshaded
      k.base[ch] = cls ? inst.tex.base[ch] : inst.tex.base[ch] * shade;
      k.delta[ch] = cls ? inst.tex.delta[ch] : inst.tex.delta[ch] * shade;
    }
    if (cls)
      shadeTexture<true>(inst.tex, k, key, c0, c1, rgb, depth, ids);
    else
      shadeTexture<false>(inst.tex, k, key, c0, c1, rgb, depth, ids);
  }
};

}  // namespace

void shadeFrame(const RenderScene& rs, bool cull_back_faces, const PerspectiveView& view, const RasterBuffers& buffers,
                float max_depth, Observation& out) {
  const int width = view.width;
  for (int r = 0; r < view.height; ++r) {
    const std::size_t row = static_cast<std::size_t>(r) * width;
    const std::int32_t* tri = buffers.tri + row;
    const std::int32_t* cls = buffers.cls + row;
    const RowShader shader{rs, cull_back_faces, view, max_depth, view.ray0 + view.ray_dv * static_cast<float>(r),
                           buffers.key + row, out.rgb.ptr<std::uint8_t>(r), out.depth.ptr<float>(r),
                           out.instances.ptr<std::int32_t>(r)};
    for (int c = 0; c < width;) {
      const std::int32_t t = tri[c], c_cls = cls[c];
      int e = c + 1;
      if (t < 0) {
        while (e < width && tri[e] < 0) ++e;
        std::fill(shader.rgb + 3 * c, shader.rgb + 3 * e, std::uint8_t{0});
        std::fill(shader.depth + c, shader.depth + e, 0.0f);
        std::fill(shader.ids + c, shader.ids + e, 0);
      } else if (c_cls >= 0) {
        // Neighbouring procedural triangles of one shade group join the span. (Pixels
        // seeing nothing or an attribute-textured triangle have class -1.)
        const ShadeClass& sc = rs.shade_classes[static_cast<std::size_t>(c_cls)];
        bool mixed = false;
        for (; e < width && sc.sameGroup(cls[e]); ++e) mixed = mixed || cls[e] != c_cls;
        shader.procedural(sc.inst, sc.axis, sc.shade, mixed ? cls : nullptr, c, e);
      } else {
        while (e < width && tri[e] == t) ++e;
        shader.triangle(triOfValue(rs, t), c, e);
      }
      c = e;
    }
  }
}

}  // namespace tango::sim::raster
