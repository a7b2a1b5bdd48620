#include "topomap/map_io.hpp"

#include <gtest/gtest.h>

#include <functional>

#include <opencv2/core.hpp>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/hash.hpp"
#include "test_util.hpp"
#include "topomap_fixtures.hpp"

namespace tango::topomap {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

void expectSameMap(const TopoMap& a, const TopoMap& b) {
  ASSERT_EQ(a.imageCount(), b.imageCount());
  EXPECT_EQ(a.graph.edges(), b.graph.edges());
  ASSERT_EQ(a.graph.nodeCount(), b.graph.nodeCount());
  for (int n = 0; n < a.graph.nodeCount(); ++n) {
    const auto &x = a.graph.node(n), &y = b.graph.node(n);
    EXPECT_EQ(x.image, y.image);
    EXPECT_EQ(x.segment, y.segment);
    EXPECT_EQ(x.area, y.area);
    EXPECT_EQ(x.bbox, y.bbox);
    EXPECT_EQ(x.instance_id, y.instance_id);
    EXPECT_FLOAT_EQ(x.centroid.x(), y.centroid.x());
  }
  for (int i = 0; i < a.imageCount(); ++i) {
    ASSERT_EQ(a.segments[i].size(), b.segments[i].size());
    for (std::size_t j = 0; j < a.segments[i].size(); ++j) {
      EXPECT_EQ(cv::norm(a.segments[i].items[j].mask != b.segments[i].items[j].mask, cv::NORM_INF), 0);
      EXPECT_EQ(a.segments[i].items[j].descriptor, b.segments[i].items[j].descriptor);
    }
  }
  ASSERT_EQ(a.images.size(), b.images.size());
  for (std::size_t i = 0; i < a.images.size(); ++i) EXPECT_EQ(cv::norm(a.images[i], b.images[i], cv::NORM_INF), 0);
  EXPECT_EQ(a.meta.goal_instance_id, b.meta.goal_instance_id);
  EXPECT_EQ(a.meta.goal_node, b.meta.goal_node);
  EXPECT_EQ(a.meta.window, b.meta.window);
  EXPECT_EQ(a.meta.camera.hfov_deg, b.meta.camera.hfov_deg);
  EXPECT_EQ(a.meta.perception.segmenter, b.meta.perception.segmenter);
}

TEST(Rle, RoundTripsAndRejectsBadRuns) {
  cv::Mat m(7, 9, CV_8UC1, cv::Scalar(0));
  m(cv::Rect(0, 0, 1, 1)) = 1;
  m(cv::Rect(3, 2, 4, 3)) = 255;
  const auto rle = encodeRle(m);
  EXPECT_EQ(rle.front(), 0u);  // the first pixel is set: a leading empty run of zeros
  EXPECT_EQ(cv::norm(decodeRle(rle, 7, 9) != (m != 0), cv::NORM_INF), 0);
  EXPECT_THROW(decodeRle({3, 4}, 7, 9), Error);
  EXPECT_THROW(decodeRle(rle, 0, 9), Error);
}

TEST(MapIo, SaveLoadRoundTripIsEqual) {
  auto f = test::makeGtFixture(8);
  f.map.meta.goal_node = f.map.graph.nodeCount() - 1;
  f.map.segments[3].items[0].descriptor = {0.25f, -1.5f, 3.0f};
  const fs::path dir = tango::test::tempDir("map");
  saveMap(f.map, dir / "m");
  expectSameMap(f.map, loadMap(dir / "m"));
  // Saving again over an existing map replaces it atomically.
  saveMap(f.map, dir / "m");
  expectSameMap(f.map, loadMap(dir / "m"));
}

// Rewrites a listed file and updates its checksum in map.json, so the damage reaches
// the semantic checks instead of the checksum.
void rewriteListed(const fs::path& map, const std::string& rel, const std::string& bytes) {
  tango::test::writeBytes(map / rel, bytes);
  json meta = json::parse(tango::test::readBytes(map / "map.json"));
  meta["files"][rel] = {{"bytes", bytes.size()}, {"fnv1a64", fmt::format("{:016x}", fnv1a64(bytes))}};
  tango::test::writeBytes(map / "map.json", meta.dump());
}

void expectRejected(const fs::path& map, const std::string& what) {
  try {
    loadMap(map);
    ADD_FAILURE() << "accepted: " << what;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

// Saves `map` to `m`, edits one of its JSON files and expects loadMap to reject it. Listed
// files get a matching checksum, so the damage reaches the field checks.
void expectEditRejected(const TopoMap& map, const fs::path& m, const std::string& file,
                        const std::function<void(json&)>& edit, const std::string& needle) {
  saveMap(map, m);
  json j = json::parse(tango::test::readBytes(m / file));
  edit(j);
  if (file == "map.json")
    tango::test::writeBytes(m / file, j.dump());
  else
    rewriteListed(m, file, j.dump());
  expectRejected(m, needle);
}

TEST(MapIo, RejectsDamagedMapsWithClearMessages) {
  const auto f = test::makeGtFixture(4);
  const fs::path root = tango::test::tempDir("damage");
  auto fresh = [&](const std::string& name) {
    saveMap(f.map, root / name);
    return root / name;
  };
  const auto rejectsJsonEdit = [&](const std::string& name, const std::string& file,
                                   const std::function<void(json&)>& edit, const std::string& needle) {
    expectEditRejected(f.map, root / name, file, edit, needle);
  };
  expectRejected(root / "nothing", "not a map folder");
  {
    const fs::path m = fresh("no_meta");
    fs::remove(m / "map.json");
    expectRejected(m, "map.json is missing");
  }
  {
    const fs::path m = fresh("magic");
    std::string s = tango::test::readBytes(m / "map.json");
    s.replace(s.find("tango-topomap"), 5, "xxxxx");
    tango::test::writeBytes(m / "map.json", s);
    expectRejected(m, "not a tango map");
  }
  rejectsJsonEdit("version", "map.json", [](json& j) { j["version"] = 99; }, "map version 99");
  {
    const fs::path m = fresh("meta_trunc");
    const std::string s = tango::test::readBytes(m / "map.json");
    tango::test::writeBytes(m / "map.json", s.substr(0, s.size() / 2));
    expectRejected(m, "not valid JSON");
  }
  {
    const fs::path m = fresh("graph_trunc");
    const std::string s = tango::test::readBytes(m / "graph.json");
    tango::test::writeBytes(m / "graph.json", s.substr(0, s.size() - 10));
    expectRejected(m, "truncated");
  }
  {
    const fs::path m = fresh("flip");
    std::string s = tango::test::readBytes(m / "segments/00001.json");
    s[s.size() / 2] = s[s.size() / 2] == '1' ? '2' : '1';
    tango::test::writeBytes(m / "segments/00001.json", s);
    expectRejected(m, "checksum");
  }
  {
    const fs::path m = fresh("missing_image");
    fs::remove(m / "images/00002.png");
    expectRejected(m, "missing");
  }
  rejectsJsonEdit("edge_range", "graph.json", [](json& j) { j["edges"][0][1] = 100000; }, "edges[0][1]' = 100000");
  rejectsJsonEdit(
      "edge_dup", "graph.json",
      [](json& j) {
        j["edges"].push_back(j["edges"][0]);  // merged on load: one edge fewer than listed
        j["edges"].erase(j["edges"].begin() + 1);
      },
      "distinct edges");
  rejectsJsonEdit("edge_kind", "graph.json", [](json& j) { j["edges"][0][2] = 5; }, "(kind: 0 intra, 1 inter, 2 sequence)' = 5");
  rejectsJsonEdit("node_type", "graph.json", [](json& j) { j["nodes"][0][3] = "left"; },
                  "nodes[0][3] (centroid x)' = \"left\": expected a finite number");
  rejectsJsonEdit("rle", "segments/00000.json", [](json& j) { j["segments"][0]["rle"].push_back(5); }, "runs cover");
  rejectsJsonEdit("area", "segments/00000.json", [](json& j) { j["segments"][0]["area"] = 3; }, "area 3");
  rejectsJsonEdit("bbox", "segments/00000.json", [](json& j) { j["segments"][0]["bbox"][0] = 1000; },
                  "segments[0].bbox[0]' = 1000: expected an integer in [0, 319]");
  rejectsJsonEdit("seg_size", "segments/00002.json", [](json& j) { j["width"] = 1 << 30; },
                  "segments are 1073741824x240");
  rejectsJsonEdit("camera", "map.json", [](json& j) { j["camera"]["hfov_deg"] = -5; }, "hfov_deg");
  rejectsJsonEdit("goal", "map.json", [](json& j) { j["goal_node"] = 123456; }, "goal node 123456");
}

// The issue 15 findings: each loaded (or overflowed) before, now an error naming the field.
TEST(MapIo, FieldsOfTheWrongTypeOrRangeAreErrors) {
  const auto f = test::makeGtFixture(3);
  const fs::path root = tango::test::tempDir("fields");
  int n = 0;
  const auto rejects = [&](const std::string& file, const std::function<void(json&)>& edit,
                           const std::string& needle) {
    expectEditRejected(f.map, root / std::to_string(n++), file, edit, needle);
  };
  rejects("map.json", [](json& j) { j["window"] = -1; }, "'window' = -1: expected an integer in [1, 1000]");
  rejects("map.json", [](json& j) { j["version"] = true; }, "'version' = true: expected an integer");
  rejects("map.json", [](json& j) { j["goal_instance_id"] = -1; }, "'goal_instance_id' = -1: expected an unsigned");
  rejects("map.json", [](json& j) { j["camera"] = json::object(); }, "missing key 'camera.hfov_deg'");
  rejects("map.json", [](json& j) { j["has_images"] = 1; }, "'has_images' = 1: expected true or false");
  rejects("map.json", [](json& j) { j["image_count"] = "3"; }, "'image_count' = \"3\"");
  rejects("map.json", [](json& j) { j["files"]["graph.json"]["bytes"] = -5; }, "files.graph.json.bytes");
  // x + width overflowed int and passed the bounds check, then a 2 GB mask was allocated.
  rejects("segments/00000.json", [](json& j) { j["segments"][0]["bbox"] = {2147483647, 0, 2147483647, 1}; },
          "bbox[0]' = 2147483647: expected an integer in [0, 319]");
  rejects("segments/00000.json", [](json& j) { j["segments"][0]["bbox"] = {300, 0, 100, 1}; },
          "bbox[2]' = 100: expected an integer in [1, 20]");
  rejects("segments/00000.json", [](json& j) { j["segments"][0]["rle"] = {-1, 5}; }, "rle[0]' = -1");
  rejects("segments/00000.json", [](json& j) { j["segments"][0]["instance_id"] = 1.5; }, "instance_id' = 1.5");
  rejects("segments/00000.json", [](json& j) { j["segments"][0]["descriptor"] = {1e300}; }, "expected a float");
  rejects("graph.json", [](json& j) { j["nodes"][0][0] = true; }, "nodes[0][0] (image)' = true");
}

// Before: a symlink loop in a map folder escaped as std::filesystem_error (exit 2).
TEST(MapIo, LinksToLoopsAndDevicesAreErrors) {
  const auto f = test::makeGtFixture(2);
  const fs::path root = tango::test::tempDir("links");
  saveMap(f.map, root / "loop");
  fs::remove(root / "loop" / "segments" / "00001.json");
  fs::create_symlink(root / "loop" / "segments" / "00001.json", root / "loop" / "segments" / "00001.json");
  expectRejected(root / "loop", "symbolic links");
  saveMap(f.map, root / "zero");
  fs::remove(root / "zero" / "graph.json");
  fs::create_symlink("/dev/zero", root / "zero" / "graph.json");
  expectRejected(root / "zero", "not a regular file");
  saveMap(f.map, root / "meta");
  fs::remove(root / "meta" / "map.json");
  fs::create_symlink("/dev/zero", root / "meta" / "map.json");
  expectRejected(root / "meta", "not a regular file");
}

// Before: saveMap replaced whatever was at `dir` (TopoMap.save onto a regular file too).
TEST(MapIo, SaveRefusesFoldersAndFilesTangoDidNotWrite) {
  const auto f = test::makeGtFixture(2);
  const fs::path root = tango::test::tempDir("save");
  fs::create_directories(root / "mine");
  tango::test::writeBytes(root / "mine" / "notes.txt", "mine");
  tango::test::writeBytes(root / "file", "mine");
  EXPECT_THROW(saveMap(f.map, root / "mine"), Error);
  EXPECT_THROW(saveMap(f.map, root / "file"), Error);
  EXPECT_EQ(tango::test::readBytes(root / "mine" / "notes.txt"), "mine");
  EXPECT_EQ(tango::test::readBytes(root / "file"), "mine");
}

TEST(MapIo, RefusesToSaveAnInconsistentMap) {
  auto f = test::makeGtFixture(3);
  f.map.segments[1].items.pop_back();
  EXPECT_THROW(saveMap(f.map, tango::test::tempDir("bad") / "m"), Error);
  EXPECT_FALSE(fs::exists(tango::test::tempDir("bad") / "m"));
}

}  // namespace
}  // namespace tango::topomap
