#pragma once
// Procedural surface colours (SurfaceTexture) as functions of a point on a surface.
// A surface is parametrised by the two world axes most parallel to it (tri-planar,
// chosen per triangle by the renderer), so a texture looks the same from every
// viewpoint and features (SIFT, ORB) match across nearby views.
//
// The noise is a fixed, tileable 256 x 256 multi-octave value-noise table (built once
// from a hash, deterministic) sampled twice per point at two scales with per-seed
// offsets: cheap enough for the renderer's per-pixel shading.
#include <array>
#include <cmath>
#include <cstdint>

#include "sim/scene.hpp"

namespace tango::sim {

// A SurfaceTexture with its parameters converted for fast evaluation.
struct PreparedTexture {
  SurfaceTexture::Kind kind = SurfaceTexture::Kind::kNoise;
  std::array<float, 3> base{};    // RGB 0..255
  std::array<float, 3> delta{};   // accent - base
  float inv_scale = 5.0f;         // 1 / scale_m
  float fine_texels_per_m = 100;  // noise texels per metre, fine octave group
  float coarse_texels_per_m = 30; // coarse octave group
  float offset_s = 0, offset_t = 0, offset_s2 = 0, offset_t2 = 0;  // texels, from the seed
  const float* table = nullptr;   // noiseTable()
};

constexpr int kNoiseTableSize = 256;  // texels per side, power of two
// The shared noise table, kNoiseTableSize² values in [0, 1], row-major.
const float* noiseTable();

PreparedTexture prepareTexture(const SurfaceTexture& texture);

// Noise value in [0, 1] of `tex` at surface coordinates (s, t), metres.
inline float textureNoise(const PreparedTexture& tex, float s, float t) {
  constexpr int kMask = kNoiseTableSize - 1;
  // Nearest texel; offsets keep the arguments positive for any house-sized coordinate.
  const int i0 = static_cast<int>(s * tex.fine_texels_per_m + tex.offset_s) & kMask;
  const int j0 = static_cast<int>(t * tex.fine_texels_per_m + tex.offset_t) & kMask;
  const int i1 = static_cast<int>(t * tex.coarse_texels_per_m + tex.offset_s2) & kMask;  // swapped axes
  const int j1 = static_cast<int>(s * tex.coarse_texels_per_m + tex.offset_t2) & kMask;
  return 0.55f * tex.table[j0 * kNoiseTableSize + i0] + 0.45f * tex.table[j1 * kNoiseTableSize + i1];
}

// Pattern weight in [0, 1] (0 = base colour, 1 = accent) at (s, t), for a kind known
// at compile time (the renderer's span loops) or at run time.
// The pattern given the noise value n = textureNoise(tex, s, t).
template <SurfaceTexture::Kind K>
inline float texturePatternFromNoise(const PreparedTexture& tex, float n, float s, float t) {
  using Kind = SurfaceTexture::Kind;
  // Branch-free forms (abs, integer parity) so the renderer's span loops vectorize.
  auto frac = [](float x) { return x - static_cast<float>(static_cast<int>(x + 4096.0f) - 4096); };
  auto clamp01 = [](float x) { return 0.5f * (std::abs(x) - std::abs(x - 1.0f) + 1.0f); };
  if constexpr (K == Kind::kStripes) {
    const int half_periods = static_cast<int>(2.0f * s * tex.inv_scale + 8192.0f);
    return 0.55f * static_cast<float>(1 - (half_periods & 1)) + 0.45f * n;
  } else if constexpr (K == Kind::kChecker) {
    const int a = static_cast<int>(s * tex.inv_scale + 4096.0f) + static_cast<int>(t * tex.inv_scale + 4096.0f);
    return 0.5f * static_cast<float>(a & 1) + 0.5f * n;
  } else if constexpr (K == Kind::kWood) {
    const float ring = frac(t * tex.inv_scale + 3.0f * n);
    return 0.35f * n + 0.65f * (1.0f - std::abs(2.0f * ring - 1.0f));
  } else if constexpr (K == Kind::kSpots) {
    const float spot = clamp01((n - 0.5f) * 6.0f);
    return spot + 0.25f * n * (1.0f - spot);
  } else {
    return n;
  }
}

template <SurfaceTexture::Kind K>
inline float texturePatternOf(const PreparedTexture& tex, float s, float t) {
  return texturePatternFromNoise<K>(tex, textureNoise(tex, s, t), s, t);
}

inline float texturePattern(const PreparedTexture& tex, float s, float t) {
  using Kind = SurfaceTexture::Kind;
  switch (tex.kind) {
    case Kind::kStripes: return texturePatternOf<Kind::kStripes>(tex, s, t);
    case Kind::kChecker: return texturePatternOf<Kind::kChecker>(tex, s, t);
    case Kind::kWood: return texturePatternOf<Kind::kWood>(tex, s, t);
    case Kind::kSpots: return texturePatternOf<Kind::kSpots>(tex, s, t);
    default: return texturePatternOf<Kind::kNoise>(tex, s, t);
  }
}

// RGB (0..255, unshaded) of `tex` at (s, t); kVertexColor/kImage kinds give `base`.
inline std::array<float, 3> textureColor(const PreparedTexture& tex, float s, float t) {
  const float f = texturePattern(tex, s, t);
  return {tex.base[0] + f * tex.delta[0], tex.base[1] + f * tex.delta[1], tex.base[2] + f * tex.delta[2]};
}

}  // namespace tango::sim
