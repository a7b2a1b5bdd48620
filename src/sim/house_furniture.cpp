// Furniture of procedural houses: box models of HM3D-like categories and their
// placement in a room. Every candidate footprint is checked against the doors' approach
// zones, the free room centre, the other furniture (touching within its group, or at
// least kMinGap apart so no narrow slots or pockets appear) and the room's free-space
// connectivity at the agent radius, so furniture can never cut a room off.
#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include <optional>

#include "sim/house_models.hpp"

namespace tango::sim::house {

namespace {

constexpr double kMinGap = 0.55;           // between furniture of different groups, metres
constexpr double kWallClearance = 0.6;     // free-standing furniture to the walls, metres
constexpr double kDoorApproach = 1.0;      // kept free in front of a doorway, metres
constexpr double kCentreFree = 0.4;        // half side of the free square at the room centre
constexpr double kAgentRadius = 0.1;       // navmesh agent radius (sim/navmesh.hpp)

enum class Where { kWall, kFree, kEither };

Where whereOf(Item item) {
  switch (item) {
    case Item::kSofa: case Item::kArmchair: case Item::kPlant: case Item::kLamp: case Item::kChair:
      return Where::kEither;
    case Item::kCoffeeTable: case Item::kDiningTable: return Where::kFree;
    default: return Where::kWall;
  }
}

struct RoomItem {
  Item item;
  double probability;
  int count;
};

std::vector<RoomItem> itemsFor(RoomType type) {
  switch (type) {
    case RoomType::kLiving:
      return {{Item::kSofa, 1.0, 1}, {Item::kTvStand, 0.9, 1}, {Item::kCoffeeTable, 0.85, 1}, {Item::kArmchair, 0.6, 2},
              {Item::kPlant, 0.8, 3}, {Item::kLamp, 0.6, 1}, {Item::kShelf, 0.6, 2}, {Item::kCabinet, 0.5, 2}};
    case RoomType::kBedroom:
      return {{Item::kBed, 1.0, 1}, {Item::kWardrobe, 0.8, 1}, {Item::kDesk, 0.35, 1}, {Item::kPlant, 0.5, 1},
              {Item::kLamp, 0.4, 1}, {Item::kChair, 0.5, 1}, {Item::kShelf, 0.4, 1}, {Item::kCabinet, 0.5, 1}};
    case RoomType::kKitchen:
      return {{Item::kCounter, 1.0, 2}, {Item::kFridge, 0.9, 1}, {Item::kSink, 0.8, 1}, {Item::kDiningTable, 0.7, 1},
              {Item::kPlant, 0.5, 2}, {Item::kCabinet, 0.6, 2}};
    case RoomType::kBathroom:
      return {{Item::kToilet, 1.0, 1}, {Item::kSink, 1.0, 1}, {Item::kBathtub, 0.6, 1}, {Item::kCabinet, 0.5, 1},
              {Item::kPlant, 0.3, 1}};
    case RoomType::kOffice:
      return {{Item::kDesk, 1.0, 1}, {Item::kShelf, 0.9, 2}, {Item::kChair, 0.6, 1}, {Item::kPlant, 0.7, 1},
              {Item::kLamp, 0.5, 1}, {Item::kCabinet, 0.6, 2}, {Item::kSofa, 0.3, 1}};
    case RoomType::kDining:
      return {{Item::kDiningTable, 1.0, 1}, {Item::kCabinet, 0.7, 1}, {Item::kPlant, 0.8, 2}, {Item::kShelf, 0.5, 1},
              {Item::kLamp, 0.4, 1}, {Item::kArmchair, 0.4, 1}};
  }
  return {};
}

class Furnisher {
 public:
  Furnisher(SceneBuilder& b, Rng& rng, const FloorPlan& plan, const Rect& room, const HouseConfig& config,
            std::string prefix)
      : b_(b), rng_(rng), plan_(plan), room_(room), inner_(innerRect(room)), config_(config),
        prefix_(std::move(prefix)), structure_(roomStructure(plan, room)) {
    for (int side = 0; side < 4; ++side)
      for (const Door& d : doorsOnSide(plan, room, side)) {
        const double lo = d.lo - 0.3, hi = d.hi + 0.3;
        if (side == kNorth) keep_out_.push_back({lo, inner_.z0, hi, inner_.z0 + kDoorApproach});
        if (side == kSouth) keep_out_.push_back({lo, inner_.z1 - kDoorApproach, hi, inner_.z1});
        if (side == kWest) keep_out_.push_back({inner_.x0, lo, inner_.x0 + kDoorApproach, hi});
        if (side == kEast) keep_out_.push_back({inner_.x1 - kDoorApproach, lo, inner_.x1, hi});
      }
    keep_out_.push_back({room.cx() - kCentreFree, room.cz() - kCentreFree, room.cx() + kCentreFree,
                         room.cz() + kCentreFree});
  }

