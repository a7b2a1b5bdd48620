#include "sim/texture.hpp"

#include <algorithm>
#include <vector>

namespace tango::sim {

namespace {

std::uint32_t hash32(std::uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return x;
}

float hashUnit(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  return static_cast<float>(hash32(a * 0x9E3779B1U ^ hash32(b + 0x632BE5ABU * c)) >> 8) * (1.0f / 16777216.0f);
}

// Tileable value noise with `period` lattice cells across the table, smoothstep blend.
float valueNoise(int x, int y, int period, std::uint32_t octave) {
  const float cell = static_cast<float>(kNoiseTableSize) / static_cast<float>(period);
  const float fx = static_cast<float>(x) / cell, fy = static_cast<float>(y) / cell;
  const int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
  const float tx = fx - static_cast<float>(x0), ty = fy - static_cast<float>(y0);
  const float sx = tx * tx * (3 - 2 * tx), sy = ty * ty * (3 - 2 * ty);
  auto lattice = [&](int i, int j) {
    return hashUnit(static_cast<std::uint32_t>(i % period), static_cast<std::uint32_t>(j % period), octave);
  };
  const float a = lattice(x0, y0), b = lattice(x0 + 1, y0), c = lattice(x0, y0 + 1), d = lattice(x0 + 1, y0 + 1);
  return (a + (b - a) * sx) * (1 - sy) + (c + (d - c) * sx) * sy;
}

std::vector<float> buildNoiseTable() {
  // Octaves of 64 .. 4 texels: blobs from large to fine, normalised to [0, 1].
  constexpr int kPeriods[] = {4, 8, 16, 32, 64};
  constexpr float kAmplitudes[] = {0.24f, 0.21f, 0.19f, 0.18f, 0.18f};
  std::vector<float> table(static_cast<std::size_t>(kNoiseTableSize) * kNoiseTableSize);
  for (int y = 0; y < kNoiseTableSize; ++y)
    for (int x = 0; x < kNoiseTableSize; ++x) {
      float v = 0;
      for (int o = 0; o < 5; ++o) v += kAmplitudes[o] * valueNoise(x, y, kPeriods[o], static_cast<std::uint32_t>(o));
      table[static_cast<std::size_t>(y) * kNoiseTableSize + x] = v;
    }
  // Histogram equalisation (rank / count): uniform values in [0, 1], so every texture
  // spans its full base..accent contrast.
  std::vector<std::uint32_t> order(table.size());
  for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return table[a] < table[b]; });
  std::vector<float> equalised(table.size());
  for (std::size_t rank = 0; rank < order.size(); ++rank)
    equalised[order[rank]] = static_cast<float>(rank) / static_cast<float>(order.size() - 1);
  return equalised;
}

}  // namespace

const float* noiseTable() {
  static const std::vector<float> table = buildNoiseTable();
  return table.data();
}

PreparedTexture prepareTexture(const SurfaceTexture& texture) {
  PreparedTexture p;
  p.kind = texture.kind;
  for (int c = 0; c < 3; ++c) {
    p.base[c] = texture.base[c];
    p.delta[c] = static_cast<float>(texture.accent[c]) - static_cast<float>(texture.base[c]);
  }
  const float scale = std::clamp(texture.scale_m, 0.01f, 100.0f);
  p.inv_scale = 1.0f / scale;
  // Fine texels of scale/20 (1 cm for the default 0.2 m): features of 4 .. 64 texels.
  p.fine_texels_per_m = 20.0f / scale;
  p.coarse_texels_per_m = 6.0f / scale;
  // Offsets (texels) put each seed on its own part of the table; the large constant
  // keeps (coordinate * texels + offset) positive for coordinates down to -100 * scale.
  const float base_offset = 2000.0f * kNoiseTableSize / 1.0f;
  const std::uint32_t h = hash32(texture.seed + 0x51ED270BU);
  p.offset_s = base_offset + static_cast<float>(h & 255U);
  p.offset_t = base_offset + static_cast<float>((h >> 8) & 255U);
  p.offset_s2 = base_offset + static_cast<float>((h >> 16) & 255U);
  p.offset_t2 = base_offset + static_cast<float>((h >> 24) & 255U);
  p.table = noiseTable();
  return p;
}

}  // namespace tango::sim
