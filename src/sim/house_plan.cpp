// Floor plan of a procedural house: the footprint is split recursively (BSP) into
// rectangular rooms, and every split gets one doorway in its wall. A later split never
// crosses an existing doorway, so each doorway joins exactly one room on each side and
// the rooms form one connected tree.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "sim/house_parts.hpp"

namespace tango::sim::house {

namespace {

constexpr double kCell = 0.05;          // free-space grid cell, metres
constexpr double kDoorMargin = 0.45;    // doorway to a room corner / a crossing wall, metres

double snap(double v, double step) { return std::round(v / step) * step; }

// Splits a room of `plan`; false if none can be split.
bool splitOnce(Rng& rng, FloorPlan& plan, double min_dim, double door_width) {
  std::vector<std::size_t> order(plan.rooms.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return plan.rooms[a].area() > plan.rooms[b].area(); });
  for (std::size_t idx : order) {
    const Rect r = plan.rooms[idx];
    const bool wide = r.width() >= r.depth();
    for (int axis_try = 0; axis_try < 2; ++axis_try) {
      const bool split_x = (axis_try == 0) == wide;  // split line x = s (runs along z)
      const double lo = split_x ? r.x0 : r.z0, hi = split_x ? r.x1 : r.z1;
      if (hi - lo < 2 * min_dim) continue;
      for (int attempt = 0; attempt < 16; ++attempt) {
        const double s = snap(std::clamp(lo + (hi - lo) * rng.uniform(0.35, 0.65), lo + min_dim, hi - min_dim), 0.05);
        bool crosses_door = false;
        for (const Door& d : plan.doors) {
          // Doors on the two sides this split line ends on.
          const bool on_end_side = split_x ? (d.along_x && (d.line == r.z0 || d.line == r.z1))
                                           : (!d.along_x && (d.line == r.x0 || d.line == r.x1));
          if (on_end_side && s > d.lo - kDoorMargin && s < d.hi + kDoorMargin) crosses_door = true;
        }
        if (crosses_door) continue;
        Rect a = r, b = r;
        if (split_x) {
          a.x1 = s;
          b.x0 = s;
        } else {
          a.z1 = s;
          b.z0 = s;
        }
        const double along_lo = split_x ? r.z0 : r.x0, along_len = split_x ? r.depth() : r.width();
        Door door;
        door.along_x = !split_x;
        door.line = s;
        door.lo = snap(along_lo + rng.uniform(kDoorMargin, along_len - kDoorMargin - door_width), 0.01);
        door.hi = door.lo + door_width;
        plan.rooms[idx] = a;
        plan.rooms.push_back(b);
        plan.doors.push_back(door);
        return true;
      }
    }
  }
  return false;
}

}  // namespace

double Rect::distance(const Rect& o) const {
  const double dx = std::max({0.0, o.x0 - x1, x0 - o.x1});
  const double dz = std::max({0.0, o.z0 - z1, z0 - o.z1});
  return std::sqrt(dx * dx + dz * dz);
}

FloorPlan makeFloorPlan(Rng& rng, const HouseConfig& config) {
  const int rooms = rng.uniformInt(config.min_rooms, config.max_rooms);
  const double min_dim = std::max(2.6, config.door_width_m + 2 * kDoorMargin + 0.4);
  double area = std::max(45.0, rooms * rng.uniform(13.0, 19.0));  // >= 25 m2 navigable with furniture
  const double aspect = rng.uniform(1.0, 1.6);
  FloorPlan plan;
  for (int attempt = 0; attempt < 20; ++attempt, area *= 1.2) {
    const double w = std::max(min_dim, snap(std::sqrt(area * aspect), 0.1));
    const double d = std::max(min_dim, snap(area / w, 0.1));
    plan = FloorPlan{};
    plan.footprint = {-snap(w / 2, 0.05), -snap(d / 2, 0.05), -snap(w / 2, 0.05) + w, -snap(d / 2, 0.05) + d};
    plan.rooms = {plan.footprint};
    while (static_cast<int>(plan.rooms.size()) < rooms && splitOnce(rng, plan, min_dim, config.door_width_m)) {
    }
    if (static_cast<int>(plan.rooms.size()) == rooms) break;
  }
  return plan;
}

std::vector<Door> doorsOnSide(const FloorPlan& plan, const Rect& room, int side) {
  std::vector<Door> out;
  for (const Door& d : plan.doors) {
    const bool horizontal = side == kNorth || side == kSouth;
    if (d.along_x != horizontal) continue;
    const double line = side == kNorth ? room.z0 : side == kSouth ? room.z1 : side == kWest ? room.x0 : room.x1;
    const double lo = horizontal ? room.x0 : room.z0, hi = horizontal ? room.x1 : room.z1;
    if (d.line == line && d.lo >= lo && d.hi <= hi) out.push_back(d);
  }
  return out;
}

Rect innerRect(const Rect& room) { return room.inflated(-kWallThickness / 2); }

