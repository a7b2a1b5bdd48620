// Furniture of procedural houses: box models of HM3D-like categories and their
// placement in a room. Every candidate footprint is checked against the doors' approach
// zones, the free room centre, the other furniture (touching within its group, or at
// least kMinGap apart so no narrow slots or pockets appear) and the room's free-space
// connectivity at the agent radius, so furniture can never cut a room off.
#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include <optional>

#include "sim/house_parts.hpp"

namespace tango::sim::house {

namespace {

constexpr double kMinGap = 0.55;           // between furniture of different groups, metres
constexpr double kWallClearance = 0.6;     // free-standing furniture to the walls, metres
constexpr double kDoorApproach = 1.0;      // kept free in front of a doorway, metres
constexpr double kCentreFree = 0.4;        // half side of the free square at the room centre
constexpr double kAgentRadius = 0.1;       // navmesh agent radius (sim/navmesh.hpp)

// Local frame of a footprint: u across its front (width), w from its back (0) to its
// front (depth), y up. facing: direction its front faces, 0 +z, 1 -z, 2 +x, 3 -x.
struct Frame {
  Rect fp;
  int facing = 0;
  double width() const { return facing < 2 ? fp.width() : fp.depth(); }
  double depth() const { return facing < 2 ? fp.depth() : fp.width(); }
  void box(SceneBuilder& b, std::uint32_t id, double u0, double u1, double w0, double w1, double y0,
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
};

Rect footprintOf(double x0, double z0, double w, double d, int facing) {
  return facing < 2 ? Rect{x0, z0, x0 + w, z0 + d} : Rect{x0, z0, x0 + d, z0 + w};
}

enum class Item {
  kBed, kNightstand, kWardrobe, kSofa, kTvStand, kCoffeeTable, kArmchair, kDiningTable, kDesk, kShelf,
  kPlant, kLamp, kToilet, kSink, kBathtub, kCounter, kFridge, kCabinet, kChair
};
enum class Where { kWall, kFree, kEither };

struct Size {
  double w, d, h;
};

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
    return Frame{footprintOf(rng_.uniform(x_lo, x_hi), rng_.uniform(z_lo, z_hi), s.w, s.d, facing), facing};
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

