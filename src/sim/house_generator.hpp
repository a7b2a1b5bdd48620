#pragma once
// Procedural indoor houses: seeded and deterministic (same seed, same config → same
// scene bit for bit, on every platform we build for).
#include <cstdint>
#include <vector>

#include "core/config_key.hpp"
#include "sim/scene.hpp"

namespace tango::sim {

struct HouseConfig {
  int min_rooms = 3;
  int max_rooms = 8;
  double ceiling_height_m = 2.5;
  double door_width_m = 0.9;
  double rug_probability = 0.4;         // per room
  double free_standing_fraction = 0.3;  // of furniture placed in open floor
  void validate(const ConfigKey& key = {}) const;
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

// Floor at y = 0, ceilings at ceiling_height_m. 3-8 rectangular rooms (min_rooms ..
// max_rooms) joined by doorways door_width_m wide into one connected navigable region
// (agent radius 0.1 m, height 1.5 m) of at least 25 m²; each room's floor, ceiling and
// walls are their own instances (categories floor, ceiling, wall), then door frames,
// furniture (chair, sofa, table, bed, toilet, sink, bathtub, tv_monitor, cabinet, shelf,
// book, plant, pot, lamp, counter, refrigerator), rugs, windows and pictures. Every
// instance has its own procedural texture. Instance names say where they are
// ("room2/chair_3"). tango::Error if config is invalid.
Scene generateHouse(std::uint64_t seed, const HouseConfig& config = {});

// Centres (y = 0) of the floors (category "floor", in id order: room 0 first) of a
// generated house. The generator keeps a 0.8 m square around each free of furniture,
// so each is a valid agent position. Empty if the scene has no floor instance.
std::vector<Vec3d> roomCentres(const Scene& house);

}  // namespace tango::sim
