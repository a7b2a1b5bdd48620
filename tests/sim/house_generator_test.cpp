#include "sim/house_generator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "core/error.hpp"
#include "sim/episode.hpp"

namespace tango::sim {
namespace {

constexpr double kCell = 0.05;         // occupancy grid cell, metres
constexpr double kAgentRadius = 0.1;   // habitat default agent (docs/reference.md §3.1)
constexpr double kAgentHeight = 1.5;

bool isTraversable(const std::string& category) {
  const auto& t = traversableCategories();
  return std::find(t.begin(), t.end(), category) != t.end();
}

double pointSegmentDistance(const Vec2d& p, const Vec2d& a, const Vec2d& b) {
  const Vec2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

double cross2(const Vec2d& a, const Vec2d& b) { return a.x() * b.y() - a.y() * b.x(); }

bool insideTriangle(const Vec2d& p, const Vec2d& a, const Vec2d& b, const Vec2d& c) {
  const double d0 = cross2(b - a, p - a), d1 = cross2(c - b, p - b), d2 = cross2(a - c, p - c);
  const bool has_neg = d0 < 0 || d1 < 0 || d2 < 0, has_pos = d0 > 0 || d1 > 0 || d2 > 0;
  return !(has_neg && has_pos);
}

// Coarse navigability, independent of the navmesh: a 5 cm cell is free if its centre is
// on a floor-like triangle and farther than the agent radius from every triangle of
// any other instance (ceilings excepted) that reaches below the agent's height.
struct Occupancy {
  int nx = 0, nz = 0;
  double x0 = 0, z0 = 0;
  std::vector<int> component;            // per cell, -1 blocked / off the floor
  std::vector<double> component_area_m2;
  int cellAt(double x, double z) const {
    const int i = static_cast<int>((x - x0) / kCell), j = static_cast<int>((z - z0) / kCell);
    return (i < 0 || j < 0 || i >= nx || j >= nz) ? -1 : component[static_cast<std::size_t>(j) * nx + i];
  }
};

Occupancy occupancy(const Scene& s) {
  Occupancy o;
  const auto box = s.bounds();
  o.x0 = box.min().x() - kCell;
  o.z0 = box.min().z() - kCell;
  o.nx = static_cast<int>((box.max().x() - o.x0) / kCell) + 2;
  o.nz = static_cast<int>((box.max().z() - o.z0) / kCell) + 2;
  std::vector<std::uint8_t> floor(static_cast<std::size_t>(o.nx) * o.nz, 0), blocked(floor.size(), 0);
  auto centre = [&](int i, int j) { return Vec2d(o.x0 + (i + 0.5) * kCell, o.z0 + (j + 0.5) * kCell); };
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    const Instance& inst = *s.instance(s.triangle_instance[t]);
    const Vec3f& a3 = s.vertices[s.triangles[t][0]];
    const Vec3f& b3 = s.vertices[s.triangles[t][1]];
    const Vec3f& c3 = s.vertices[s.triangles[t][2]];
    const Vec2d a(a3.x(), a3.z()), b(b3.x(), b3.z()), c(c3.x(), c3.z());
    const bool is_floor = isTraversable(inst.category);
    if (inst.category == "ceiling") continue;
    const double y_min = std::min({a3.y(), b3.y(), c3.y()});
    if (!is_floor && y_min >= kAgentHeight) continue;
    const double pad = is_floor ? 0.0 : kAgentRadius;
    const int i0 = std::max(0, static_cast<int>((std::min({a.x(), b.x(), c.x()}) - pad - o.x0) / kCell));
    const int i1 = std::min(o.nx - 1, static_cast<int>((std::max({a.x(), b.x(), c.x()}) + pad - o.x0) / kCell));
    const int j0 = std::max(0, static_cast<int>((std::min({a.y(), b.y(), c.y()}) - pad - o.z0) / kCell));
    const int j1 = std::min(o.nz - 1, static_cast<int>((std::max({a.y(), b.y(), c.y()}) + pad - o.z0) / kCell));
    const bool flat = std::abs(cross2(b - a, c - a)) > 1e-12;
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const Vec2d p = centre(i, j);
        const std::size_t k = static_cast<std::size_t>(j) * o.nx + i;
        if (is_floor) {
          if (flat && insideTriangle(p, a, b, c)) floor[k] = 1;
        } else if ((flat && insideTriangle(p, a, b, c)) ||
                   std::min({pointSegmentDistance(p, a, b), pointSegmentDistance(p, b, c),
                             pointSegmentDistance(p, c, a)}) < kAgentRadius) {
          blocked[k] = 1;
        }
      }
  }
  o.component.assign(floor.size(), -1);
  for (std::size_t start = 0; start < floor.size(); ++start) {
    if (!floor[start] || blocked[start] || o.component[start] >= 0) continue;
    const int id = static_cast<int>(o.component_area_m2.size());
    std::size_t cells = 0;
    std::vector<std::size_t> stack{start};
    o.component[start] = id;
    while (!stack.empty()) {
      const std::size_t k = stack.back();
      stack.pop_back();
      ++cells;
      const int i = static_cast<int>(k % o.nx), j = static_cast<int>(k / o.nx);
      const int nb[4][2] = {{i - 1, j}, {i + 1, j}, {i, j - 1}, {i, j + 1}};
      for (const auto& n : nb) {
        if (n[0] < 0 || n[1] < 0 || n[0] >= o.nx || n[1] >= o.nz) continue;
        const std::size_t kk = static_cast<std::size_t>(n[1]) * o.nx + n[0];
        if (floor[kk] && !blocked[kk] && o.component[kk] < 0) {
          o.component[kk] = id;
          stack.push_back(kk);
        }
      }
    }
    o.component_area_m2.push_back(static_cast<double>(cells) * kCell * kCell);
  }
  return o;
}

std::map<std::string, int> categoryCounts(const Scene& s) {
  std::map<std::string, int> counts;
  for (const auto& inst : s.instances) ++counts[inst.category];
  return counts;
}

// One navigable region: the largest holds everything but grid slivers under 0.05 m²
// (a few cells where the 5 cm grid meets a corner), it is at least 25 m², and every
// room centre (spawn point) lies in it.
void expectOneNavigableRegion(const Scene& s) {
  const Occupancy occ = occupancy(s);
  ASSERT_FALSE(occ.component_area_m2.empty());
  const auto largest = std::max_element(occ.component_area_m2.begin(), occ.component_area_m2.end());
  EXPECT_GE(*largest, 25.0);
  const auto main_region = largest - occ.component_area_m2.begin();
  for (std::size_t k = 0; k < occ.component_area_m2.size(); ++k) {
    if (static_cast<std::ptrdiff_t>(k) == main_region) continue;
    const auto cell = std::find(occ.component.begin(), occ.component.end(), static_cast<int>(k)) - occ.component.begin();
    EXPECT_LT(occ.component_area_m2[k], 0.05) << "a second navigable region at x = "
                                              << occ.x0 + (cell % occ.nx + 0.5) * kCell
                                              << ", z = " << occ.z0 + (cell / occ.nx + 0.5) * kCell;
  }
  // Room centres (spawn points) are free and in the big region.
  for (const Vec3d& c : roomCentres(s))
    EXPECT_EQ(occ.cellAt(c.x(), c.z()), main_region) << c.transpose();
}

TEST(HouseGenerator, SameSeedGivesTheSameSceneBitForBit) {
  const Scene a = generateHouse(7), b = generateHouse(7);
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  EXPECT_TRUE(std::equal(a.vertices.begin(), a.vertices.end(), b.vertices.begin(),
                         [](const Vec3f& p, const Vec3f& q) { return p == q; }));
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.triangle_instance, b.triangle_instance);
  ASSERT_EQ(a.instances.size(), b.instances.size());
  for (std::size_t i = 0; i < a.instances.size(); ++i) {
    EXPECT_EQ(a.instances[i].name, b.instances[i].name);
    EXPECT_EQ(a.instances[i].texture.seed, b.instances[i].texture.seed);
    EXPECT_EQ(a.instances[i].texture.base, b.instances[i].texture.base);
  }
  EXPECT_EQ(a.source, "house seed 7");
  EXPECT_EQ(a.fingerprint(), b.fingerprint());
}