  void build(Item item, const Frame& f, const Size& s);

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

void Furnisher::build(Item item, const Frame& f, const Size& s) {
  const double W = f.width(), D = f.depth(), H = s.h;
  auto legs = [&](std::uint32_t id, double top, double leg) {
    for (const double u : {0.03, W - 0.03 - leg})
      for (const double w : {0.03, D - 0.03 - leg}) f.box(b_, id, u, u + leg, w, w + leg, 0.0, top);
  };
  switch (item) {
    case Item::kBed: {
      const auto id = instance("bed");
      f.box(b_, id, 0, W, 0, D, 0, 0.3);
      f.box(b_, id, 0.03, W - 0.03, 0.06, D - 0.03, 0.3, H);
      f.box(b_, id, 0, W, 0, 0.06, 0.3, 1.0);  // headboard
      const double pw = W > 1.2 ? W / 2 - 0.12 : W - 0.2;
      for (double u = 0.1; u + pw <= W - 0.09; u += pw + 0.04) f.box(b_, id, u, u + pw, 0.1, 0.45, H, H + 0.1);
      break;
    }
    case Item::kSofa:
    case Item::kArmchair: {
      const auto id = instance(item == Item::kSofa ? "sofa" : "chair");
      f.box(b_, id, 0, W, 0, D, 0, 0.42);
      f.box(b_, id, 0, W, 0, 0.2, 0.42, H);
      f.box(b_, id, 0, 0.15, 0.2, D, 0.42, 0.62);
      f.box(b_, id, W - 0.15, W, 0.2, D, 0.42, 0.62);
      break;
    }
    case Item::kChair: {
      const auto id = instance("chair");
      legs(id, 0.41, 0.04);
      f.box(b_, id, 0, W, 0, D, 0.41, 0.46);
      f.box(b_, id, 0.02, W - 0.02, 0, 0.05, 0.46, H);
      break;
    }
    case Item::kCoffeeTable:
    case Item::kDiningTable:
    case Item::kDesk: {
      const auto id = instance("table");
      legs(id, H - 0.04, 0.05);
      f.box(b_, id, 0, W, 0, D, H - 0.04, H);
      if (item == Item::kDesk) {
        const auto tv = instance("tv_monitor");
        f.box(b_, tv, W / 2 - 0.08, W / 2 + 0.08, 0.1, 0.2, H, H + 0.1);
        f.box(b_, tv, W / 2 - 0.3, W / 2 + 0.3, 0.12, 0.16, H + 0.1, H + 0.45);
      }
      break;
    }
    case Item::kTvStand: {
      f.box(b_, instance("cabinet"), 0, W, 0, D, 0, H);
      const auto tv = instance("tv_monitor");
      const double tw = std::min(W - 0.1, rng_.uniform(0.9, 1.3)), th = tw * 0.58;
      f.box(b_, tv, W / 2 - 0.15, W / 2 + 0.15, 0.08, 0.28, H, H + 0.05);
      f.box(b_, tv, W / 2 - tw / 2, W / 2 + tw / 2, 0.15, 0.21, H + 0.05, H + 0.05 + th);
      break;
    }
    case Item::kNightstand:
    case Item::kWardrobe:
    case Item::kCabinet: {
      const auto id = instance("cabinet");
      f.box(b_, id, 0, W, 0, D - 0.015, 0, H);
      const double half = W > 0.6 ? W / 2 : W;
      for (double u = 0.02; u + half - 0.04 <= W; u += half) f.box(b_, id, u, u + half - 0.04, D - 0.015, D, 0.06, H - 0.05);
      break;
    }
    case Item::kShelf: {
      const auto id = instance("shelf");
      f.box(b_, id, 0, 0.03, 0, D, 0, H);
      f.box(b_, id, W - 0.03, W, 0, D, 0, H);
      f.box(b_, id, 0.03, W - 0.03, 0, 0.02, 0, H);
      const int boards = std::max(3, static_cast<int>(H / 0.38));
      const auto books = instance("book");
      for (int k = 0; k < boards; ++k) {
        const double y = 0.05 + k * (H - 0.08) / (boards - 1);
        f.box(b_, id, 0.03, W - 0.03, 0.02, D, y, y + 0.025);
        if (k == boards - 1) break;
        double u = 0.05;
        while (u < W - 0.15) {
          const double bw = rng_.uniform(0.03, 0.07), bh = rng_.uniform(0.18, 0.3);
          if (rng_.chance(0.8)) f.box(b_, books, u, u + bw, 0.04, D - 0.04, y + 0.025, y + 0.025 + bh);
          u += bw + rng_.uniform(0.0, 0.05);
        }
      }
      break;
    }
    case Item::kPlant: {
      const double pot_h = std::min(0.35, 0.35 * H);
      f.box(b_, instance("pot"), 0.1 * W, 0.9 * W, 0.1 * D, 0.9 * D, 0, pot_h);
      const auto id = instance("plant");
      f.box(b_, id, 0, W, 0, D, pot_h, pot_h + 0.6 * (H - pot_h));
      f.box(b_, id, 0.15 * W, 0.85 * W, 0.15 * D, 0.85 * D, pot_h + 0.6 * (H - pot_h), H);
      break;
    }
    case Item::kLamp: {
      const auto id = instance("lamp");
      f.box(b_, id, W / 2 - 0.15, W / 2 + 0.15, D / 2 - 0.15, D / 2 + 0.15, 0, 0.03);
      f.box(b_, id, W / 2 - 0.015, W / 2 + 0.015, D / 2 - 0.015, D / 2 + 0.015, 0.03, H - 0.3);
      f.box(b_, id, 0, W, 0, D, H - 0.35, H);
      break;
    }
    case Item::kToilet: {
      const auto id = instance("toilet");
      f.box(b_, id, 0.04, W - 0.04, 0.2, D, 0, 0.4);
      f.box(b_, id, 0, W, 0, 0.2, 0, H);
      f.box(b_, id, 0.05, W - 0.05, 0.22, D - 0.01, 0.4, 0.43);
      break;
    }
    case Item::kSink:
    case Item::kBathtub: {
      const bool sink = item == Item::kSink;
      const auto id = instance(sink ? "sink" : "bathtub");
      const double bottom = sink ? 0.72 : 0.15, rim = sink ? 0.06 : 0.08;
      f.box(b_, id, 0, W, 0, D, 0, bottom);
      f.box(b_, id, 0, W, 0, sink ? 0.12 : rim, bottom, H);
      f.box(b_, id, 0, W, D - rim, D, bottom, H);
      f.box(b_, id, 0, rim, sink ? 0.12 : rim, D - rim, bottom, H);
      f.box(b_, id, W - rim, W, sink ? 0.12 : rim, D - rim, bottom, H);
      if (sink) f.box(b_, id, W / 2 - 0.02, W / 2 + 0.02, 0.03, 0.15, H, H + 0.15);
      break;
    }
    case Item::kCounter: {
      const auto id = instance("counter");
      f.box(b_, id, 0, W, 0, D - 0.03, 0, H - 0.04);
      f.box(b_, id, 0, W, 0, D, H - 0.04, H);
      break;
    }
    case Item::kFridge: {
      const auto id = instance("refrigerator");
      f.box(b_, id, 0, W, 0, D - 0.02, 0, H);
      f.box(b_, id, 0.02, W - 0.02, D - 0.02, D, 0.02, 0.6 * H - 0.01);
      f.box(b_, id, 0.02, W - 0.02, D - 0.02, D, 0.6 * H + 0.01, H - 0.02);
      break;
    }
  }
}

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
