#include "sim/dataset.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "core/atomic_file.hpp"
#include "core/config.hpp"
#include "core/error.hpp"
#include "sim/json_fields.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace tango::sim {
namespace {

const char* const kImageDirs[] = {"images", "depth", "instances"};

fs::path framePath(const fs::path& dir, const char* kind, int index) {
  return dir / kind / fmt::format("{:05d}.png", index);
}

cv::Mat metresToMm(const cv::Mat& depth_m) {
  cv::Mat mm;
  depth_m.convertTo(mm, CV_16UC1, 1000.0);
  return mm;
}

cv::Mat mmToMetres(const cv::Mat& depth_mm) {
  cv::Mat m;
  depth_mm.convertTo(m, CV_32FC1, 0.001);
  return m;
}

const char* sceneKindName(SceneRef::Kind kind) {
  switch (kind) {
    case SceneRef::Kind::kHouse: return "house";
    case SceneRef::Kind::kMesh: return "mesh";
    case SceneRef::Kind::kHm3d: return "hm3d";
  }
  return "?";
}

std::string fingerprintText(std::uint64_t fingerprint) { return fmt::format("{:016x}", fingerprint); }

std::uint64_t parseFingerprint(const std::string& fp, const std::string& origin, const std::string& key) {
  require(fp.size() == 16 && fp.find_first_not_of("0123456789abcdef") == std::string::npos,
          "{}: {} = '{}': expected 16 lower-case hex digits", origin, key, fp);
  return std::stoull(fp, nullptr, 16);
}

json poseToJson(const Pose& pose) { return {{"position", vec3ToJson(pose.position)}, {"yaw_rad", pose.yaw_rad}}; }

json startToJson(const StartState& s) { return {{"index", s.index}, {"geodesic_m", s.geodesic_m}}; }

StartState startFromJson(const JsonReader& r, const json& j, const std::string& key) {
  return {r.integer(j, "index", key + ".index"), r.number(j, "geodesic_m", key + ".geodesic_m")};
}

void checkFrame(const Observation& f, int i, const Episode& episode) {
  validateObservation(f, "saveEpisode");
  require(!f.depth.empty() && !f.instances.empty(), "episode '{}': frame {} lacks depth or instance ids", episode.id, i);
  require(f.rgb.cols == episode.teach_camera.width && f.rgb.rows == episode.teach_camera.height,
          "episode '{}': frame {} is {}x{}, expected the teach camera's {}x{}", episode.id, i, f.rgb.cols, f.rgb.rows,
          episode.teach_camera.width, episode.teach_camera.height);
  require(cv::checkRange(f.depth, true, nullptr, 0.0, 65.535), "episode '{}': frame {} depth not finite in [0, 65.535] m",
          episode.id, i);
  double lo = 0, hi = 0;
  cv::minMaxLoc(f.instances, &lo, &hi);
  require(lo >= 0 && hi <= 65535, "episode '{}': frame {} instance ids in [{}, {}], expected [0, 65535]", episode.id, i,
          lo, hi);
}

std::size_t countPngs(const fs::path& dir) {
  if (!fs::is_directory(dir)) return 0;
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".png") ++n;
  return n;
}

cv::Mat readFrameImage(const fs::path& path, int type, const Episode& episode) {
  const cv::Mat image = readImage(path);
  require(image.type() == type || (type == CV_8UC3 && image.type() == CV_8UC4),
          "'{}': image type {} ({} channels, depth {}), expected {}", path.string(), image.type(), image.channels(),
          image.depth(), type == CV_8UC3 ? "8-bit RGB" : "16-bit single channel");
  require(image.cols == episode.teach_camera.width && image.rows == episode.teach_camera.height,
          "'{}': {}x{} pixels, expected the teach camera's {}x{}", path.string(), image.cols, image.rows,
          episode.teach_camera.width, episode.teach_camera.height);
  return image;
}

}  // namespace