// The same seed makes the same house whichever compiler built tango. Before: two random
// draws were arguments of one call, whose evaluation order is the compiler's, so a Clang
// build (make check-sanitize) made other houses than GCC's. The fingerprints are those
// `tango dataset make --houses 2` (seed 0) recorded for its two houses with the GCC build:
// datasets store them, so they must not change.
TEST(HouseGenerator, SameSeedGivesTheSameHouseWhateverTheCompiler) {
  const std::map<std::uint64_t, std::string> expected{{12035550249420947055ull, "b30015f04f258048"},
                                                      {627405149472732430ull, "edb9957b3e31c125"}};
  for (const auto& [seed, fingerprint] : expected)
    EXPECT_EQ(fmt::format("{:016x}", generateHouse(seed).fingerprint()), fingerprint) << "seed " << seed;
}

TEST(HouseGenerator, FingerprintSeesGeometryIdsAndAppearance) {
  const Scene a = generateHouse(7);
  Scene moved = a, relabelled = a, recoloured = a;
  moved.vertices[5].x() += 1e-4f;
  std::swap(relabelled.triangle_instance.front(), relabelled.triangle_instance.back());
  recoloured.instances[2].texture.base[0] ^= 1;
  EXPECT_NE(moved.fingerprint(), a.fingerprint());
  EXPECT_NE(relabelled.fingerprint(), a.fingerprint());
  EXPECT_NE(recoloured.fingerprint(), a.fingerprint());
  EXPECT_NE(generateHouse(8).fingerprint(), a.fingerprint());
}