  void place(Item item) {
    const Size size = drawSize(rng_, item);
    const Where where = whereOf(item);
    for (int attempt = 0; attempt < 25; ++attempt) {
      const bool free = where == Where::kFree || (where == Where::kEither && rng_.chance(config_.free_standing_fraction));
      std::optional<Frame> frame = free ? freeFrame(size) : wallFrame(size);
      if (!frame || !acceptable(frame->fp, -1)) continue;
      const int group = next_group_++;
      commit(*frame, size.h, free ? -1 : sideOf(frame->facing), group);
      build(item, *frame, size);
      companions(item, *frame, group);
      return;
    }
  }

  std::vector<Placed> placed() const { return placed_; }

 private:
  static int sideOf(int facing) { return facing == 0 ? kNorth : facing == 1 ? kSouth : facing == 2 ? kWest : kEast; }

  std::optional<Frame> wallFrame(const Size& s) {
    const int side = rng_.uniformInt(0, 3);
    const bool horizontal = side == kNorth || side == kSouth;
    const double lo = horizontal ? inner_.x0 : inner_.z0, len = horizontal ? inner_.width() : inner_.depth();
    if (s.w > len - 0.02) return std::nullopt;
    double pos;
    const double open_lo = kMinGap, open_hi = len - s.w - kMinGap;
    if (rng_.chance(0.35) || open_hi < open_lo)
      pos = rng_.chance(0.5) ? 0.01 : len - s.w - 0.01;  // in a corner
    else
      pos = rng_.uniform(open_lo, open_hi);
    const int facing = side == kNorth ? 0 : side == kSouth ? 1 : side == kWest ? 2 : 3;
    const double g = 0.01;  // gap to the wall
    Rect fp;
    if (side == kNorth) fp = footprintOf(lo + pos, inner_.z0 + g, s.w, s.d, facing);
    if (side == kSouth) fp = footprintOf(lo + pos, inner_.z1 - g - s.d, s.w, s.d, facing);
    if (side == kWest) fp = footprintOf(inner_.x0 + g, lo + pos, s.w, s.d, facing);
    if (side == kEast) fp = footprintOf(inner_.x1 - g - s.d, lo + pos, s.w, s.d, facing);
    return Frame{fp, facing};
  }

  std::optional<Frame> freeFrame(const Size& s) {
    const int facing = rng_.uniformInt(0, 3);
    const double ex = facing < 2 ? s.w : s.d, ez = facing < 2 ? s.d : s.w;
    const double x_lo = inner_.x0 + kWallClearance, x_hi = inner_.x1 - kWallClearance - ex;
    const double z_lo = inner_.z0 + kWallClearance, z_hi = inner_.z1 - kWallClearance - ez;
    if (x_hi < x_lo || z_hi < z_lo) return std::nullopt;
    // Drawn in sequence: as two arguments of one call the order was the compiler's (GCC
    // drew z first, Clang x), so the same seed made other houses. GCC's order is kept.
    const double z = rng_.uniform(z_lo, z_hi);
    const double x = rng_.uniform(x_lo, x_hi);
    return Frame{footprintOf(x, z, s.w, s.d, facing), facing};
  }

  // Footprint checks; `group` >= 0 lets it touch members of that group.
  bool acceptable(const Rect& fp, int group) const {
    if (!inner_.contains(fp)) return false;
    for (const Rect& k : keep_out_)
      if (k.overlaps(fp)) return false;
    for (std::size_t i = 0; i < placed_.size(); ++i) {
      const double d = placed_[i].footprint.distance(fp);
      if (groups_[i] == group ? placed_[i].footprint.inflated(-0.02).overlaps(fp.inflated(-0.15)) : d < kMinGap)
        return false;
    }
    std::vector<Rect> obstacles = structure_;
    for (const Placed& p : placed_) obstacles.push_back(p.footprint);
    obstacles.push_back(fp);
    for (const double clearance : {kAgentRadius, kAgentRadius + 0.05}) {
      const FreeSpace f = roomFreeSpace(plan_, room_, obstacles, clearance);
      if (!f.connected) return false;
      if (clearance == kAgentRadius && f.free_area_m2 < 0.5 * inner_.area()) return false;
    }
    return true;
  }

