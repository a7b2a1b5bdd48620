#pragma once
// Box models of furniture for procedural houses (internal to the house generator):
// sizes drawn per kind, and the geometry of each kind in a footprint's local frame.
#include <cstdint>
#include <functional>
#include <string>

#include "sim/house_parts.hpp"

namespace tango::sim::house {

// Local frame of a footprint: u across its front (width), w from its back (0) to its
// front (depth), y up. facing: direction its front faces, 0 +z, 1 -z, 2 +x, 3 -x.
struct Frame {
  Rect fp;
  int facing = 0;
  double width() const { return facing < 2 ? fp.width() : fp.depth(); }
  double depth() const { return facing < 2 ? fp.depth() : fp.width(); }
  void box(SceneBuilder& b, std::uint32_t id, double u0, double u1, double w0, double w1, double y0,
           double y1) const;
};

inline Rect footprintOf(double x0, double z0, double w, double d, int facing) {
  return facing < 2 ? Rect{x0, z0, x0 + w, z0 + d} : Rect{x0, z0, x0 + d, z0 + w};
}

enum class Item {
  kBed, kNightstand, kWardrobe, kSofa, kTvStand, kCoffeeTable, kArmchair, kDiningTable, kDesk, kShelf,
  kPlant, kLamp, kToilet, kSink, kBathtub, kCounter, kFridge, kCabinet, kChair
};
struct Size {
  double w, d, h;
};

Size drawSize(Rng& r, Item item);

// Adds the model of `item` in frame f; `instance(category)` creates each instance.
void buildModel(SceneBuilder& b, Rng& rng, Item item, const Frame& f, const Size& s,
                const std::function<std::uint32_t(const std::string&)>& instance);

}  // namespace tango::sim::house