TEST(HouseGenerator, LoadSceneRejectsAChangedGenerator) {
  SceneRef ref;
  ref.house_seed = 7;
  ref.fingerprint = generateHouse(7).fingerprint();
  EXPECT_NO_THROW(loadScene(ref));
  ref.fingerprint ^= 1;  // as if the dataset had been made by another generator version
  try {
    loadScene(ref);
    FAIL() << "expected tango::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("differs from the one the dataset was made from"), std::string::npos)
        << e.what();
  }
  ref.fingerprint = 0;  // unchecked
  EXPECT_NO_THROW(loadScene(ref));
}

TEST(HouseGenerator, DifferentSeedsGiveDifferentHouses) {
  const Scene a = generateHouse(1), b = generateHouse(2);
  EXPECT_TRUE(a.vertices.size() != b.vertices.size() || !a.bounds().isApprox(b.bounds()));
}

TEST(HouseGenerator, EverySeedGivesAValidConnectedHouse) {
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Scene s = generateHouse(seed);
    EXPECT_NO_THROW(s.validate());
    const auto counts = categoryCounts(s);
    const int rooms = counts.count("floor") ? counts.at("floor") : 0;
    EXPECT_GE(rooms, 3);
    EXPECT_LE(rooms, 8);
    EXPECT_EQ(counts.at("ceiling"), rooms);
    EXPECT_NEAR(s.bounds().min().y(), 0.0f, 1e-6f);
    EXPECT_NEAR(s.bounds().max().y(), 2.5f, 1e-5f);  // ceilings; nothing pokes through
    expectOneNavigableRegion(s);
  }
}

TEST(HouseGenerator, ExtremeConfigsStayConnected) {
  HouseConfig narrow_doors;
  narrow_doors.door_width_m = 0.6;
  narrow_doors.min_rooms = narrow_doors.max_rooms = 8;
  narrow_doors.free_standing_fraction = 1.0;
  HouseConfig wide_doors;
  wide_doors.door_width_m = 1.6;
  wide_doors.min_rooms = 1;
  wide_doors.max_rooms = 2;
  HouseConfig many_rooms;
  many_rooms.min_rooms = many_rooms.max_rooms = 12;
  many_rooms.rug_probability = 1.0;
  for (const HouseConfig& config : {narrow_doors, wide_doors, many_rooms})
    for (std::uint64_t seed = 100; seed < 108; ++seed) {
      SCOPED_TRACE("seed " + std::to_string(seed) + " doors " + std::to_string(config.door_width_m));
      expectOneNavigableRegion(generateHouse(seed, config));
    }
}

TEST(HouseGenerator, FurnishesWithHm3dCategories) {
  std::set<std::string> seen;
  int furniture = 0, houses = 0;
  for (std::uint64_t seed = 0; seed < 20; ++seed, ++houses)
    for (const auto& [category, n] : categoryCounts(generateHouse(seed))) {
      seen.insert(category);
      if (category != "floor" && category != "wall" && category != "ceiling" && category != "door frame") furniture += n;
    }
  for (const char* c : {"chair", "sofa", "table", "bed", "toilet", "sink", "tv_monitor", "cabinet", "shelf", "plant",
                        "lamp", "picture", "window", "rug", "door frame", "floor", "wall", "ceiling"})
    EXPECT_TRUE(seen.count(c)) << c;
  EXPECT_GE(furniture / houses, 15);  // on average: an HM3D-like clutter of objects
}

TEST(HouseGenerator, ConfigShapesTheHouse) {
  HouseConfig config;
  config.ceiling_height_m = 3.0;
  config.min_rooms = config.max_rooms = 5;
  config.rug_probability = 1.0;
  const Scene s = generateHouse(3, config);
  const auto counts = categoryCounts(s);
  EXPECT_EQ(counts.at("floor"), 5);
  EXPECT_EQ(counts.at("rug"), 5);
  EXPECT_NEAR(s.bounds().max().y(), 3.0f, 1e-5f);
  config.rug_probability = 0.0;
  EXPECT_EQ(categoryCounts(generateHouse(3, config)).count("rug"), 0u);
}

TEST(HouseGenerator, RejectsBadConfig) {
  for (auto edit : {+[](HouseConfig& c) { c.min_rooms = 0; }, +[](HouseConfig& c) { c.max_rooms = 2; },
                    +[](HouseConfig& c) { c.ceiling_height_m = 1.0; }, +[](HouseConfig& c) { c.door_width_m = 0.3; },
                    +[](HouseConfig& c) { c.door_width_m = NAN; }, +[](HouseConfig& c) { c.rug_probability = 2; },
                    +[](HouseConfig& c) { c.free_standing_fraction = -0.1; }}) {
    HouseConfig config;
    edit(config);
    EXPECT_THROW(config.validate(), Error);
    EXPECT_THROW(generateHouse(1, config), Error);
  }
}

}  // namespace
}  // namespace tango::sim
