#include "sim/episode_import.hpp"

#include <fmt/ranges.h>
#include <spdlog/spdlog.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "sim/json_fields.hpp"
#include "sim/scene_dataset_maker.hpp"

namespace tango::sim {
namespace fs = std::filesystem;
namespace {

// Fields every imported episode takes from the scene and the config.
void fillCommon(Episode& e, const EpisodeSceneContext& ctx, const EpisodeConfig& config) {
  e.scene = ctx.ref;
  e.navmesh = ctx.navmesh.config();
  e.teach_camera = config.teach_camera;
  e.robot_camera = config.robot_camera;
  e.success_distance_m = config.success_distance_m;
  e.max_steps = config.max_steps;
}

// Per pose: geodesic from the goal position (as the reference measures it); all finite.
void measureGeodesics(Episode& e, const EpisodeSceneContext& ctx) {
  e.teach_geodesic_m.clear();
  for (std::size_t i = 0; i < e.teach_poses.size(); ++i) {
    const Vec3d& p = e.teach_poses[i].position;
    const double d = ctx.navmesh.geodesicDistance(e.goal_position, p);
    require(std::isfinite(d), "episode '{}': teach pose {} at ({:.3f}, {:.3f}, {:.3f}) has no path to the goal on "
            "the navmesh of {}", e.id, i, p.x(), p.y(), p.z(), ctx.ref.describe());
    e.teach_geodesic_m.push_back(d);
  }
}

bool structural(const std::string& category) {
  if (category == "wall" || category == "unknown") return true;
  for (const auto* list : {&badGoalCategories(), &traversableCategories()})
    if (std::find(list->begin(), list->end(), category) != list->end()) return true;
  return false;
}

// The non-structural instance covering most of the view (lowest id on ties), or 0.
std::uint32_t mostVisibleObject(const EpisodeSceneContext& ctx, const Pose& pose, const CameraConfig& camera) {
  const Observation obs = ctx.renderer.render(pose, camera);
  std::map<std::uint32_t, int> pixels;
  for (int r = 0; r < obs.instances.rows; ++r)
    for (int c = 0; c < obs.instances.cols; ++c)
      if (const int id = obs.instances.at<int>(r, c); id > 0) ++pixels[static_cast<std::uint32_t>(id)];
  std::uint32_t best = 0;
  int best_pixels = 0;
  for (const auto& [id, n] : pixels) {
    const Instance* inst = ctx.scene.instance(id);
    if (inst && !structural(inst->category) && n > best_pixels) best = id, best_pixels = n;
  }
  return best;
}

}  // namespace

Episode referenceEpisodeIn(const ReferenceEpisode& r, const EpisodeSceneContext& ctx, const EpisodeConfig& config) {
  const Instance* goal = ctx.scene.instance(r.goal_instance_id);
  require(goal != nullptr, "episode '{}': goal instance {} is not in {} (no surface of the semantic mesh has it)",
          r.name, r.goal_instance_id, ctx.ref.describe());
  require(!r.poses.empty(), "episode '{}' has no agent states", r.name);
  Episode e;
  e.id = r.name;
  fillCommon(e, ctx, config);
  e.goal_instance_id = r.goal_instance_id;
  e.goal_category = r.category;
  e.goal_object_center = goal->bounds.center().cast<double>();
  e.teach_poses = r.poses;
  e.goal_position = e.teach_poses.back().position;
  measureGeodesics(e, ctx);
  assignStarts(e, config);
  e.validate();
  return e;
}

Episode habitatEpisodeIn(const HabitatEpisode& h, const EpisodeSceneContext& ctx, const EpisodeConfig& config) {
  const NavMesh& nav = ctx.navmesh;
  const auto start = nav.snap(h.start_position);
  require(start.has_value(), "episode '{}': start ({:.3f}, {:.3f}, {:.3f}) is not near the navmesh of {}", h.id,
          h.start_position.x(), h.start_position.y(), h.start_position.z(), ctx.ref.describe());
  // The goal point nearest (geodesic) to the start: a view point of a goal, else its position.
  const HabitatGoal* goal = nullptr;
  std::optional<Vec3d> end;
  double best = std::numeric_limits<double>::infinity();
  for (const HabitatGoal& g : h.goals)
    for (const Vec3d& p : g.view_points.empty() ? std::vector<Vec3d>{g.position} : g.view_points)
      if (const auto snapped = nav.snap(p)) {
        const double d = nav.geodesicDistance(*start, *snapped);
        if (d < best) best = d, goal = &g, end = *snapped;
      }
  require(goal != nullptr, "episode '{}': no goal point has a path from the start on the navmesh of {}", h.id,
          ctx.ref.describe());
  const Instance* object = goal->object_id ? ctx.scene.instance(*goal->object_id) : nullptr;
  const std::vector<Vec3d> corners = nav.shortestPath(*start, *end);
  require(!corners.empty(), "episode '{}': no shortest path from the start to the goal", h.id);
  // Face the object at the end; point goals end along the last segment (no final turn).
  Vec3d face = object ? object->bounds.center().cast<double>() : goal->position;
  if (!object && goal->view_points.empty() && !goal->object_id) {
    const Vec3d last = corners.size() >= 2 ? Vec3d(corners.back() - corners[corners.size() - 2])
                                           : Vec3d(-std::sin(h.start_yaw_rad), 0.0, -std::cos(h.start_yaw_rad));
    face = corners.back() + Vec3d(last.x(), 0.0, last.z()).normalized();
  }
  const WalkablePredicate walkable = [&](const Vec3d& a, const Vec3d& b) { return straightWalkable(nav, a, b); };
  std::vector<Pose> path = discretiseTeachPath(simplifyCorners(corners, config, walkable), face, config);
  // The agent's own start heading first, turning onto the path in steps of at most turn_max.
  const double delta = wrapAngle(path.front().yaw_rad - h.start_yaw_rad);
  const int turns = static_cast<int>(std::ceil(std::abs(delta) / (config.turn_max_deg * std::acos(-1.0) / 180.0) - 1e-9));
  std::vector<Pose> poses;
  for (int i = 0; i < turns; ++i) poses.push_back({*start, wrapAngle(h.start_yaw_rad + delta * i / turns)});
  poses.insert(poses.end(), path.begin(), path.end());
  require(settleOnNavMesh(nav, poses), "episode '{}': its shortest path does not stay on the navmesh of {}", h.id,
          ctx.ref.describe());

  Episode e;
  e.id = h.id;
  fillCommon(e, ctx, config);
  e.teach_poses = std::move(poses);
  e.goal_position = e.teach_poses.back().position;
  e.goal_instance_id = object ? object->id : mostVisibleObject(ctx, e.teach_poses.back(), config.teach_camera);
  require(e.goal_instance_id != 0, "episode '{}': the goal has no object id in {} and no object is in view at its end",
          h.id, ctx.ref.describe());
  const Instance* goal_instance = ctx.scene.instance(e.goal_instance_id);
  e.goal_category = !h.category.empty() ? h.category : goal_instance->category;
  e.goal_object_center = goal_instance->bounds.center().cast<double>();
  measureGeodesics(e, ctx);
  assignStarts(e, config);
  e.validate();
  return e;
}

DatasetIndex importEpisodes(const fs::path& out, const std::string& kind, const std::string& source,
                            const std::vector<ImportItem>& items, const std::vector<SceneFiles>& scenes,
                            const fs::path& scenes_root, const DatasetConfig& config, const DatasetProgress& progress) {
  config.validate();
  checkDatasetOutput(out);
  DatasetIndex index;
  index.kind = kind;
  index.source = source;
  index.seed = config.seed;
  index.scenes_root = storedScenesRoot(out, scenes_root);
  index.config_json = configToJson(config).dump();

  std::map<std::string, std::vector<const ImportItem*>> by_scene;
  for (const ImportItem& item : items) by_scene[item.scene].push_back(&item);
  std::vector<const SceneFiles*> found;
  std::vector<std::vector<const ImportItem*>> work;
  for (const auto& [name, list] : by_scene) {
    const auto it = std::find_if(scenes.begin(), scenes.end(), [&](const SceneFiles& s) { return s.name == name; });
    if (it != scenes.end()) {
      found.push_back(&*it);
      work.push_back(list);
      continue;
    }
    std::vector<std::string> names;
    for (const ImportItem* item : list) {
      names.push_back(item->name);
      index.skipped_episodes.push_back({item->name, fmt::format("scene '{}' not found under the scene paths", name)});
    }
    index.skipped_scenes.push_back({name, fmt::format("not found under the scene paths; its episodes {} are skipped",
                                                      fmt::join(names, ", "))});
  }

  AtomicDir tmp(out);
  std::vector<std::vector<std::string>> made(found.size());
  std::vector<std::vector<DatasetSkip>> skipped(found.size());
  std::vector<std::string> scene_errors(found.size());
  std::vector<std::uint64_t> fingerprints(found.size(), 0);
  tbb::parallel_for(std::size_t{0}, found.size(), [&](std::size_t k) {
    try {
      SceneRef ref = found[k]->ref(scenes_root, config.mesh_import);
      const Scene scene = loadScene(ref.resolvedAgainst(scenes_root));
      ref.fingerprint = fingerprints[k] = scene.fingerprint();
      const NavMesh navmesh = NavMesh::build(scene, config.navmesh);
      const Renderer renderer(scene, config.render);
      const EpisodeSceneContext ctx{scene, navmesh, renderer, ref, found[k]->name};
      for (const ImportItem* item : work[k]) {
        try {
          Episode e = item->make(ctx);
          const std::vector<Observation> frames = renderTeachRun(renderer, e);
          e.alt_goal = selectAltGoal(scene, navmesh, e, frames, config.episode);
          saveEpisode(tmp.path() / e.id, e, frames);
          made[k].push_back(e.id);
          if (progress) progress();
        } catch (const Error& err) {
          skipped[k].push_back({item->name, err.what()});
        }
      }
    } catch (const Error& err) {
      scene_errors[k] = err.what();
    }
  });
  for (std::size_t k = 0; k < found.size(); ++k) {
    if (!scene_errors[k].empty()) {
      index.skipped_scenes.push_back({found[k]->name, scene_errors[k]});
      for (const ImportItem* item : work[k]) index.skipped_episodes.push_back({item->name, scene_errors[k]});
      continue;
    }
    if (!made[k].empty()) index.scenes.push_back({found[k]->name, fingerprints[k], static_cast<int>(made[k].size())});
    index.episodes.insert(index.episodes.end(), made[k].begin(), made[k].end());
    index.skipped_episodes.insert(index.skipped_episodes.end(), skipped[k].begin(), skipped[k].end());
  }
  for (const auto& s : index.skipped_episodes) spdlog::warn("episode '{}' skipped: {}", s.name, s.reason);
  if (index.episodes.empty()) {
    std::vector<std::string> reasons;
    for (std::size_t i = 0; i < std::min<std::size_t>(3, index.skipped_episodes.size()); ++i)
      reasons.push_back(fmt::format("'{}': {}", index.skipped_episodes[i].name, index.skipped_episodes[i].reason));
    fail("import: none of the {} episodes could be made ({}{})", items.size(), fmt::join(reasons, "; "),
         index.skipped_episodes.size() > 3 ? "; ..." : "");
  }
  std::sort(index.episodes.begin(), index.episodes.end());
  saveDatasetIndex(tmp.path(), index);
  tmp.commit();
  return index;
}

namespace {

// One item per episode: `name_of` names it, `make` turns it into a tango episode in its scene.
template <class E, class NameOf, class Make>
void addItems(std::vector<E> episodes, const NameOf& name_of, const Make& make, const EpisodeConfig& config,
              ImportSource& source) {
  for (E& e : episodes) {
    auto shared = std::make_shared<const E>(std::move(e));
    source.items.push_back({name_of(*shared), shared->scene, [shared, make, config](const EpisodeSceneContext& ctx) {
                              return make(*shared, ctx, config);
                            }});
  }
}

}  // namespace

ImportSource importSourceFromFile(const fs::path& file, const EpisodeConfig& config) {
  ImportSource source;
  source.kind = file.extension() == ".zip" ? "reference" : "habitat";
  if (source.kind == "reference")
    addItems(readReferenceEpisodes(file), [](const ReferenceEpisode& r) { return r.name; }, referenceEpisodeIn, config,
             source);
  else
    addItems(readHabitatEpisodes(file), [](const HabitatEpisode& h) { return h.id; }, habitatEpisodeIn, config, source);
  return source;
}

}  // namespace tango::sim
