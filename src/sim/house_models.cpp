// Furniture models: each kind as a few boxes in its footprint's local frame (u across
// the front, w from the back, y up), sizes drawn per kind.
#include "sim/house_models.hpp"

#include <algorithm>

namespace tango::sim::house {

void Frame::box(SceneBuilder& b, std::uint32_t id, double u0, double u1, double w0, double w1, double y0,
              double y1) const {
  double x0, x1, z0, z1;
  switch (facing) {
    case 0: x0 = fp.x0 + u0, x1 = fp.x0 + u1, z0 = fp.z0 + w0, z1 = fp.z0 + w1; break;
    case 1: x0 = fp.x1 - u1, x1 = fp.x1 - u0, z0 = fp.z1 - w1, z1 = fp.z1 - w0; break;
    case 2: x0 = fp.x0 + w0, x1 = fp.x0 + w1, z0 = fp.z1 - u1, z1 = fp.z1 - u0; break;
    default: x0 = fp.x1 - w1, x1 = fp.x1 - w0, z0 = fp.z0 + u0, z1 = fp.z0 + u1; break;
  }
  // A box is hollow to a navmesh voxelizer: one taller than the agent would hold a
  // walkable island inside. An internal face at 1 m closes it.
  const double split = y1 - y0 > 1.4 ? y0 + 1.0 : y1;
  b.addBox(id, Vec3f(static_cast<float>(x0), static_cast<float>(y0), static_cast<float>(z0)),
           Vec3f(static_cast<float>(x1), static_cast<float>(split), static_cast<float>(z1)),
           y0 <= 0.0 ? BoxFaces::kNoBottom : BoxFaces::kAll);
  if (split < y1)
    b.addBox(id, Vec3f(static_cast<float>(x0), static_cast<float>(split), static_cast<float>(z0)),
             Vec3f(static_cast<float>(x1), static_cast<float>(y1), static_cast<float>(z1)), BoxFaces::kNoBottom);
}

Size drawSize(Rng& r, Item item) {
  switch (item) {
    case Item::kBed: return r.chance(0.3) ? Size{r.uniform(0.9, 1.0), 2.0, 0.52} : Size{r.uniform(1.4, 1.8), r.uniform(1.95, 2.1), 0.52};
    case Item::kNightstand: return {0.45, 0.4, 0.55};
    case Item::kWardrobe: return {r.uniform(0.9, 1.5), 0.6, r.uniform(1.9, 2.1)};
    case Item::kSofa: return {r.uniform(1.6, 2.2), r.uniform(0.85, 0.95), 0.85};
    case Item::kTvStand: return {r.uniform(1.2, 1.7), 0.42, 0.5};
    case Item::kCoffeeTable: return {r.uniform(0.9, 1.2), r.uniform(0.5, 0.65), 0.45};
    case Item::kArmchair: return {r.uniform(0.75, 0.9), r.uniform(0.75, 0.85), 0.85};
    case Item::kDiningTable: return {r.uniform(1.2, 1.7), r.uniform(0.8, 0.95), 0.75};
    case Item::kDesk: return {r.uniform(1.0, 1.4), r.uniform(0.6, 0.7), 0.75};
    case Item::kShelf: return {r.uniform(0.8, 1.2), r.uniform(0.3, 0.36), r.uniform(1.5, 2.0)};
    case Item::kPlant: return {r.uniform(0.35, 0.5), r.uniform(0.35, 0.5), r.uniform(0.6, 1.4)};
    case Item::kLamp: return {0.36, 0.36, r.uniform(1.45, 1.7)};
    case Item::kToilet: return {0.42, 0.68, 0.8};
    case Item::kSink: return {r.uniform(0.6, 0.9), 0.5, 0.85};
    case Item::kBathtub: return {r.uniform(1.5, 1.7), 0.72, 0.55};
    case Item::kCounter: return {r.uniform(1.2, 2.2), 0.6, 0.9};
    case Item::kFridge: return {0.7, 0.68, r.uniform(1.7, 1.9)};
    case Item::kCabinet: return {r.uniform(0.6, 1.2), r.uniform(0.4, 0.5), r.uniform(0.8, 1.2)};
    case Item::kChair: return {0.45, 0.48, r.uniform(0.85, 0.95)};
  }
  return {0.5, 0.5, 0.5};
}


void buildModel(SceneBuilder& b, Rng& rng, Item item, const Frame& f, const Size& s,
                const std::function<std::uint32_t(const std::string&)>& instance) {
  const double W = f.width(), D = f.depth(), H = s.h;
  auto legs = [&](std::uint32_t id, double top, double leg) {
    for (const double u : {0.03, W - 0.03 - leg})
      for (const double w : {0.03, D - 0.03 - leg}) f.box(b, id, u, u + leg, w, w + leg, 0.0, top);
  };
  switch (item) {
    case Item::kBed: {
      const auto id = instance("bed");
      f.box(b, id, 0, W, 0, D, 0, 0.3);
      f.box(b, id, 0.03, W - 0.03, 0.06, D - 0.03, 0.3, H);
      f.box(b, id, 0, W, 0, 0.06, 0.3, 1.0);  // headboard
      const double pw = W > 1.2 ? W / 2 - 0.12 : W - 0.2;
      for (double u = 0.1; u + pw <= W - 0.09; u += pw + 0.04) f.box(b, id, u, u + pw, 0.1, 0.45, H, H + 0.1);
      break;
    }
    case Item::kSofa:
    case Item::kArmchair: {
      const auto id = instance(item == Item::kSofa ? "sofa" : "chair");
      f.box(b, id, 0, W, 0, D, 0, 0.42);
      f.box(b, id, 0, W, 0, 0.2, 0.42, H);
      f.box(b, id, 0, 0.15, 0.2, D, 0.42, 0.62);
      f.box(b, id, W - 0.15, W, 0.2, D, 0.42, 0.62);
      break;
    }
    case Item::kChair: {
      const auto id = instance("chair");
      legs(id, 0.41, 0.04);
      f.box(b, id, 0, W, 0, D, 0.41, 0.46);
      f.box(b, id, 0.02, W - 0.02, 0, 0.05, 0.46, H);
      break;
    }
    case Item::kCoffeeTable:
    case Item::kDiningTable:
    case Item::kDesk: {
      const auto id = instance("table");
      legs(id, H - 0.04, 0.05);
      f.box(b, id, 0, W, 0, D, H - 0.04, H);
      if (item == Item::kDesk) {
        const auto tv = instance("tv_monitor");
        f.box(b, tv, W / 2 - 0.08, W / 2 + 0.08, 0.1, 0.2, H, H + 0.1);
        f.box(b, tv, W / 2 - 0.3, W / 2 + 0.3, 0.12, 0.16, H + 0.1, H + 0.45);
      }
      break;
    }
    case Item::kTvStand: {
      f.box(b, instance("cabinet"), 0, W, 0, D, 0, H);
      const auto tv = instance("tv_monitor");
      const double tw = std::min(W - 0.1, rng.uniform(0.9, 1.3)), th = tw * 0.58;
      f.box(b, tv, W / 2 - 0.15, W / 2 + 0.15, 0.08, 0.28, H, H + 0.05);
      f.box(b, tv, W / 2 - tw / 2, W / 2 + tw / 2, 0.15, 0.21, H + 0.05, H + 0.05 + th);
      break;
    }
    case Item::kNightstand:
    case Item::kWardrobe:
    case Item::kCabinet: {
      const auto id = instance("cabinet");
      f.box(b, id, 0, W, 0, D - 0.015, 0, H);
      const double half = W > 0.6 ? W / 2 : W;
      for (double u = 0.02; u + half - 0.04 <= W; u += half) f.box(b, id, u, u + half - 0.04, D - 0.015, D, 0.06, H - 0.05);
      break;
    }
    case Item::kShelf: {
      const auto id = instance("shelf");
      f.box(b, id, 0, 0.03, 0, D, 0, H);
      f.box(b, id, W - 0.03, W, 0, D, 0, H);
      f.box(b, id, 0.03, W - 0.03, 0, 0.02, 0, H);
      const int boards = std::max(3, static_cast<int>(H / 0.38));
      const auto books = instance("book");
      for (int k = 0; k < boards; ++k) {
        const double y = 0.05 + k * (H - 0.08) / (boards - 1);
        f.box(b, id, 0.03, W - 0.03, 0.02, D, y, y + 0.025);
        if (k == boards - 1) break;
        double u = 0.05;
        while (u < W - 0.15) {
          const double bw = rng.uniform(0.03, 0.07), bh = rng.uniform(0.18, 0.3);
          if (rng.chance(0.8)) f.box(b, books, u, u + bw, 0.04, D - 0.04, y + 0.025, y + 0.025 + bh);
          u += bw + rng.uniform(0.0, 0.05);
        }
      }
      break;
    }
    case Item::kPlant: {
      const double pot_h = std::min(0.35, 0.35 * H);
      f.box(b, instance("pot"), 0.1 * W, 0.9 * W, 0.1 * D, 0.9 * D, 0, pot_h);
      const auto id = instance("plant");
      f.box(b, id, 0, W, 0, D, pot_h, pot_h + 0.6 * (H - pot_h));
      f.box(b, id, 0.15 * W, 0.85 * W, 0.15 * D, 0.85 * D, pot_h + 0.6 * (H - pot_h), H);
      break;
    }
    case Item::kLamp: {
      const auto id = instance("lamp");
      f.box(b, id, W / 2 - 0.15, W / 2 + 0.15, D / 2 - 0.15, D / 2 + 0.15, 0, 0.03);
      f.box(b, id, W / 2 - 0.015, W / 2 + 0.015, D / 2 - 0.015, D / 2 + 0.015, 0.03, H - 0.3);
      f.box(b, id, 0, W, 0, D, H - 0.35, H);
      break;
    }
    case Item::kToilet: {
      const auto id = instance("toilet");
      f.box(b, id, 0.04, W - 0.04, 0.2, D, 0, 0.4);
      f.box(b, id, 0, W, 0, 0.2, 0, H);
      f.box(b, id, 0.05, W - 0.05, 0.22, D - 0.01, 0.4, 0.43);
      break;
    }
    case Item::kSink:
    case Item::kBathtub: {
      const bool sink = item == Item::kSink;
      const auto id = instance(sink ? "sink" : "bathtub");
      const double bottom = sink ? 0.72 : 0.15, rim = sink ? 0.06 : 0.08;
      f.box(b, id, 0, W, 0, D, 0, bottom);
      f.box(b, id, 0, W, 0, sink ? 0.12 : rim, bottom, H);
      f.box(b, id, 0, W, D - rim, D, bottom, H);
      f.box(b, id, 0, rim, sink ? 0.12 : rim, D - rim, bottom, H);
      f.box(b, id, W - rim, W, sink ? 0.12 : rim, D - rim, bottom, H);
      if (sink) f.box(b, id, W / 2 - 0.02, W / 2 + 0.02, 0.03, 0.15, H, H + 0.15);
      break;
    }
    case Item::kCounter: {
      const auto id = instance("counter");
      f.box(b, id, 0, W, 0, D - 0.03, 0, H - 0.04);
      f.box(b, id, 0, W, 0, D, H - 0.04, H);
      break;
    }
    case Item::kFridge: {
      const auto id = instance("refrigerator");
      f.box(b, id, 0, W, 0, D - 0.02, 0, H);
      f.box(b, id, 0.02, W - 0.02, D - 0.02, D, 0.02, 0.6 * H - 0.01);
      f.box(b, id, 0.02, W - 0.02, D - 0.02, D, 0.6 * H + 0.01, H - 0.02);
      break;
    }
  }
}

}  // namespace tango::sim::house
