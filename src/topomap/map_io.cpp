#include "topomap/map_io.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/atomic_file.hpp"
#include "core/config.hpp"
#include "core/error.hpp"
#include "core/file_io.hpp"
#include "core/hash.hpp"
#include "core/image_io.hpp"
#include "core/json_reader.hpp"
#include "topomap/map_places_io.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace tango::topomap {

std::vector<std::uint32_t> encodeRle(const cv::Mat& mask) {
  require(mask.type() == CV_8UC1, "rle: mask type {}: expected CV_8UC1", mask.type());
  std::vector<std::uint32_t> counts;
  std::uint8_t current = 0;
  std::uint32_t run = 0;
  for (int r = 0; r < mask.rows; ++r) {
    const auto* row = mask.ptr<std::uint8_t>(r);
    for (int c = 0; c < mask.cols; ++c) {
      const std::uint8_t v = row[c] ? 1 : 0;
      if (v != current) {
        counts.push_back(run);
        run = 0;
        current = v;
      }
      ++run;
    }
  }
  counts.push_back(run);
  return counts;
}

cv::Mat decodeRle(const std::vector<std::uint32_t>& counts, int rows, int cols) {
  require(rows > 0 && cols > 0, "rle: size {}x{}: expected positive", cols, rows);
  std::uint64_t sum = 0;
  for (auto c : counts) sum += c;
  require(sum == static_cast<std::uint64_t>(rows) * cols, "rle: runs cover {} pixels, mask has {}", sum,
          static_cast<std::uint64_t>(rows) * cols);
  cv::Mat mask(rows, cols, CV_8UC1);
  auto* p = mask.ptr<std::uint8_t>();  // freshly allocated: continuous
  std::uint8_t v = 0;
  for (auto c : counts) {
    std::fill(p, p + c, v);
    p += c;
    v = v ? 0 : 255;
  }
  return mask;
}

namespace {

std::string imageName(int i, const char* ext) { return fmt::format("{:05d}.{}", i, ext); }

json fileEntry(const std::string& bytes) {
  return {{"bytes", bytes.size()}, {"fnv1a64", fmt::format("{:016x}", fnv1a64(bytes))}};
}

template <class C>
json configJson(const C& config) {
  C copy = config;
  return toJson(fieldsOf(copy));
}

json segmentsJson(const perception::Segments& segs) {
  json items = json::array();
  for (const auto& s : segs.items) {
    json j = {{"bbox", {s.bbox.x, s.bbox.y, s.bbox.width, s.bbox.height}},
              {"area", s.area},
              {"centroid", {s.centroid.x(), s.centroid.y()}},
              {"instance_id", s.instance_id},
              {"rle", encodeRle(s.mask)}};
    if (!s.descriptor.empty()) j["descriptor"] = s.descriptor;
    items.push_back(std::move(j));
  }
  return {{"width", segs.width}, {"height", segs.height}, {"segments", std::move(items)}};
}

}  // namespace

