// Palettes for procedural house textures: each category gets plausible colours and a
// pattern kind; every instance draws its own colours and noise seed, so no two
// instances look alike and each has enough contrast for local features.
#include <algorithm>
#include <cmath>

#include "sim/house_parts.hpp"

namespace tango::sim::house {

namespace {

using Kind = SurfaceTexture::Kind;

std::array<std::uint8_t, 3> hsv(double h, double s, double v) {
  h = h - std::floor(h);
  const double c = v * s, x = c * (1 - std::abs(std::fmod(h * 6, 2.0) - 1)), m = v - c;
  double r = 0, g = 0, b = 0;
  const int sector = static_cast<int>(h * 6) % 6;
  if (sector == 0) r = c, g = x;
  if (sector == 1) r = x, g = c;
  if (sector == 2) g = c, b = x;
  if (sector == 3) g = x, b = c;
  if (sector == 4) r = x, b = c;
  if (sector == 5) r = c, b = x;
  auto q = [&](double u) { return static_cast<std::uint8_t>(std::clamp((u + m) * 255.0 + 0.5, 0.0, 255.0)); };
  return {q(r), q(g), q(b)};
}

struct Palette {
  Kind kinds[3];       // one drawn at random
  double hue_lo, hue_hi, sat_lo, sat_hi, val_lo, val_hi;
  double accent_val;   // accent value as a fraction of the base value
  double accent_hue;   // accent hue offset
  double scale_lo, scale_hi;
};

const Palette& paletteFor(const std::string& category) {
  static const Palette kWood{{Kind::kWood, Kind::kWood, Kind::kNoise}, 0.05, 0.11, 0.4, 0.7, 0.45, 0.8, 0.6, 0.0, 0.15, 0.4};
  static const Palette kFloor{{Kind::kWood, Kind::kChecker, Kind::kNoise}, 0.04, 0.14, 0.2, 0.6, 0.45, 0.8, 0.6, 0.0, 0.25, 0.5};
  static const Palette kWall{{Kind::kNoise, Kind::kNoise, Kind::kStripes}, 0.0, 1.0, 0.08, 0.3, 0.75, 0.95, 0.62, 0.03, 0.15, 0.4};
  static const Palette kCeiling{{Kind::kNoise, Kind::kNoise, Kind::kNoise}, 0.0, 1.0, 0.0, 0.08, 0.85, 0.97, 0.75, 0.0, 0.3, 0.5};
  static const Palette kFabric{{Kind::kNoise, Kind::kSpots, Kind::kStripes}, 0.0, 1.0, 0.35, 0.75, 0.35, 0.8, 0.55, 0.08, 0.1, 0.3};
  static const Palette kBed{{Kind::kChecker, Kind::kStripes, Kind::kSpots}, 0.0, 1.0, 0.2, 0.6, 0.6, 0.95, 0.6, 0.15, 0.15, 0.35};
  static const Palette kCeramic{{Kind::kNoise, Kind::kNoise, Kind::kSpots}, 0.5, 0.65, 0.0, 0.12, 0.82, 0.97, 0.72, 0.0, 0.15, 0.3};
  static const Palette kScreen{{Kind::kNoise, Kind::kStripes, Kind::kSpots}, 0.5, 0.75, 0.3, 0.7, 0.12, 0.3, 3.0, 0.1, 0.08, 0.2};
  static const Palette kPlant{{Kind::kSpots, Kind::kSpots, Kind::kNoise}, 0.22, 0.36, 0.5, 0.85, 0.3, 0.6, 1.6, 0.04, 0.06, 0.15};
  static const Palette kPot{{Kind::kNoise, Kind::kStripes, Kind::kNoise}, 0.02, 0.08, 0.5, 0.75, 0.45, 0.75, 0.6, 0.0, 0.1, 0.2};
  static const Palette kArt{{Kind::kChecker, Kind::kSpots, Kind::kStripes}, 0.0, 1.0, 0.5, 0.95, 0.5, 0.95, 0.35, 0.45, 0.05, 0.15};
  static const Palette kWindow{{Kind::kStripes, Kind::kStripes, Kind::kNoise}, 0.52, 0.62, 0.15, 0.4, 0.8, 0.97, 0.7, 0.0, 0.04, 0.08};
  static const Palette kRug{{Kind::kChecker, Kind::kStripes, Kind::kSpots}, 0.0, 1.0, 0.45, 0.85, 0.35, 0.75, 0.45, 0.3, 0.15, 0.4};
  static const Palette kPainted{{Kind::kNoise, Kind::kNoise, Kind::kStripes}, 0.0, 1.0, 0.1, 0.5, 0.55, 0.9, 0.65, 0.05, 0.1, 0.3};
  static const Palette kMetal{{Kind::kNoise, Kind::kNoise, Kind::kStripes}, 0.55, 0.6, 0.0, 0.1, 0.55, 0.85, 0.6, 0.0, 0.1, 0.3};
  if (category == "floor") return kFloor;
  if (category == "wall") return kWall;
  if (category == "ceiling") return kCeiling;
  if (category == "sofa" || category == "chair") return kFabric;
  if (category == "bed") return kBed;
  if (category == "toilet" || category == "sink" || category == "bathtub") return kCeramic;
  if (category == "tv_monitor") return kScreen;
  if (category == "plant") return kPlant;
  if (category == "pot") return kPot;
  if (category == "picture") return kArt;
  if (category == "window") return kWindow;
  if (category == "rug") return kRug;
  if (category == "refrigerator" || category == "lamp") return kMetal;
  if (category == "cabinet" || category == "counter") return kPainted;
  return kWood;  // table, shelf, door frame, ...
}

}  // namespace

SurfaceTexture categoryTexture(Rng& rng, const std::string& category) {
  const Palette& p = paletteFor(category);
  SurfaceTexture t;
  t.kind = p.kinds[rng.uniformInt(0, 2)];
  const double h = rng.uniform(p.hue_lo, p.hue_hi), s = rng.uniform(p.sat_lo, p.sat_hi);
  const double v = rng.uniform(p.val_lo, p.val_hi);
  t.base = hsv(h, s, v);
  t.accent = hsv(h + p.accent_hue * (rng.chance(0.5) ? 1 : -1), std::min(1.0, s * 1.1),
                 std::clamp(v * p.accent_val, 0.05, 1.0));
  t.scale_m = static_cast<float>(rng.uniform(p.scale_lo, p.scale_hi));
  t.seed = rng.bits();
  return t;
}

}  // namespace tango::sim::house
