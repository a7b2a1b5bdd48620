#pragma once
// The renderer's inner shading loop for procedural textures (internal; tested through
// sim::Renderer): one span of a row that sees a single triangle, shaded in chunks as
// structure-of-arrays loops the compiler vectorizes (coordinates, texel indices,
// pattern, colour); only the two noise-table gathers per pixel are scalar (or AVX2
// gathers in the AVX2 clone).
#include <algorithm>
#include <cstdint>

#include "sim/raster.hpp"
#include "sim/render_scene.hpp"
#include "sim/texture.hpp"

namespace tango::sim::raster {

// Per-span constants of a procedural texture: texture coordinates s, t are affine in
// the column along the ray (s = os + z (rs + dus c)), colour = base + pattern * delta,
// both shaded (multiplied by the triangle's shade).
struct SpanConstants {
  float os, rs, dus, ot, rt, dut;
  float base[3], delta[3];  // kPerPixelShade: unshaded
  std::int32_t id;
  float max_depth;
  // kPerPixelShade: the shade of column c is classes[cls[c]].shade (spans over the shade
  // classes of one instance and texture plane: dense meshes change class every few pixels).
  const std::int32_t* cls = nullptr;
  const ShadeClass* classes = nullptr;
};

template <SurfaceTexture::Kind K, bool kPerPixelShade>
TANGO_SIMD_CLONES inline void shadeProceduralSpan(const PreparedTexture& tex, const SpanConstants& k, const float* key,
                                                  int c0, int c1, std::uint8_t* rgb, float* depth, std::int32_t* ids) {
  constexpr int kChunk = 64;
  constexpr int kMask = kNoiseTableSize - 1;
  alignas(32) float ss[kChunk], ts[kChunk], ns[kChunk], fs[kChunk];
  alignas(32) std::int32_t fine[kChunk], coarse[kChunk];
  alignas(32) std::int32_t col[3][kChunk];
  const float* table = tex.table;
  for (int b = c0; b < c1; b += kChunk) {
    const int n = std::min(kChunk, c1 - b);
    for (int i = 0; i < n; ++i) {
      const float z = 1.0f / key[b + i];
      const float fc = static_cast<float>(b + i);
      const float s = k.os + z * (k.rs + k.dus * fc);
      const float t = k.ot + z * (k.rt + k.dut * fc);
      ss[i] = s;
      ts[i] = t;
      const bool in_range = z <= k.max_depth;
      depth[b + i] = in_range ? z : 0.0f;
      ids[b + i] = in_range ? k.id : 0;
      const int i0 = static_cast<int>(s * tex.fine_texels_per_m + tex.offset_s) & kMask;
      const int j0 = static_cast<int>(t * tex.fine_texels_per_m + tex.offset_t) & kMask;
      const int i1 = static_cast<int>(t * tex.coarse_texels_per_m + tex.offset_s2) & kMask;
      const int j1 = static_cast<int>(s * tex.coarse_texels_per_m + tex.offset_t2) & kMask;
      fine[i] = j0 * kNoiseTableSize + i0;
      coarse[i] = j1 * kNoiseTableSize + i1;
    }
    for (int i = 0; i < n; ++i) ns[i] = 0.55f * table[fine[i]] + 0.45f * table[coarse[i]];
    // Plain noise is its own pattern: no copy (which compiles to a slow-starting rep movs).
    const float* pattern = ns;
    if constexpr (K != SurfaceTexture::Kind::kNoise) {
      for (int i = 0; i < n; ++i) fs[i] = texturePatternFromNoise<K>(tex, ns[i], ss[i], ts[i]);
      pattern = fs;
    }
    if constexpr (kPerPixelShade) {  // the products the uniform case makes once per span
      alignas(32) float shade[kChunk];
      for (int i = 0; i < n; ++i) shade[i] = k.classes[k.cls[b + i]].shade;
      for (int ch = 0; ch < 3; ++ch)
        for (int i = 0; i < n; ++i) {
          const std::int32_t v =
              static_cast<std::int32_t>(k.base[ch] * shade[i] + pattern[i] * (k.delta[ch] * shade[i]) + 0.5f);
          col[ch][i] = v < 255 ? v : 255;
        }
    } else {
      for (int ch = 0; ch < 3; ++ch)
        for (int i = 0; i < n; ++i) {  // clamp as integers: float min/max would branch here
          const std::int32_t v = static_cast<std::int32_t>(k.base[ch] + pattern[i] * k.delta[ch] + 0.5f);
          col[ch][i] = v < 255 ? v : 255;
        }
    }
    std::uint8_t* out = rgb + 3 * b;
    for (int i = 0; i < n; ++i) {
      out[3 * i] = static_cast<std::uint8_t>(col[0][i]);
      out[3 * i + 1] = static_cast<std::uint8_t>(col[1][i]);
      out[3 * i + 2] = static_cast<std::uint8_t>(col[2][i]);
    }
  }
}

}  // namespace tango::sim::raster
