#include "topomap/map_io.hpp"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/atomic_file.hpp"
#include "core/config.hpp"
#include "core/error.hpp"
#include "core/hash.hpp"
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
  AtomicDir out(dir);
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
std::string readListed(const fs::path& dir, const json& files, const std::string& rel) {
  require(files.contains(rel), "map.json lists no '{}'", rel);
  const fs::path p = dir / rel;
  require(fs::is_regular_file(p), "'{}' is missing", rel);
  const std::string bytes = readTextFile(p.string());
  const auto expected = files.at(rel).at("bytes").get<std::uint64_t>();
  require(bytes.size() == expected, "'{}' is {} bytes, map.json says {} (truncated or modified)", rel, bytes.size(),
          expected);
  const std::string hash = fmt::format("{:016x}", fnv1a64(bytes));
  require(hash == files.at(rel).at("fnv1a64").get<std::string>(), "'{}' checksum mismatch (corrupt)", rel);
  return bytes;
}

json parseJson(const std::string& bytes, const std::string& what) {
  try {
    return json::parse(bytes);
  } catch (const json::exception& e) {
    fail("'{}' is not valid JSON: {}", what, e.what());
  }
}

double finite(const json& j, const char* what) {
  const double v = j.get<double>();
  require(std::isfinite(v), "{} = {}: expected a finite number", what, v);
  return v;
}

perception::Segments segmentsFromJson(const json& j, int index, const CameraConfig& camera) {
  perception::Segments segs;
  segs.width = j.at("width").get<int>();
  segs.height = j.at("height").get<int>();
  // Checked before any mask is decoded, so a damaged size cannot ask for a huge buffer.
  require(segs.width == camera.width && segs.height == camera.height, "image {}: segments are {}x{}, camera {}x{}",
          index, segs.width, segs.height, camera.width, camera.height);
  for (const auto& s : j.at("segments")) {
    perception::Segment seg;
    const auto& b = s.at("bbox");
    require(b.size() == 4, "image {}: bbox has {} values: expected 4", index, b.size());
    seg.bbox = cv::Rect(b[0].get<int>(), b[1].get<int>(), b[2].get<int>(), b[3].get<int>());
    require(seg.bbox.x >= 0 && seg.bbox.y >= 0 && seg.bbox.width > 0 && seg.bbox.height > 0 &&
                seg.bbox.x + seg.bbox.width <= segs.width && seg.bbox.y + seg.bbox.height <= segs.height,
            "image {}: segment box outside the {}x{} image", index, segs.width, segs.height);
    seg.area = s.at("area").get<int>();
    const auto& c = s.at("centroid");
    require(c.size() == 2, "image {}: centroid has {} values: expected 2", index, c.size());
    seg.centroid = Vec2f(static_cast<float>(finite(c[0], "centroid.x")), static_cast<float>(finite(c[1], "centroid.y")));
    seg.instance_id = s.at("instance_id").get<std::uint32_t>();
    seg.mask = decodeRle(s.at("rle").get<std::vector<std::uint32_t>>(), seg.bbox.height, seg.bbox.width);
    if (s.contains("descriptor")) {
      seg.descriptor = s.at("descriptor").get<std::vector<float>>();
      for (float v : seg.descriptor) require(std::isfinite(v), "image {}: descriptor value not finite", index);
    }
    segs.items.push_back(std::move(seg));
  }
  segs.validate();
  return segs;
}