cv::Mat quantizeDepth(const cv::Mat& depth_m) {
  require(depth_m.type() == CV_32FC1, "quantizeDepth: depth type {}, expected CV_32FC1", depth_m.type());
  return mmToMetres(metresToMm(depth_m));
}

json episodeToJson(const Episode& e) {
  json poses = json::array();
  for (const auto& p : e.teach_poses) poses.push_back(poseToJson(p));
  json alt = nullptr;
  if (e.alt_goal)
    alt = {{"instance_id", e.alt_goal->instance_id}, {"category", e.alt_goal->category},
           {"image_index", e.alt_goal->image_index},  {"position", vec3ToJson(e.alt_goal->position)},
           {"score", e.alt_goal->score}};
  return {
      {"format", "tango-episode"},
      {"version", kEpisodeFormatVersion},
      {"id", e.id},
      {"scene",
       {{"kind", sceneKindName(e.scene.kind)},
        {"house_seed", e.scene.house_seed},
        {"house", configToJson(e.scene.house)},
        {"mesh_path", e.scene.mesh_path},
        {"semantic_mesh_path", e.scene.semantic_mesh_path},
        {"semantic_table_path", e.scene.semantic_table_path},
        {"mesh_import", configToJson(e.scene.mesh_import)},
        {"fingerprint", fingerprintText(e.scene.fingerprint)}}},
      {"navmesh", configToJson(e.navmesh)},
      {"generator_seed", e.seed},
      {"goal",
       {{"instance_id", e.goal_instance_id},
        {"category", e.goal_category},
        {"position", vec3ToJson(e.goal_position)},
        {"object_center", vec3ToJson(e.goal_object_center)}}},
      {"teach", {{"camera", configToJson(e.teach_camera)}, {"poses", poses}, {"geodesic_to_goal_m", e.teach_geodesic_m}}},
      {"robot_camera", configToJson(e.robot_camera)},
      {"starts", {{"easy", startToJson(e.start_easy)}, {"hard", startToJson(e.start_hard)}, {"full", startToJson(e.start_full)}}},
      {"success", {{"distance_m", e.success_distance_m}, {"max_steps", e.max_steps}}},
      {"alt_goal", alt},
  };
}