void saveMap(const TopoMap& map, const fs::path& dir) {
  map.validate();
  AtomicDir out(dir, kMapMagic);
  json files = json::object();
  auto put = [&](const std::string& rel, const std::string& bytes) {
    writeFileAtomic(out.path() / rel, bytes);
    files[rel] = fileEntry(bytes);
  };
  json nodes = json::array(), edges = json::array();
  for (const auto& n : map.graph.nodes())
    nodes.push_back({n.image, n.segment, n.area, n.centroid.x(), n.centroid.y(), n.bbox.x, n.bbox.y, n.bbox.width,
                     n.bbox.height, n.instance_id});
  for (const auto& e : map.graph.edges()) edges.push_back({e.a, e.b, static_cast<int>(e.kind)});
  put("graph.json", json{{"nodes", std::move(nodes)}, {"edges", std::move(edges)}}.dump());
  for (int i = 0; i < map.imageCount(); ++i) {
    put("segments/" + imageName(i, "json"), segmentsJson(map.segments[i]).dump());
    if (!map.images.empty()) {
      cv::Mat bgr;
      cv::cvtColor(map.images[i], bgr, cv::COLOR_RGB2BGR);
      std::vector<uchar> png;
      require(cv::imencode(".png", bgr, png), "map: cannot encode teach image {}", i);
      put("images/" + imageName(i, "png"), std::string(png.begin(), png.end()));
    }
  }
  json meta = {{"magic", kMapMagic},
               {"version", kMapVersion},
               {"camera", configJson(map.meta.camera)},
               {"perception", configJson(map.meta.perception)},
               {"window", map.meta.window},
               {"source", map.meta.source},
               {"image_count", map.imageCount()},
               {"node_count", map.graph.nodeCount()},
               {"edge_count", map.graph.edges().size()},
               {"has_images", !map.images.empty()}};
  meta["places"] = savePlaces(map.places, put);
  meta["files"] = std::move(files);
  meta["goal_instance_id"] = map.meta.goal_instance_id ? json(*map.meta.goal_instance_id) : json(nullptr);
  meta["goal_node"] = map.meta.goal_node ? json(*map.meta.goal_node) : json(nullptr);
  writeFileAtomic(out.path() / "map.json", meta.dump(2));
  out.commit();
}