ObjectGraph graphFromJson(const json& j, int image_count) {
  std::vector<MapNode> nodes;
  for (const auto& n : j.at("nodes")) {
    require(n.is_array() && n.size() == 10, "graph.json: a node has {} fields: expected 10", n.size());
    MapNode nd;
    nd.image = n[0].get<int>();
    nd.segment = n[1].get<int>();
    nd.area = n[2].get<int>();
    nd.centroid = Vec2f(static_cast<float>(finite(n[3], "node centroid.x")), static_cast<float>(finite(n[4], "node centroid.y")));
    nd.bbox = cv::Rect(n[5].get<int>(), n[6].get<int>(), n[7].get<int>(), n[8].get<int>());
    nd.instance_id = n[9].get<std::uint32_t>();
    nodes.push_back(nd);
  }
  std::vector<MapEdge> edges;
  for (const auto& e : j.at("edges")) {
    require(e.is_array() && e.size() == 3, "graph.json: an edge has {} fields: expected 3", e.size());
    const int kind = e[2].get<int>();
    require(kind == 0 || kind == 1, "graph.json: edge kind {}: expected 0 (intra) or 1 (inter)", kind);
    edges.push_back({e[0].get<int>(), e[1].get<int>(), static_cast<EdgeKind>(kind)});
  }
  return ObjectGraph(image_count, std::move(nodes), std::move(edges));
}

TopoMap loadMapUnchecked(const fs::path& dir) {
  require(fs::is_directory(dir), "not a map folder");
  require(fs::is_regular_file(dir / "map.json"), "map.json is missing");
  const json meta = parseJson(readTextFile((dir / "map.json").string()), "map.json");
  require(meta.is_object() && meta.value("magic", std::string()) == kMapMagic,
          "map.json has no magic '{}': not a tango map", kMapMagic);
  const int version = meta.at("version").get<int>();
  require(version == 1 || version == kMapVersion, "map version {}: this tango reads versions 1 and {}", version,
          kMapVersion);
  TopoMap map;
  applyJson(fieldsOf(map.meta.camera), meta.at("camera"), "map.json camera");
  map.meta.camera.validate();
  applyJson(fieldsOf(map.meta.perception), meta.at("perception"), "map.json perception");
  // Version 1 predates perception.place: its classical and dnn maps get vlad, as those presets now do.
  if (version == 1 && !meta.at("perception").contains("place") && map.meta.perception.matcher != "gt")
    map.meta.perception.place = "vlad";
  map.meta.perception.validate();
  map.meta.window = meta.at("window").get<int>();
  map.meta.source = meta.at("source").get<std::string>();
  if (!meta.at("goal_instance_id").is_null()) map.meta.goal_instance_id = meta.at("goal_instance_id").get<std::uint32_t>();
  if (!meta.at("goal_node").is_null()) map.meta.goal_node = meta.at("goal_node").get<int>();
  const int image_count = meta.at("image_count").get<int>();
  require(image_count >= 1 && image_count <= 1'000'000, "image_count = {}: expected 1..1000000", image_count);
  const json& files = meta.at("files");
  const bool has_images = meta.at("has_images").get<bool>();
  for (int i = 0; i < image_count; ++i) {
    const std::string rel = "segments/" + imageName(i, "json");
    map.segments.push_back(segmentsFromJson(parseJson(readListed(dir, files, rel), rel), i, map.meta.camera));
    if (has_images) {
      const std::string png = readListed(dir, files, "images/" + imageName(i, "png"));
      cv::Mat bgr = cv::imdecode(cv::Mat(1, static_cast<int>(png.size()), CV_8UC1, const_cast<char*>(png.data())),
                                 cv::IMREAD_COLOR);
      require(!bgr.empty(), "images/{} cannot be decoded", imageName(i, "png"));
      cv::Mat rgb;
      cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
      map.images.push_back(rgb);
    }
  }
  map.graph = graphFromJson(parseJson(readListed(dir, files, "graph.json"), "graph.json"), image_count);
  require(map.graph.nodeCount() == meta.at("node_count").get<int>(), "graph.json has {} nodes, map.json says {}",
          map.graph.nodeCount(), meta.at("node_count").get<int>());
  require(map.graph.edges().size() == meta.at("edge_count").get<std::size_t>(),
          "graph.json has {} distinct edges, map.json says {}", map.graph.edges().size(),
          meta.at("edge_count").get<std::size_t>());
  // Version 1 has no place descriptors: the localiser computes them from the map images.
  if (version >= 2)
    map.places = loadPlaces(
        meta.at("places"), [&](const std::string& rel) { return readListed(dir, files, rel); }, image_count);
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
