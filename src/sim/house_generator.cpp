// Procedural house: floor plan (house_plan.cpp), per-room floor, ceiling and walls with
// doorways, door frames, furniture (house_furniture.cpp), rugs, windows and pictures.
#include "sim/house_generator.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/error.hpp"
#include "sim/house_parts.hpp"

namespace tango::sim {

using house::Door;
using house::FloorPlan;
using house::Placed;
using house::Rect;
using house::RoomType;

void HouseConfig::validate(const ConfigKey& key) const {
  require(min_rooms >= 1 && min_rooms <= 12, "{} = {}: expected in [1, 12]", key("min_rooms"), min_rooms);
  require(max_rooms >= min_rooms && max_rooms <= 12, "{} = {}: expected in [{} = {}, 12]", key("max_rooms"), max_rooms,
          key("min_rooms"), min_rooms);
  require(std::isfinite(ceiling_height_m) && ceiling_height_m >= 2.3 && ceiling_height_m <= 5.0,
          "{} = {}: expected in [2.3, 5]", key("ceiling_height_m"), ceiling_height_m);
  require(std::isfinite(door_width_m) && door_width_m >= 0.6 && door_width_m <= 1.6, "{} = {}: expected in [0.6, 1.6]",
          key("door_width_m"), door_width_m);
  require(std::isfinite(rug_probability) && rug_probability >= 0 && rug_probability <= 1, "{} = {}: expected in [0, 1]",
          key("rug_probability"), rug_probability);
  require(std::isfinite(free_standing_fraction) && free_standing_fraction >= 0 && free_standing_fraction <= 1,
          "{} = {}: expected in [0, 1]", key("free_standing_fraction"), free_standing_fraction);
}

namespace {

constexpr float kRugHeight = 0.01f;

Vec3f v3(double x, double y, double z) {
  return {static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)};
}

// Largest room: living room; smallest (3+ rooms): bathroom; the rest drawn.
std::vector<RoomType> roomTypes(house::Rng& rng, const FloorPlan& plan) {
  const std::size_t n = plan.rooms.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return plan.rooms[a].area() > plan.rooms[b].area(); });
  std::vector<RoomType> types(n, RoomType::kBedroom);
  const RoomType others[] = {RoomType::kBedroom, RoomType::kKitchen, RoomType::kOffice, RoomType::kDining};
  for (std::size_t k = 0; k < n; ++k) {
    RoomType t = others[rng.uniformInt(0, 3)];
    if (k == 0) t = RoomType::kLiving;
    if (k == 1 && n >= 4) t = RoomType::kKitchen;
    if (k == n - 1 && n >= 3) t = RoomType::kBathroom;
    types[order[k]] = t;
  }
  return types;
}

