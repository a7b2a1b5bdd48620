#pragma once
// Internals of the procedural house generator (house_generator.hpp): the seeded random
// source, the floor plan, free-space checks and furniture. Not a public API; tested
// through generateHouse.
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "sim/house_generator.hpp"
#include "sim/scene_builder.hpp"

namespace tango::sim::house {

// Deterministic on every platform: mt19937_64 is fully specified and the conversions
// below are ours (std::uniform_*_distribution is implementation-defined).
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  int uniformInt(int lo, int hi) {  // inclusive
    return lo + static_cast<int>(engine_() % static_cast<std::uint64_t>(hi - lo + 1));
  }
  bool chance(double p) { return uniform() < p; }
  std::uint32_t bits() { return static_cast<std::uint32_t>(engine_() >> 32); }

 private:
  std::mt19937_64 engine_;
};

// Axis-aligned rectangle in the floor plane (x, z), metres.
struct Rect {
  double x0 = 0, z0 = 0, x1 = 0, z1 = 0;
  double width() const { return x1 - x0; }
  double depth() const { return z1 - z0; }
  double area() const { return width() * depth(); }
  double cx() const { return 0.5 * (x0 + x1); }
  double cz() const { return 0.5 * (z0 + z1); }
  Rect inflated(double m) const { return {x0 - m, z0 - m, x1 + m, z1 + m}; }
  bool overlaps(const Rect& o) const { return x0 < o.x1 && o.x0 < x1 && z0 < o.z1 && o.z0 < z1; }
  bool contains(const Rect& o) const { return o.x0 >= x0 && o.x1 <= x1 && o.z0 >= z0 && o.z1 <= z1; }
  // Euclidean distance between the rectangles (0 if they touch or overlap).
  double distance(const Rect& o) const;
};

constexpr double kWallThickness = 0.1;  // metres; each room owns the half on its side
constexpr double kDoorHeight = 2.1;     // metres
constexpr double kFrameWidth = 0.06;    // door frame post width along the wall
constexpr double kFrameDepth = 0.16;    // door frame across the wall (protrudes 3 cm per side)

// A doorway in the wall on centre line x = line (along_x false) or z = line (along_x
// true), open over [lo, hi] along the wall.
struct Door {
  bool along_x = true;
  double line = 0, lo = 0, hi = 0;
};

// Rooms are rectangles between wall centre lines; they tile the footprint. The doors
// connect them into one component (a BSP tree: one door per split).
struct FloorPlan {
  Rect footprint;
  std::vector<Rect> rooms;
  std::vector<Door> doors;
};

FloorPlan makeFloorPlan(Rng& rng, const HouseConfig& config);

// Sides of a room, in this order: north (z0), south (z1), west (x0), east (x1).
enum Side { kNorth = 0, kSouth = 1, kWest = 2, kEast = 3 };

// Doors on `side` of `room`.
std::vector<Door> doorsOnSide(const FloorPlan& plan, const Rect& room, int side);
// The room rectangle inside its wall faces.
Rect innerRect(const Rect& room);

// Obstacles in the floor plane of one room: its wall slabs (less door openings) and
// door frame posts; furniture footprints are added by the caller.
std::vector<Rect> roomStructure(const FloorPlan& plan, const Rect& room);

// Free floor of a room at 5 cm cells: cells whose centre is farther than
// `clearance_m` from every obstacle. connected: the free cells form one 4-connected
// component that reaches every door of the room.
struct FreeSpace {
  bool connected = false;
  double free_area_m2 = 0;
};
FreeSpace roomFreeSpace(const FloorPlan& plan, const Rect& room, const std::vector<Rect>& obstacles,
                        double clearance_m);

enum class RoomType { kLiving, kBedroom, kKitchen, kBathroom, kOffice, kDining };
const char* roomTypeName(RoomType type);

// A procedural texture for an instance of `category` (palette per category, colours and
// noise seed from rng).
SurfaceTexture categoryTexture(Rng& rng, const std::string& category);

// Furnishes one room: adds furniture instances to `builder` so that the room's free
// floor stays connected (roomFreeSpace at the agent radius and above) and at least half
// of the room stays free, doors stay clear and the room centre stays free (0.8 m
// square). Returns the footprints placed, with their heights (for wall decorations).
struct Placed {
  Rect footprint;
  double height = 0;
  int side = -1;  // wall side it stands against, -1 free-standing
};
std::vector<Placed> furnishRoom(SceneBuilder& builder, Rng& rng, const FloorPlan& plan, const Rect& room,
                                RoomType type, const HouseConfig& config, const std::string& prefix);

}  // namespace tango::sim::house