Episode episodeFromJson(const json& j, const std::string& origin) {
  const JsonReader r{origin};
  const int version = r.checkFormat(j, "tango-episode", 2, kEpisodeFormatVersion);
  Episode e;
  e.id = r.string(j, "id", "id");
  const json& scene = r.object(j, "scene", "scene");
  const std::string kind = r.string(scene, "kind", "scene.kind");
  require(kind == "house" || kind == "mesh" || (kind == "hm3d" && version >= 3),
          "{}: scene.kind = '{}': expected 'house', 'mesh' or 'hm3d'", origin, kind);
  e.scene.kind = kind == "house" ? SceneRef::Kind::kHouse : kind == "mesh" ? SceneRef::Kind::kMesh : SceneRef::Kind::kHm3d;
  e.scene.house_seed = r.uint64(scene, "house_seed", "scene.house_seed");
  r.config(scene, "house", "scene.house", e.scene.house);
  e.scene.mesh_path = r.string(scene, "mesh_path", "scene.mesh_path");
  if (version >= 3) {
    e.scene.semantic_mesh_path = r.string(scene, "semantic_mesh_path", "scene.semantic_mesh_path");
    e.scene.semantic_table_path = r.string(scene, "semantic_table_path", "scene.semantic_table_path");
  }
  require(e.scene.kind != SceneRef::Kind::kHm3d ||
              (!e.scene.mesh_path.empty() && !e.scene.semantic_mesh_path.empty() && !e.scene.semantic_table_path.empty()),
          "{}: scene of kind 'hm3d' needs mesh_path, semantic_mesh_path and semantic_table_path", origin);
  r.config(scene, "mesh_import", "scene.mesh_import", e.scene.mesh_import);
  e.scene.fingerprint = parseFingerprint(r.string(scene, "fingerprint", "scene.fingerprint"), origin,
                                        "scene.fingerprint");
  r.config(j, "navmesh", "navmesh", e.navmesh);
  e.seed = r.uint64(j, "generator_seed", "generator_seed");

  const json& goal = r.object(j, "goal", "goal");
  e.goal_instance_id = r.uint32(goal, "instance_id", "goal.instance_id");
  e.goal_category = r.string(goal, "category", "goal.category");
  e.goal_position = r.vec3(goal, "position", "goal.position");
  e.goal_object_center = r.vec3(goal, "object_center", "goal.object_center");

  const json& teach = r.object(j, "teach", "teach");
  r.config(teach, "camera", "teach.camera", e.teach_camera);
  const json& poses = r.array(teach, "poses", "teach.poses");
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const std::string key = fmt::format("teach.poses[{}]", i);
    require(poses[i].is_object(), "{}: {}: expected an object", origin, key);
    e.teach_poses.push_back({r.vec3(poses[i], "position", key + ".position"), r.number(poses[i], "yaw_rad", key + ".yaw_rad")});
  }
  const json& dists = r.array(teach, "geodesic_to_goal_m", "teach.geodesic_to_goal_m");
  for (std::size_t i = 0; i < dists.size(); ++i)
    e.teach_geodesic_m.push_back(r.numberValue(dists[i], fmt::format("teach.geodesic_to_goal_m[{}]", i)));
  r.config(j, "robot_camera", "robot_camera", e.robot_camera);

  const json& starts = r.object(j, "starts", "starts");
  e.start_easy = startFromJson(r, r.object(starts, "easy", "starts.easy"), "starts.easy");
  e.start_hard = startFromJson(r, r.object(starts, "hard", "starts.hard"), "starts.hard");
  e.start_full = startFromJson(r, r.object(starts, "full", "starts.full"), "starts.full");
  const json& success = r.object(j, "success", "success");
  e.success_distance_m = r.number(success, "distance_m", "success.distance_m");
  e.max_steps = r.integer(success, "max_steps", "success.max_steps");

  require(j.contains("alt_goal"), "{}: missing key 'alt_goal' (null when there is none)", origin);
  if (const json& alt = j.at("alt_goal"); !alt.is_null()) {
    require(alt.is_object(), "{}: alt_goal: expected an object or null", origin);
    AltGoal a;
    a.instance_id = r.uint32(alt, "instance_id", "alt_goal.instance_id");
    a.category = r.string(alt, "category", "alt_goal.category");
    a.image_index = r.integer(alt, "image_index", "alt_goal.image_index");
    a.position = r.vec3(alt, "position", "alt_goal.position");
    a.score = r.number(alt, "score", "alt_goal.score");
    e.alt_goal = a;
  }
  try {
    e.validate();
  } catch (const Error& err) {
    fail("{}: {}", origin, err.what());
  }
  return e;
}

void saveEpisode(const fs::path& dir, const Episode& episode, const std::vector<Observation>& frames) {
  episode.validate();
  const int n = static_cast<int>(episode.teach_poses.size());
  require(static_cast<int>(frames.size()) == n, "episode '{}': {} teach images for {} teach poses", episode.id,
          frames.size(), n);
  for (int i = 0; i < n; ++i) checkFrame(frames[i], i, episode);
  AtomicDir out(dir);
  for (const char* kind : kImageDirs) fs::create_directories(out.path() / kind);
  tbb::parallel_for(0, n, [&](int i) {
    cv::Mat bgr;
    cv::cvtColor(frames[i].rgb, bgr, cv::COLOR_RGB2BGR);
    writeImageAtomic(framePath(out.path(), "images", i), bgr);
    writeImageAtomic(framePath(out.path(), "depth", i), metresToMm(frames[i].depth));
    cv::Mat ids;
    frames[i].instances.convertTo(ids, CV_16UC1);
    writeImageAtomic(framePath(out.path(), "instances", i), ids);
  });
  writeFileAtomic(out.path() / "episode.json", episodeToJson(episode).dump(1) + "\n");
  out.commit();
}

