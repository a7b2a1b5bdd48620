// Map format version 2 (place descriptors) and reading version-1 maps.
#include "topomap/map_places_io.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "core/error.hpp"
#include "core/hash.hpp"
#include "core/npy.hpp"
#include "test_util.hpp"
#include "topomap/localizer.hpp"
#include "topomap/map_io.hpp"
#include "topomap_fixtures.hpp"

namespace tango::topomap {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

json readJson(const fs::path& p) { return json::parse(tango::test::readBytes(p)); }

// What tango before format 2 wrote: no places, no perception.place nor the settings added with it.
void rewriteAsVersion1(const fs::path& map) {
  json meta = readJson(map / "map.json");
  meta["version"] = 1;
  meta.erase("places");
  meta["perception"].erase("place");
  meta["perception"]["classical"].erase("vlad");
  meta["perception"]["dnn"].erase("global_descriptor");
  for (const char* rel : {"places/descriptors.npy", "places/vocabulary.npy"}) meta["files"].erase(rel);
  fs::remove_all(map / "places");
  tango::test::writeBytes(map / "map.json", meta.dump(2));
}

TEST(MapPlacesIo, Version2RoundTripsThePlaceDescriptors) {
  const auto f = test::makeClassicalFixture(10);
  const fs::path dir = tango::test::tempDir("v2") / "m";
  saveMap(f.map, dir);
  const json meta = readJson(dir / "map.json");
  EXPECT_EQ(meta["version"], 2);
  EXPECT_EQ(meta["places"]["kind"], "vlad");
  EXPECT_TRUE(meta["files"].contains("places/descriptors.npy"));
  const TopoMap back = loadMap(dir);
  EXPECT_EQ(back.places.kind, perception::PlaceBackend::kVlad);
  EXPECT_EQ(cv::norm(back.places.descriptors, f.map.places.descriptors, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(back.places.vocabulary, f.map.places.vocabulary, cv::NORM_INF), 0.0);
  EXPECT_EQ(back.meta.perception.place, perception::PlaceBackend::kVlad);
  // A map without place recognition stores null and no files.
  const auto gt = test::makeGtFixture(4);
  saveMap(gt.map, dir);
  EXPECT_TRUE(readJson(dir / "map.json")["places"].is_null());
  EXPECT_TRUE(loadMap(dir).places.empty());
}

TEST(MapPlacesIo, Version1MapsLoadAndGetDescriptorsComputedFromTheirImages) {
  const auto f = test::makeClassicalFixture(10);
  const fs::path dir = tango::test::tempDir("v1") / "m";
  saveMap(f.map, dir);
  rewriteAsVersion1(dir);
  const TopoMap v1 = loadMap(dir);
  EXPECT_TRUE(v1.places.empty());
  // A classical version-1 map gets the classical preset's place.
  EXPECT_EQ(v1.meta.perception.place, perception::PlaceBackend::kVlad);
  EXPECT_EQ(v1.graph.edges(), f.map.graph.edges());
  const MapLocalizationData prepared = prepareLocalization(v1, *f.matcher);
  ASSERT_NE(prepared.places, nullptr);
  // Computed on use from the stored images: the same descriptors the map build made.
  EXPECT_EQ(cv::norm(prepared.places->data().descriptors, f.map.places.descriptors, cv::NORM_INF), 0.0);
  // A gt version-1 map stays without place recognition.
  const auto gt = test::makeGtFixture(4);
  saveMap(gt.map, dir);
  rewriteAsVersion1(dir);
  EXPECT_EQ(loadMap(dir).meta.perception.place, perception::PlaceBackend::kNone);
}

TEST(MapPlacesIo, RejectsDamagedPlaceData) {
  const auto f = test::makeClassicalFixture(6);
  const fs::path root = tango::test::tempDir("damage");
  const auto expectRejected = [&](const std::string& name, const std::function<void(const fs::path&)>& damage,
                                  const std::string& needle) {
    const fs::path m = root / name;
    saveMap(f.map, m);
    damage(m);
    try {
      loadMap(m);
      ADD_FAILURE() << "accepted: " << name;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  // Replaces a place file, updating its listed size and checksum so the content checks see it.
  const auto replace = [](const fs::path& m, const std::string& rel, const cv::Mat& array) {
    const std::string bytes = encodeNpy(array);
    tango::test::writeBytes(m / rel, bytes);
    json meta = readJson(m / "map.json");
    meta["files"][rel] = {{"bytes", bytes.size()}, {"fnv1a64", fmt::format("{:016x}", fnv1a64(bytes))}};
    tango::test::writeBytes(m / "map.json", meta.dump());
  };
  const auto editMeta = [](const fs::path& m, const std::function<void(json&)>& edit) {
    json meta = readJson(m / "map.json");
    edit(meta);
    tango::test::writeBytes(m / "map.json", meta.dump());
  };
  expectRejected("missing", [](const fs::path& m) { fs::remove(m / "places/descriptors.npy"); }, "missing");
  expectRejected(
      "flip",
      [](const fs::path& m) {
        std::string s = tango::test::readBytes(m / "places/vocabulary.npy");
        s[s.size() - 3] ^= 0x55;
        tango::test::writeBytes(m / "places/vocabulary.npy", s);
      },
      "checksum");
  expectRejected(
      "rows", [&](const fs::path& m) { replace(m, "places/descriptors.npy", f.map.places.descriptors.rowRange(0, 4)); },
      "4 x 4096");
  expectRejected(
      "nan",
      [&](const fs::path& m) {
        cv::Mat d = f.map.places.descriptors.clone();
        d.at<float>(2, 7) = std::numeric_limits<float>::quiet_NaN();
        replace(m, "places/descriptors.npy", d);
      },
      "non-finite");
  expectRejected(
      "type",
      [&](const fs::path& m) {
        cv::Mat d;
        f.map.places.descriptors.convertTo(d, CV_64F);
        replace(m, "places/descriptors.npy", d);
      },
      "float32");
  expectRejected("kind", [&](const fs::path& m) { editMeta(m, [](json& j) { j["places"]["kind"] = "bow"; }); },
                 "places.kind");
  expectRejected("words", [&](const fs::path& m) { editMeta(m, [](json& j) { j["places"]["words"] = 7; }); },
                 "7 words");
  expectRejected("not_object", [&](const fs::path& m) { editMeta(m, [](json& j) { j["places"] = 5; }); },
                 "expected an object or null");
  expectRejected("version3", [&](const fs::path& m) { editMeta(m, [](json& j) { j["version"] = 3; }); },
                 "map version 3");
}

}  // namespace
}  // namespace tango::topomap