void addRoomShell(SceneBuilder& b, house::Rng& rng, const FloorPlan& plan, const Rect& room, RoomType type,
                  const HouseConfig& config, const std::string& prefix) {
  const auto floor = b.addInstance("floor", house::categoryTexture(rng, "floor"),
                                   fmt::format("{}/floor ({})", prefix, house::roomTypeName(type)));
  b.addHorizontalQuad(floor, static_cast<float>(room.x0), static_cast<float>(room.z0), static_cast<float>(room.x1),
                      static_cast<float>(room.z1), 0.0f, true);
  const auto ceiling = b.addInstance("ceiling", house::categoryTexture(rng, "ceiling"), prefix + "/ceiling");
  b.addHorizontalQuad(ceiling, static_cast<float>(room.x0), static_cast<float>(room.z0), static_cast<float>(room.x1),
                      static_cast<float>(room.z1), static_cast<float>(config.ceiling_height_m), false);
  // One instance per wall side, as scan annotations (HM3D) segment walls: a whole room's
  // walls as one instance would make "the farthest pixel of the least-cost segment"
  // (TANGO's sub-goal) jump to the far side of the room.
  const auto wall_texture = house::categoryTexture(rng, "wall");
  const double h = house::kWallThickness / 2;
  for (int side = 0; side < 4; ++side) {
    const auto wall = b.addInstance("wall", wall_texture, fmt::format("{}/wall {}", prefix, side));
    const bool horizontal = side == house::kNorth || side == house::kSouth;
    const double start = horizontal ? room.x0 : room.z0, end = horizontal ? room.x1 : room.z1;
    std::vector<WallOpening> openings;
    for (const Door& d : house::doorsOnSide(plan, room, side))
      openings.push_back({d.lo - start, d.hi - start, 0.0, house::kDoorHeight});
    const double c = side == house::kNorth   ? room.z0 + h / 2
                     : side == house::kSouth ? room.z1 - h / 2
                     : side == house::kWest  ? room.x0 + h / 2
                                             : room.x1 - h / 2;
    const Vec2f from = horizontal ? Vec2f(static_cast<float>(start), static_cast<float>(c))
                                  : Vec2f(static_cast<float>(c), static_cast<float>(start));
    const Vec2f to = horizontal ? Vec2f(static_cast<float>(end), static_cast<float>(c))
                                : Vec2f(static_cast<float>(c), static_cast<float>(end));
    b.addWall(wall, from, to, h, config.ceiling_height_m, openings);
  }
}

void addDoorFrame(SceneBuilder& b, house::Rng& rng, const Door& d, int index) {
  const auto id = b.addInstance("door frame", house::categoryTexture(rng, "door frame"), fmt::format("door{}", index));
  const double f = house::kFrameDepth / 2, w = house::kFrameWidth, top = house::kDoorHeight;
  auto box = [&](double a0, double a1, double y0, double y1) {
    if (d.along_x)
      b.addBox(id, v3(a0, y0, d.line - f), v3(a1, y1, d.line + f), y0 == 0 ? BoxFaces::kNoBottom : BoxFaces::kAll);
    else
      b.addBox(id, v3(d.line - f, y0, a0), v3(d.line + f, y1, a1), y0 == 0 ? BoxFaces::kNoBottom : BoxFaces::kAll);
  };
  box(d.lo - w, d.lo, 0.0, top + w);
  box(d.hi, d.hi + w, 0.0, top + w);
  box(d.lo, d.hi, top, top + w);
}

void addRug(SceneBuilder& b, house::Rng& rng, const Rect& room, const std::string& prefix) {
  const Rect inner = house::innerRect(room).inflated(-0.3);
  const double w = std::min(rng.uniform(1.2, 2.6), inner.width()), d = std::min(rng.uniform(0.9, 1.9), inner.depth());
  if (w < 0.8 || d < 0.6) return;
  const double x0 = std::clamp(room.cx() - w / 2 + rng.uniform(-0.3, 0.3), inner.x0, inner.x1 - w);
  const double z0 = std::clamp(room.cz() - d / 2 + rng.uniform(-0.3, 0.3), inner.z0, inner.z1 - d);
  const auto id = b.addInstance("rug", house::categoryTexture(rng, "rug"), prefix + "/rug");
  b.addBox(id, v3(x0, 0.0, z0), v3(x0 + w, kRugHeight, z0 + d), BoxFaces::kNoBottom);
}