Episode loadEpisode(const fs::path& dir) {
  const fs::path file = dir / "episode.json";
  require(fs::is_regular_file(file), "episode folder '{}': missing episode.json", dir.string());
  json j;
  try {
    j = json::parse(readTextFile(file.string()));
  } catch (const json::exception& err) {
    fail("'{}': not valid JSON ({}): expected a tango-episode document", file.string(), err.what());
  }
  return episodeFromJson(j, file.string());
}

std::vector<Observation> loadTeachImages(const fs::path& dir, const Episode& episode) {
  const int n = static_cast<int>(episode.teach_poses.size());
  for (const char* kind : kImageDirs) {
    const std::size_t count = countPngs(dir / kind);
    require(count == static_cast<std::size_t>(n), "episode folder '{}': {}/ has {} PNG files, expected {} (one per teach pose)",
            dir.string(), kind, count, n);
  }
  std::vector<Observation> frames(n);
  tbb::parallel_for(0, n, [&](int i) {
    Observation& f = frames[i];
    const cv::Mat bgr = readFrameImage(framePath(dir, "images", i), CV_8UC3, episode);
    cv::cvtColor(bgr, f.rgb, bgr.channels() == 4 ? cv::COLOR_BGRA2RGB : cv::COLOR_BGR2RGB);
    f.depth = mmToMetres(readFrameImage(framePath(dir, "depth", i), CV_16UC1, episode));
    readFrameImage(framePath(dir, "instances", i), CV_16UC1, episode).convertTo(f.instances, CV_32SC1);
  });
  return frames;
}

EpisodeFolder loadEpisodeFolder(const fs::path& dir) {
  EpisodeFolder folder;
  folder.episode = loadEpisode(dir);
  folder.frames = loadTeachImages(dir, folder.episode);
  return folder;
}

void saveDatasetIndex(const fs::path& dataset_dir, const DatasetIndex& index) {
  json config;
  try {
    config = json::parse(index.config_json.empty() ? "{}" : index.config_json);
  } catch (const json::exception& err) {
    fail("dataset index: config is not valid JSON: {}", err.what());
  }
  auto skips = [](const std::vector<DatasetSkip>& list) {
    json a = json::array();
    for (const auto& s : list) a.push_back({{"name", s.name}, {"reason", s.reason}});
    return a;
  };
  json scenes = json::array();
  for (const auto& s : index.scenes)
    scenes.push_back({{"name", s.name}, {"fingerprint", fingerprintText(s.fingerprint)}, {"episodes", s.episodes}});
  const json j = {{"format", "tango-dataset"},
                  {"version", kDatasetFormatVersion},
                  {"kind", index.kind},
                  {"source", index.source},
                  {"seed", index.seed},
                  {"episodes_per_scene", index.episodes_per_scene},
                  {"houses", index.houses},
                  {"house_seeds", index.house_seeds},
                  {"skipped_house_seeds", index.skipped_house_seeds},
                  {"scenes_root", index.scenes_root},
                  {"scenes", scenes},
                  {"skipped_scenes", skips(index.skipped_scenes)},
                  {"skipped_episodes", skips(index.skipped_episodes)},
                  {"episodes", index.episodes},
                  {"config", config}};
  writeFileAtomic(dataset_dir / "dataset.json", j.dump(1) + "\n");
}