std::vector<Rect> roomStructure(const FloorPlan& plan, const Rect& room) {
  const double h = kWallThickness / 2;
  std::vector<Rect> out;
  for (int side = 0; side < 4; ++side) {
    const bool horizontal = side == kNorth || side == kSouth;
    const double lo = horizontal ? room.x0 : room.z0, hi = horizontal ? room.x1 : room.z1;
    auto slab = [&](double a, double b) {
      if (b <= a) return;
      if (side == kNorth) out.push_back({a, room.z0, b, room.z0 + h});
      if (side == kSouth) out.push_back({a, room.z1 - h, b, room.z1});
      if (side == kWest) out.push_back({room.x0, a, room.x0 + h, b});
      if (side == kEast) out.push_back({room.x1 - h, a, room.x1, b});
    };
    std::vector<Door> doors = doorsOnSide(plan, room, side);
    std::sort(doors.begin(), doors.end(), [](const Door& a, const Door& b) { return a.lo < b.lo; });
    double s = lo;
    for (const Door& d : doors) {
      slab(s, d.lo);
      s = d.hi;
      // Frame posts either side of the opening, across the whole wall.
      const double c = d.line, f = kFrameDepth / 2;
      for (const double p : {d.lo - kFrameWidth, d.hi}) {
        if (horizontal)
          out.push_back({p, c - f, p + kFrameWidth, c + f});
        else
          out.push_back({c - f, p, c + f, p + kFrameWidth});
      }
    }
    slab(s, hi);
  }
  return out;
}

FreeSpace roomFreeSpace(const FloorPlan& plan, const Rect& room, const std::vector<Rect>& obstacles,
                        double clearance_m) {
  const int nx = static_cast<int>(std::lround(room.width() / kCell));
  const int nz = static_cast<int>(std::lround(room.depth() / kCell));
  std::vector<std::uint8_t> blocked(static_cast<std::size_t>(nx) * nz, 0);
  const double c2 = clearance_m * clearance_m;
  for (const Rect& o : obstacles) {
    const Rect g = o.inflated(clearance_m);
    const int i0 = std::max(0, static_cast<int>(std::floor((g.x0 - room.x0) / kCell)));
    const int i1 = std::min(nx - 1, static_cast<int>(std::floor((g.x1 - room.x0) / kCell)));
    const int j0 = std::max(0, static_cast<int>(std::floor((g.z0 - room.z0) / kCell)));
    const int j1 = std::min(nz - 1, static_cast<int>(std::floor((g.z1 - room.z0) / kCell)));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const double px = room.x0 + (i + 0.5) * kCell, pz = room.z0 + (j + 0.5) * kCell;
        const double dx = std::max({0.0, o.x0 - px, px - o.x1}), dz = std::max({0.0, o.z0 - pz, pz - o.z1});
        if (dx * dx + dz * dz < c2) blocked[static_cast<std::size_t>(j) * nx + i] = 1;
      }
  }
  FreeSpace out;
  const std::size_t total = static_cast<std::size_t>(std::count(blocked.begin(), blocked.end(), 0));
  out.free_area_m2 = static_cast<double>(total) * kCell * kCell;
  if (total == 0) return out;
  // Flood fill from the first free cell; 2 marks "reached".
  std::vector<int> stack;
  const auto first = std::find(blocked.begin(), blocked.end(), 0) - blocked.begin();
  stack.push_back(static_cast<int>(first));
  blocked[first] = 2;
  std::size_t reached = 0;
  while (!stack.empty()) {
    const int k = stack.back();
    stack.pop_back();
    ++reached;
    const int i = k % nx, j = k / nx;
    const int nb[4][2] = {{i - 1, j}, {i + 1, j}, {i, j - 1}, {i, j + 1}};
    for (const auto& n : nb) {
      if (n[0] < 0 || n[0] >= nx || n[1] < 0 || n[1] >= nz) continue;
      const int kk = n[1] * nx + n[0];
      if (blocked[kk] == 0) {
        blocked[kk] = 2;
        stack.push_back(kk);
      }
    }
  }
  out.connected = reached == total;
  // Every doorway's middle cell on the wall centre line must be free (and so reached).
  for (int side = 0; side < 4; ++side)
    for (const Door& d : doorsOnSide(plan, room, side)) {
      const double mid = 0.5 * (d.lo + d.hi);
      int i = 0, j = 0;
      if (side == kNorth || side == kSouth) {
        i = static_cast<int>((mid - room.x0) / kCell);
        j = side == kNorth ? 0 : nz - 1;
      } else {
        j = static_cast<int>((mid - room.z0) / kCell);
        i = side == kWest ? 0 : nx - 1;
      }
      if (blocked[static_cast<std::size_t>(std::clamp(j, 0, nz - 1)) * nx + std::clamp(i, 0, nx - 1)] != 2)
        out.connected = false;
    }
  return out;
}

const char* roomTypeName(RoomType type) {
  switch (type) {
    case RoomType::kLiving: return "living room";
    case RoomType::kBedroom: return "bedroom";
    case RoomType::kKitchen: return "kitchen";
    case RoomType::kBathroom: return "bathroom";
    case RoomType::kOffice: return "office";
    case RoomType::kDining: return "dining room";
  }
  return "room";
}

}  // namespace tango::sim::house