namespace {

// Reads one listed file and checks its size and checksum against map.json.
std::string readListed(const JsonReader& r, const fs::path& dir, const json& files, const std::string& rel) {
  require(files.contains(rel), "map.json lists no '{}'", rel);
  const json& entry = r.object(files, rel.c_str(), "files." + rel);
  const std::uint64_t expected = r.uint64(entry, "bytes", "files." + rel + ".bytes");
  const std::string hash = r.string(entry, "fnv1a64", "files." + rel + ".fnv1a64");
  const fs::path p = dir / rel;
  std::error_code ec;
  require(fs::exists(p, ec) || ec, "'{}' is missing", rel);
  const std::string bytes = readFile(p, kMaxDataFileBytes);  // symlink loops, folders, devices: errors
  require(bytes.size() == expected, "'{}' is {} bytes, map.json says {} (truncated or modified)", rel, bytes.size(),
          expected);
  require(fmt::format("{:016x}", fnv1a64(bytes)) == hash, "'{}' checksum mismatch (corrupt)", rel);
  return bytes;
}

json parseJson(const std::string& bytes, const std::string& what) { return parseJsonText(bytes, "'" + what + "'"); }

float finiteFloat(const JsonReader& r, const json& v, const std::string& path) {
  const double d = r.numberValue(v, path);
  require(std::abs(d) <= std::numeric_limits<float>::max(), "{}: '{}' = {}: expected a float", r.origin, path, d);
  return static_cast<float>(d);
}

// Every number is range-checked before use, so a damaged box cannot overflow the bounds
// check or ask for a huge mask, and the run lengths are checked before decoding.
perception::Segments segmentsFromJson(const json& j, const std::string& rel, const CameraConfig& camera) {
  const JsonReader r{rel};
  require(j.is_object(), "{}: expected a JSON object", rel);
  perception::Segments segs;
  segs.width = r.integer(j, "width", "width");
  segs.height = r.integer(j, "height", "height");
  require(segs.width == camera.width && segs.height == camera.height, "{}: segments are {}x{}, camera {}x{}", rel,
          segs.width, segs.height, camera.width, camera.height);
  const json& items = r.array(j, "segments", "segments");
  for (std::size_t i = 0; i < items.size(); ++i) {
    const json& s = items[i];
    const std::string key = fmt::format("segments[{}]", i);
    require(s.is_object(), "{}: '{}': expected an object", rel, key);
    perception::Segment seg;
    const json& b = r.arrayOf(r.at(s, "bbox", key + ".bbox"), 4, key + ".bbox");
    const int x = static_cast<int>(r.integerValue(b[0], key + ".bbox[0]", 0, segs.width - 1));
    const int y = static_cast<int>(r.integerValue(b[1], key + ".bbox[1]", 0, segs.height - 1));
    const int w = static_cast<int>(r.integerValue(b[2], key + ".bbox[2]", 1, segs.width - x));
    const int h = static_cast<int>(r.integerValue(b[3], key + ".bbox[3]", 1, segs.height - y));
    seg.bbox = cv::Rect(x, y, w, h);
    seg.area = r.integerIn(s, "area", key + ".area", 0, w * h);
    const json& c = r.arrayOf(r.at(s, "centroid", key + ".centroid"), 2, key + ".centroid");
    seg.centroid = Vec2f(finiteFloat(r, c[0], key + ".centroid[0]"), finiteFloat(r, c[1], key + ".centroid[1]"));
    seg.instance_id = r.uint32(s, "instance_id", key + ".instance_id");
    const json& rle = r.array(s, "rle", key + ".rle");
    std::vector<std::uint32_t> counts;
    counts.reserve(rle.size());
    for (std::size_t k = 0; k < rle.size(); ++k) counts.push_back(r.uint32Value(rle[k], fmt::format("{}.rle[{}]", key, k)));
    seg.mask = decodeRle(counts, h, w);
    if (s.contains("descriptor")) {
      const json& d = r.array(s, "descriptor", key + ".descriptor");
      for (std::size_t k = 0; k < d.size(); ++k)
        seg.descriptor.push_back(finiteFloat(r, d[k], fmt::format("{}.descriptor[{}]", key, k)));
    }
    segs.items.push_back(std::move(seg));
  }
  segs.validate();
  return segs;
}

ObjectGraph graphFromJson(const json& j, int image_count) {
  const JsonReader r{"graph.json"};
  require(j.is_object(), "graph.json: expected a JSON object");
  std::vector<MapNode> nodes;
  const json& node_list = r.array(j, "nodes", "nodes");
  for (std::size_t i = 0; i < node_list.size(); ++i) {
    const std::string key = fmt::format("nodes[{}]", i);
    const json& n = node_list[i];
    require(n.is_array() && n.size() == 10, "graph.json: a node has {} fields: expected 10", n.is_array() ? n.size() : 0);
    MapNode nd;
    nd.image = static_cast<int>(r.integerValue(n[0], key + "[0] (image)", 0, image_count - 1));
    nd.segment = static_cast<int>(r.integerValue(n[1], key + "[1] (segment)", 0));
    nd.area = static_cast<int>(r.integerValue(n[2], key + "[2] (area)", 0));
    nd.centroid = Vec2f(finiteFloat(r, n[3], key + "[3] (centroid x)"), finiteFloat(r, n[4], key + "[4] (centroid y)"));
    int box[4];
    for (int k = 0; k < 4; ++k) box[k] = static_cast<int>(r.integerValue(n[5 + k], fmt::format("{}[{}] (bbox)", key, 5 + k)));
    nd.bbox = cv::Rect(box[0], box[1], box[2], box[3]);
    nd.instance_id = r.uint32Value(n[9], key + "[9] (instance id)");
    nodes.push_back(nd);
  }
  std::vector<MapEdge> edges;
  const json& edge_list = r.array(j, "edges", "edges");
  const auto last_node = static_cast<std::int64_t>(nodes.size()) - 1;
  for (std::size_t i = 0; i < edge_list.size(); ++i) {
    const std::string key = fmt::format("edges[{}]", i);
    const json& e = edge_list[i];
    require(e.is_array() && e.size() == 3, "graph.json: an edge has {} fields: expected 3", e.is_array() ? e.size() : 0);
    const int a = static_cast<int>(r.integerValue(e[0], key + "[0]", 0, last_node));
    const int b = static_cast<int>(r.integerValue(e[1], key + "[1]", 0, last_node));
    const int kind = static_cast<int>(r.integerValue(e[2], key + "[2] (kind: 0 intra, 1 inter, 2 sequence)", 0, 2));
    edges.push_back({a, b, static_cast<EdgeKind>(kind)});
  }
  return ObjectGraph(image_count, std::move(nodes), std::move(edges));
}

TopoMap loadMapUnchecked(const fs::path& dir) {
  std::error_code ec;
  require(fs::is_directory(dir, ec), "not a map folder");
  require(fs::exists(dir / "map.json", ec) || ec, "map.json is missing");
  const json meta = parseJson(readTextFile((dir / "map.json").string()), "map.json");
  require(meta.is_object() && meta.contains("magic") && meta.at("magic") == kMapMagic,
          "map.json has no magic '{}': not a tango map", kMapMagic);
  const JsonReader r{"map.json"};
  const int version = r.integer(meta, "version", "version");
  require(version == 1 || version == kMapVersion, "map version {}: this tango reads versions 1 and {}", version,
          kMapVersion);
  TopoMap map;
  r.config(meta, "camera", "camera", map.meta.camera, /*complete=*/true);
  r.config(meta, "perception", "perception", map.meta.perception);
  // Version 1 predates perception.place: its classical and dnn maps get vlad, as those presets now do.
  if (version == 1 && !meta.at("perception").contains("place") && map.meta.perception.matcher != perception::Backend::kGt) {
    map.meta.perception.place = perception::PlaceBackend::kVlad;
    map.meta.perception.validate();
  }
  map.meta.window = r.integerIn(meta, "window", "window", 1, 1000);
  map.meta.source = r.string(meta, "source", "source");
  if (!r.at(meta, "goal_instance_id", "goal_instance_id").is_null())
    map.meta.goal_instance_id = r.uint32(meta, "goal_instance_id", "goal_instance_id");
  if (!r.at(meta, "goal_node", "goal_node").is_null())
    map.meta.goal_node = r.integerIn(meta, "goal_node", "goal_node", 0, std::numeric_limits<int>::max());
  const int image_count = r.integerIn(meta, "image_count", "image_count", 1, 1'000'000);
  const json& files = r.object(meta, "files", "files");
  const bool has_images = r.boolean(meta, "has_images", "has_images");
  const int node_count = r.integerIn(meta, "node_count", "node_count", 0, std::numeric_limits<int>::max());
  const std::uint64_t edge_count = r.uint64(meta, "edge_count", "edge_count");
  for (int i = 0; i < image_count; ++i) {
    const std::string rel = "segments/" + imageName(i, "json");
    map.segments.push_back(segmentsFromJson(parseJson(readListed(r, dir, files, rel), rel), rel, map.meta.camera));
    if (has_images) {
      const std::string name = "images/" + imageName(i, "png");
      map.images.push_back(decodeImage(readListed(r, dir, files, name), "'" + name + "'", cv::IMREAD_COLOR));
      cv::cvtColor(map.images.back(), map.images.back(), cv::COLOR_BGR2RGB);
    }
  }
  map.graph = graphFromJson(parseJson(readListed(r, dir, files, "graph.json"), "graph.json"), image_count);
  require(map.graph.nodeCount() == node_count, "graph.json has {} nodes, map.json says {}", map.graph.nodeCount(),
          node_count);
  require(map.graph.edges().size() == edge_count, "graph.json has {} distinct edges, map.json says {}",
          map.graph.edges().size(), edge_count);
  // Version 1 has no place descriptors: the localiser computes them from the map images.
  if (version >= 2)
    map.places = loadPlaces(
        r.at(meta, "places", "places"), [&](const std::string& rel) { return readListed(r, dir, files, rel); },
        image_count);
  map.validate();
  return map;
}

}  // namespace

TopoMap loadMap(const fs::path& dir) {
  try {
    return loadMapUnchecked(dir);
  } catch (const Error& e) {
    fail("map '{}': {}", dir.string(), e.what());
  } catch (const json::exception& e) {
    fail("map '{}': malformed field: {}", dir.string(), e.what());
  } catch (const cv::Exception& e) {
    fail("map '{}': cannot decode: {}", dir.string(), e.what());
  }
}

}  // namespace tango::topomap