DatasetIndex loadDatasetIndex(const fs::path& dataset_dir) {
  const fs::path file = dataset_dir / "dataset.json";
  require(fs::is_regular_file(file), "dataset folder '{}': missing dataset.json", dataset_dir.string());
  json j;
  try {
    j = json::parse(readTextFile(file.string()));
  } catch (const json::exception& err) {
    fail("'{}': not valid JSON ({}): expected a tango-dataset document", file.string(), err.what());
  }
  const JsonReader r{file.string()};
  const int version = r.checkFormat(j, "tango-dataset", 1, kDatasetFormatVersion);
  DatasetIndex index;
  index.seed = r.uint64(j, "seed", "seed");
  index.houses = r.integer(j, "houses", "houses");
  index.episodes_per_scene = version >= 2 ? r.integer(j, "episodes_per_scene", "episodes_per_scene")
                                          : r.integer(j, "episodes_per_house", "episodes_per_house");
  for (const char* key : {"house_seeds", "skipped_house_seeds"}) {
    const json& a = r.array(j, key, key);
    auto& out = std::string(key) == "house_seeds" ? index.house_seeds : index.skipped_house_seeds;
    for (std::size_t i = 0; i < a.size(); ++i) out.push_back(r.uint64Value(a[i], fmt::format("{}[{}]", key, i)));
  }
  if (version >= 2) {
    index.kind = r.string(j, "kind", "kind");
    require(index.kind == "houses" || index.kind == "scenes" || index.kind == "reference" || index.kind == "habitat",
            "{}: kind = '{}': expected houses, scenes, reference or habitat", file.string(), index.kind);
    index.source = r.string(j, "source", "source");
    index.scenes_root = r.string(j, "scenes_root", "scenes_root");
    const json& scenes = r.array(j, "scenes", "scenes");
    for (std::size_t i = 0; i < scenes.size(); ++i) {
      const std::string key = fmt::format("scenes[{}]", i);
      index.scenes.push_back({r.string(scenes[i], "name", key + ".name"),
                              parseFingerprint(r.string(scenes[i], "fingerprint", key + ".fingerprint"), file.string(),
                                               key + ".fingerprint"),
                              r.integer(scenes[i], "episodes", key + ".episodes")});
    }
    for (const char* key : {"skipped_scenes", "skipped_episodes"}) {
      const json& a = r.array(j, key, key);
      auto& out = std::string(key) == "skipped_scenes" ? index.skipped_scenes : index.skipped_episodes;
      for (std::size_t i = 0; i < a.size(); ++i) {
        const std::string item = fmt::format("{}[{}]", key, i);
        out.push_back({r.string(a[i], "name", item + ".name"), r.string(a[i], "reason", item + ".reason")});
      }
    }
  }
  const json& eps = r.array(j, "episodes", "episodes");
  for (std::size_t i = 0; i < eps.size(); ++i) {
    const std::string name = r.stringValue(eps[i], fmt::format("episodes[{}]", i));
    require(!name.empty() && name.find('/') == std::string::npos && name != "." && name != "..",
            "{}: episodes[{}] = '{}': expected a folder name", file.string(), i, name);
    require(fs::is_directory(dataset_dir / name), "{}: episode folder '{}' is missing", file.string(), name);
    index.episodes.push_back(name);
  }
  index.config_json = r.object(j, "config", "config").dump();
  return index;
}

fs::path datasetScenesRoot(const fs::path& dataset_dir, const DatasetIndex& index, const fs::path& override_root) {
  if (!override_root.empty()) {
    require(fs::is_directory(override_root), "scenes root '{}' is not a folder", override_root.string());
    return override_root;
  }
  if (index.scenes_root.empty()) return {};
  const fs::path root(index.scenes_root);
  return (root.is_absolute() ? root : dataset_dir / root).lexically_normal();
}

Episode loadDatasetEpisode(const fs::path& dataset_dir, const std::string& name, const fs::path& scenes_root) {
  Episode e = loadEpisode(dataset_dir / name);
  e.scene = e.scene.resolvedAgainst(scenes_root);
  return e;
}

Episode loadEpisodeInDataset(const fs::path& episode_dir) {
  Episode e = loadEpisode(episode_dir);
  fs::path folder = fs::absolute(episode_dir).lexically_normal();
  if (folder.filename().empty()) folder = folder.parent_path();  // "dir/" names dir
  const fs::path dataset = folder.parent_path();
  if (fs::is_regular_file(dataset / "dataset.json"))
    e.scene = e.scene.resolvedAgainst(datasetScenesRoot(dataset, loadDatasetIndex(dataset)));
  return e;
}

}  // namespace tango::sim
