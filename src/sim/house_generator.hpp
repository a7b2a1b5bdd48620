#pragma once
// Procedural indoor houses: seeded and deterministic (same seed, same config → same
// scene bit for bit, on every platform we build for).
#include <cstdint>

#include "sim/scene.hpp"

namespace tango::sim {

struct HouseConfig {
  int min_rooms = 3;
  int max_rooms = 8;
  double ceiling_height_m = 2.5;
  double door_width_m = 0.9;
  double rug_probability = 0.4;         // per room
  double free_standing_fraction = 0.3;  // of furniture placed in open floor
  void validate() const;
  template <class V>
  void visit(V&& v) {
    v("min_rooms", min_rooms, "fewest rooms");
    v("max_rooms", max_rooms, "most rooms");
    v("ceiling_height_m", ceiling_height_m, "floor to ceiling, metres");
    v("door_width_m", door_width_m, "doorway width, metres");
    v("rug_probability", rug_probability, "chance that a room has a rug");
    v("free_standing_fraction", free_standing_fraction, "fraction of furniture away from walls");
  }
};

// Floor at y = 0. Every instance has its own procedural texture.
Scene generateHouse(std::uint64_t seed, const HouseConfig& config = {});

}  // namespace tango::sim