  void commit(const Frame& f, double height, int side, int group) {
    placed_.push_back({f.fp, height, side});
    groups_.push_back(group);
  }

  std::uint32_t instance(const std::string& category) {
    return b_.addInstance(category, categoryTexture(rng_, category), fmt::format("{}/{}_{}", prefix_, category, ++count_));
  }

  // Chairs around tables and desks, nightstands beside beds: placed touching their
  // group's main piece, each checked like any other footprint.
  void companions(Item item, const Frame& main, int group) {
    auto tryPlace = [&](const Frame& f, Item what, const Size& sz) {
      if (!acceptable(f.fp, group)) return;
      commit(f, sz.h, -1, group);
      build(what, f, sz);
    };
    const Rect& fp = main.fp;
    if (item == Item::kDiningTable || item == Item::kDesk) {
      const Size chair = drawSize(rng_, Item::kChair);
      const double tuck = 0.12;  // chair seat under the table edge
      // Chairs on the table's two long sides (desk: only in front).
      const bool along_x = fp.width() >= fp.depth();
      std::vector<std::pair<Rect, int>> spots;
      const int per_side = item == Item::kDesk ? 1 : (std::max(fp.width(), fp.depth()) > 1.4 ? 2 : 1);
      for (int k = 0; k < per_side; ++k) {
        const double t = (k + 1.0) / (per_side + 1.0);
        if (along_x) {
          const double x = fp.x0 + t * fp.width() - chair.w / 2;
          spots.push_back({footprintOf(x, fp.z0 - chair.d + tuck, chair.w, chair.d, 0), 0});  // north side, faces +z
          spots.push_back({footprintOf(x, fp.z1 - tuck, chair.w, chair.d, 1), 1});
        } else {
          const double z = fp.z0 + t * fp.depth() - chair.w / 2;
          spots.push_back({footprintOf(fp.x0 - chair.d + tuck, z, chair.w, chair.d, 2), 2});
          spots.push_back({footprintOf(fp.x1 - tuck, z, chair.w, chair.d, 3), 3});
        }
      }
      for (const auto& [rect, facing] : spots) {
        // A chair faces the table (its back is away from it); a desk chair stands in front.
        if (item == Item::kDesk && facing != (main.facing ^ 1)) continue;
        tryPlace(Frame{rect, facing}, Item::kChair, chair);
      }
    } else if (item == Item::kBed) {
      const Size ns = drawSize(rng_, Item::kNightstand);
      for (const double u : {-ns.w - 0.02, main.width() + 0.02}) {
        if (!rng_.chance(0.75)) continue;
        // Beside the headboard, same wall, same facing.
        Frame f{main.fp, main.facing};
        Rect r;
        switch (main.facing) {
          case 0: r = footprintOf(fp.x0 + u, fp.z0, ns.w, ns.d, 0); break;
          case 1: r = footprintOf(fp.x1 - u - ns.w, fp.z1 - ns.d, ns.w, ns.d, 1); break;
          case 2: r = footprintOf(fp.x0, fp.z1 - u - ns.w, ns.w, ns.d, 2); break;
          default: r = footprintOf(fp.x1 - ns.d, fp.z0 + u, ns.w, ns.d, 3); break;
        }
        f.fp = r;
        tryPlace(f, Item::kNightstand, ns);
      }
    }
  }

  void build(Item item, const Frame& f, const Size& s) {
    buildModel(b_, rng_, item, f, s, [this](const std::string& category) { return instance(category); });
  }

  SceneBuilder& b_;
  Rng& rng_;
  const FloorPlan& plan_;
  Rect room_, inner_;
  const HouseConfig& config_;
  std::string prefix_;
  std::vector<Rect> structure_, keep_out_;
  std::vector<Placed> placed_;
  std::vector<int> groups_;
  int next_group_ = 0, count_ = 0;
};

}  // namespace

std::vector<Placed> furnishRoom(SceneBuilder& builder, Rng& rng, const FloorPlan& plan, const Rect& room,
                                RoomType type, const HouseConfig& config, const std::string& prefix) {
  Furnisher furnisher(builder, rng, plan, room, config, prefix);
  for (const RoomItem& it : itemsFor(type))
    for (int k = 0; k < it.count; ++k)
      if (rng.chance(it.probability)) furnisher.place(it.item);
  return furnisher.placed();
}

}  // namespace tango::sim::house