// Windows on outside walls, pictures on inside walls, clear of doors and of furniture
// standing in front of them.
void addWallDecor(SceneBuilder& b, house::Rng& rng, const FloorPlan& plan, const Rect& room,
                  const std::vector<Placed>& furniture, const HouseConfig& config, const std::string& prefix) {
  const Rect inner = house::innerRect(room);
  const Rect& fp = plan.footprint;
  int count = 0;
  for (int side = 0; side < 4; ++side) {
    const bool horizontal = side == house::kNorth || side == house::kSouth;
    const double line = side == house::kNorth ? room.z0 : side == house::kSouth ? room.z1 : side == house::kWest ? room.x0 : room.x1;
    const bool exterior = horizontal ? (line == fp.z0 || line == fp.z1) : (line == fp.x0 || line == fp.x1);
    const double lo = horizontal ? inner.x0 : inner.z0, len = horizontal ? inner.width() : inner.depth();
    const int wanted = exterior ? rng.uniformInt(0, 2) : rng.uniformInt(0, 2);
    std::vector<Rect> decor;
    for (int k = 0; k < wanted; ++k) {
      const double w = exterior ? rng.uniform(0.8, 1.5) : rng.uniform(0.4, 1.0);
      const double y0 = exterior ? 0.9 : rng.uniform(1.2, 1.45);
      const double y1 = exterior ? std::min(2.0, config.ceiling_height_m - 0.3) : y0 + rng.uniform(0.3, 0.6);
      const double depth = exterior ? 0.04 : 0.03;
      for (int attempt = 0; attempt < 10; ++attempt) {
        if (len - w - 0.6 < 0.3) break;
        const double s = lo + rng.uniform(0.3, len - w - 0.3);
        Rect r;
        if (side == house::kNorth) r = {s, inner.z0, s + w, inner.z0 + depth};
        if (side == house::kSouth) r = {s, inner.z1 - depth, s + w, inner.z1};
        if (side == house::kWest) r = {inner.x0, s, inner.x0 + depth, s + w};
        if (side == house::kEast) r = {inner.x1 - depth, s, inner.x1, s + w};
        bool ok = true;
        for (const Door& d : house::doorsOnSide(plan, room, side))
          if (s < d.hi + 0.25 && s + w > d.lo - 0.25) ok = false;
        for (const Placed& p : furniture)
          if (p.height > y0 - 0.05 && p.footprint.distance(r) < 0.05) ok = false;
        for (const Rect& o : decor)
          if (o.distance(r) < 0.2) ok = false;
        if (!ok) continue;
        decor.push_back(r);
        const std::string category = exterior ? "window" : "picture";
        const auto id = b.addInstance(category, house::categoryTexture(rng, category),
                                      fmt::format("{}/{}_{}", prefix, category, ++count));
        b.addBox(id, v3(r.x0, y0, r.z0), v3(r.x1, y1, r.z1));
        break;
      }
    }
  }
}

}  // namespace

Scene generateHouse(std::uint64_t seed, const HouseConfig& config) {
  config.validate();
  house::Rng rng(seed);
  const FloorPlan plan = house::makeFloorPlan(rng, config);
  const std::vector<RoomType> types = roomTypes(rng, plan);
  SceneBuilder b(fmt::format("house seed {}", seed));
  for (std::size_t i = 0; i < plan.rooms.size(); ++i)
    addRoomShell(b, rng, plan, plan.rooms[i], types[i], config, fmt::format("room{}", i));
  for (std::size_t i = 0; i < plan.doors.size(); ++i) addDoorFrame(b, rng, plan.doors[i], static_cast<int>(i));
  for (std::size_t i = 0; i < plan.rooms.size(); ++i) {
    const std::string prefix = fmt::format("room{}", i);
    const std::vector<Placed> furniture = house::furnishRoom(b, rng, plan, plan.rooms[i], types[i], config, prefix);
    if (rng.chance(config.rug_probability)) addRug(b, rng, plan.rooms[i], prefix);
    addWallDecor(b, rng, plan, plan.rooms[i], furniture, config, prefix);
  }
  return b.build();
}

std::vector<Vec3d> roomCentres(const Scene& house) {
  std::vector<Vec3d> out;
  for (const Instance& inst : house.instances)
    if (inst.category == "floor" && !inst.bounds.isEmpty()) {
      const Vec3f c = inst.bounds.center();
      out.emplace_back(c.x(), 0.0, c.z());
    }
  return out;
}

}  // namespace tango::sim
