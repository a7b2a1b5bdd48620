// tango.sim: the scene model and mesh / HM3D import.
#include <pybind11/eigen.h>
#include <pybind11/stl/filesystem.h>

#include <cstring>

#include "bindings.hpp"
#include "config_binding.hpp"
#include "numpy_mat.hpp"
#include <pybind11/stl.h>

#include "sim/agent.hpp"
#include "sim/dataset.hpp"
#include "sim/episode.hpp"
#include "sim/episode_generator.hpp"
#include "sim/hm3d_scene.hpp"
#include "sim/hm3d_semantic.hpp"
#include "sim/house_generator.hpp"
#include "sim/navmesh.hpp"
#include "sim/reference_episodes.hpp"
#include "sim/renderer.hpp"
#include "sim/top_down_map.hpp"
#include "sim/mesh_import.hpp"
#include "sim/scene.hpp"

namespace tango::py_bind {
namespace {

// A (N, C) numpy copy of a vector of fixed-size rows (Vec3f, std::array<T, C>, ...).
template <class Scalar, int C, class Row>
py::array_t<Scalar> rowsToArray(const std::vector<Row>& rows) {
  static_assert(sizeof(Row) == sizeof(Scalar) * C, "rows must be packed");
  py::array_t<Scalar> out({static_cast<py::ssize_t>(rows.size()), py::ssize_t{C}});
  if (!rows.empty()) std::memcpy(out.mutable_data(), rows.data(), rows.size() * sizeof(Row));
  return out;
}

py::tuple boundsTuple(const Eigen::AlignedBox3f& box) {
  return py::make_tuple(Eigen::Vector3f(box.min()), Eigen::Vector3f(box.max()));
}

py::array_t<double> pointsArray(const std::vector<Vec3d>& points) {
  py::array_t<double> out({static_cast<py::ssize_t>(points.size()), py::ssize_t{3}});
  auto a = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int k = 0; k < 3; ++k) a(i, k) = points[i][k];
  return out;
}

void bindWorld(py::module_& m);

}  // namespace

void bindSim(py::module_& parent) {
  py::module_ m = parent.def_submodule("sim", "Scene model, mesh import, renderer, navmesh, agent.");

  py::enum_<sim::SurfaceTexture::Kind>(m, "TextureKind")
      .value("VERTEX_COLOR", sim::SurfaceTexture::Kind::kVertexColor)
      .value("IMAGE", sim::SurfaceTexture::Kind::kImage)
      .value("NOISE", sim::SurfaceTexture::Kind::kNoise)
      .value("STRIPES", sim::SurfaceTexture::Kind::kStripes)
      .value("CHECKER", sim::SurfaceTexture::Kind::kChecker)
      .value("WOOD", sim::SurfaceTexture::Kind::kWood)
      .value("SPOTS", sim::SurfaceTexture::Kind::kSpots);

  py::class_<sim::SurfaceTexture>(m, "SurfaceTexture", "How an instance's surface colour is computed.")
      .def_readonly("kind", &sim::SurfaceTexture::kind)
      .def_readonly("base", &sim::SurfaceTexture::base, "RGB")
      .def_readonly("accent", &sim::SurfaceTexture::accent, "RGB, second colour of the pattern")
      .def_readonly("scale_m", &sim::SurfaceTexture::scale_m)
      .def_readonly("seed", &sim::SurfaceTexture::seed)
      .def_readonly("image", &sim::SurfaceTexture::image, "index into Scene.texture_images (IMAGE), else -1");

  py::class_<sim::Instance>(m, "Instance", "One object of a scene.")
      .def_readonly("id", &sim::Instance::id, ">= 1; 0 means 'none' in instance images")
      .def_readonly("category", &sim::Instance::category)
      .def_readonly("name", &sim::Instance::name, "node/object name in the source file")
      .def_property_readonly(
          "bounds", [](const sim::Instance& i) { return boundsTuple(i.bounds); }, "(min, max) world AABB, metres")
      .def_readonly("texture", &sim::Instance::texture)
      .def("__repr__", [](const sim::Instance& i) {
        return fmt::format("Instance(id={}, category='{}', name='{}')", i.id, i.category, i.name);
      });

  py::class_<sim::Scene>(m, "Scene", "Triangles, each owned by one instance, plus the instance table.")
      .def_property_readonly("num_vertices", [](const sim::Scene& s) { return s.vertices.size(); })
      .def_property_readonly("num_triangles", [](const sim::Scene& s) { return s.triangles.size(); })
      .def_property_readonly("num_instances", [](const sim::Scene& s) { return s.instances.size(); })
      .def_readonly("instances", &sim::Scene::instances, "sorted by id")
      .def_readonly("source", &sim::Scene::source)
      .def_property_readonly(
          "vertices", [](const sim::Scene& s) { return rowsToArray<float, 3>(s.vertices); },
          "(N, 3) float32 world metres, y up (a copy)")
      .def_property_readonly(
          "triangles", [](const sim::Scene& s) { return rowsToArray<std::uint32_t, 3>(s.triangles); },
          "(M, 3) uint32 vertex indices (a copy)")
      .def_property_readonly(
          "triangle_instance", [](const sim::Scene& s) { return py::array_t<std::uint32_t>(s.triangle_instance.size(), s.triangle_instance.data()); },
          "(M,) uint32 instance id per triangle (a copy)")
      .def_property_readonly(
          "vertex_colors", [](const sim::Scene& s) { return rowsToArray<std::uint8_t, 3>(s.vertex_colors); },
          "(N, 3) uint8 RGB, or (0, 3) if the scene has none (a copy)")
      .def_property_readonly(
          "vertex_uvs", [](const sim::Scene& s) { return rowsToArray<float, 2>(s.vertex_uvs); },
          "(N, 2) float32, (0, 0) = top-left of the image, or (0, 2) (a copy)")
      .def_property_readonly(
          "texture_images",
          [](const sim::Scene& s) {
            py::list out;
            for (const auto& img : s.texture_images) out.append(arrayFromMat(img));
            return out;
          },
          "list of (H, W, 3) uint8 RGB images")
      .def(
          "instance",
          [](const sim::Scene& s, std::uint32_t id) -> std::optional<sim::Instance> {
            const sim::Instance* i = s.instance(id);
            return i ? std::optional<sim::Instance>(*i) : std::nullopt;
          },
          py::arg("id"), "The instance with this id, or None.")
      .def("instances_of_categories", &sim::Scene::instancesOfCategories, py::arg("categories"))
      .def(
          "bounds", [](const sim::Scene& s) { return boundsTuple(s.bounds()); }, "(min, max) of all vertices")
      .def("validate", &sim::Scene::validate, "Raises tango.Error if the scene is inconsistent.")
      .def("__repr__", [](const sim::Scene& s) {
        return fmt::format("Scene(source='{}', vertices={}, triangles={}, instances={})", s.source, s.vertices.size(),
                           s.triangles.size(), s.instances.size());
      });

  m.def("traversable_categories", &sim::traversableCategories);
  m.def("bad_goal_categories", &sim::badGoalCategories);
  m.def("goal_categories", &sim::goalCategories);

  bindConfig<sim::MeshImportOptions>(m, "MeshImportOptions", "Options of import_mesh.");
  m.def("supported_mesh_extensions", &sim::supportedMeshExtensions);
  m.def("import_mesh", &sim::importMesh, py::arg("file"), py::arg("options") = sim::MeshImportOptions{},
        py::call_guard<py::gil_scoped_release>(),
        "Scene from a glTF/GLB, OBJ, PLY or Collada file: one instance per named node, categories from the "
        "names or the JSON side file. Raises tango.Error on a missing, unsupported or corrupt file.");
  m.def("category_from_name", &sim::categoryFromName, py::arg("name"),
        "Category of a node name: 'Chair.001' -> 'chair', 'tv_2' -> 'tv_monitor'.");

  py::class_<sim::Hm3dSemanticObject>(m, "Hm3dSemanticObject", "One line of an HM3D .semantic.txt table.")
      .def_readonly("id", &sim::Hm3dSemanticObject::id)
      .def_readonly("color", &sim::Hm3dSemanticObject::color, "RGB")
      .def_readonly("category", &sim::Hm3dSemanticObject::category)
      .def_readonly("region_id", &sim::Hm3dSemanticObject::region_id)
      .def_readonly("line", &sim::Hm3dSemanticObject::line);
  m.def("read_hm3d_semantic_table", &sim::readHm3dSemanticTable, py::arg("semantic_txt"));
  m.def("import_hm3d_scene", &sim::importHm3dScene, py::arg("render_mesh"), py::arg("semantic_mesh"),
        py::arg("semantic_txt"), py::arg("options") = sim::MeshImportOptions{}, py::call_guard<py::gil_scoped_release>(),
        "An HM3D scene: the render mesh's geometry and textures with the semantic mesh's instance ids.");
  m.def("import_hm3d_semantic", &sim::importHm3dSemantic, py::arg("semantic_mesh"), py::arg("semantic_txt"),
        py::arg("options") = sim::MeshImportOptions{}, py::call_guard<py::gil_scoped_release>(),
        "Scene of an HM3D semantic mesh (vertex colours) and its .semantic.txt table; instance ids = table ids.");
  bindWorld(m);
}

namespace {

// Procedural houses, renderer, navmesh, agent, episodes and pictures.
void bindWorld(py::module_& m) {
  using namespace tango::sim;
  bindConfig<HouseConfig>(m, "HouseConfig", "Procedural house generator.");
  m.def("generate_house", &generateHouse, py::arg("seed"), py::arg("config") = HouseConfig{},
        py::call_guard<py::gil_scoped_release>(), "Seeded, deterministic indoor house (floor at y = 0).");
  m.def("room_centres", [](const Scene& s) { return pointsArray(roomCentres(s)); }, py::arg("house"),
        "(rooms, 3) floor centres of a generated house (valid agent positions).");

  bindConfig<RenderConfig>(m, "RenderConfig", "Renderer shading.");
  py::class_<Renderer>(m, "Renderer", "CPU rasterizer: RGB, depth and instance ids of a scene.")
      .def(py::init<const Scene&, RenderConfig>(), py::arg("scene"), py::arg("config") = RenderConfig{},
           py::keep_alive<1, 2>())
      .def("render", py::overload_cast<const Pose&, const CameraConfig&>(&Renderer::render, py::const_),
           py::arg("pose"), py::arg("camera"), py::call_guard<py::gil_scoped_release>(),
           "Observation of a camera camera.height_m above the agent base at `pose`.")
      .def(
          "render_top_down",
          [](const Renderer& r, double x_min, double z_min, double x_max, double z_max, double mpp, double max_h) {
            py::gil_scoped_release release;
            return r.renderTopDown(x_min, z_min, x_max, z_max, mpp, max_h);
          },
          py::arg("x_min"), py::arg("z_min"), py::arg("x_max"), py::arg("z_max"), py::arg("metres_per_pixel"),
          py::arg("max_height_m"), "Orthographic view from above: rgb, instances, depth = surface height.");

  bindConfig<NavMeshConfig>(m, "NavMeshConfig", "Recast navmesh settings (habitat's defaults).");
  py::class_<StepResult>(m, "StepResult")
      .def_readonly("position", &StepResult::position)
      .def_readonly("collided", &StepResult::collided);
  py::class_<NavMesh>(m, "NavMesh", "Navigation mesh (Recast/Detour) with habitat-style queries.")
      .def_static("build", &NavMesh::build, py::arg("scene"), py::arg("config") = NavMeshConfig{},
                  py::call_guard<py::gil_scoped_release>())
      .def("is_navigable", &NavMesh::isNavigable, py::arg("point"), py::arg("max_vertical_m") = 0.5)
      .def("snap", &NavMesh::snap, py::arg("point"), "Nearest navmesh point, or None.")
      .def("geodesic_distance", &NavMesh::geodesicDistance, py::arg("a"), py::arg("b"), "metres; inf if unreachable")
      .def("shortest_path", [](const NavMesh& n, const Vec3d& a, const Vec3d& b) { return pointsArray(n.shortestPath(a, b)); },
           py::arg("a"), py::arg("b"), "(N, 3) corner points, empty if unreachable")
      .def("random_point", [](const NavMesh& n, std::uint64_t seed, std::optional<int> island) {
             return island ? n.randomPoint(seed, *island) : n.randomPoint(seed);
           }, py::arg("seed"), py::arg("island") = py::none())
      .def("island", &NavMesh::island, py::arg("point"))
      .def_property_readonly("island_count", &NavMesh::islandCount)
      .def("island_area", &NavMesh::islandArea, py::arg("island"))
      .def_property_readonly("navigable_area", &NavMesh::navigableArea)
      .def("try_step", &NavMesh::tryStep, py::arg("start"), py::arg("end"))
      .def("top_down_grid", [](const NavMesh& n, double x_min, double z_min, double x_max, double z_max, double mpp,
                               double y_m) { return arrayFromMat(n.topDownGrid(x_min, z_min, x_max, z_max, mpp, y_m)); },
           py::arg("x_min"), py::arg("z_min"), py::arg("x_max"), py::arg("z_max"), py::arg("metres_per_pixel"),
           py::arg("y_m"), "(H, W) uint8, 255 = navigable")
      .def_property_readonly("config", &NavMesh::config);

  py::class_<Agent>(m, "Agent", "Reference agent motion filtered through the navmesh.")
      .def(py::init<const NavMesh&, Pose>(), py::arg("navmesh"), py::arg("start"), py::keep_alive<1, 2>())
      .def_property("pose", &Agent::pose, &Agent::setPose)
      .def("step", &Agent::step, py::arg("v_m"), py::arg("steer_rad"), "steer_rad > 0 turns LEFT")
      .def("apply", &Agent::apply, py::arg("command"), "A controller Command (yaw_rad > 0 turns right).");

  py::enum_<Difficulty>(m, "Difficulty").value("EASY", Difficulty::kEasy).value("HARD", Difficulty::kHard).value("FULL", Difficulty::kFull);
  m.def("parse_difficulty", [](const std::string& name) { return parseEnum<Difficulty>(name); }, py::arg("name"));
  bindConfig<EpisodeConfig>(m, "EpisodeConfig", "Episode generation and the success rule.");
  py::enum_<SceneRef::Kind>(m, "SceneKind")
      .value("HOUSE", SceneRef::Kind::kHouse)
      .value("MESH", SceneRef::Kind::kMesh)
      .value("HM3D", SceneRef::Kind::kHm3d);
  py::class_<SceneRef>(m, "SceneRef", "Where an episode's scene comes from: a house seed, a mesh file or an HM3D scene.")
      .def(py::init([](std::optional<std::uint64_t> house_seed, const std::string& mesh_path) {
             require(house_seed.has_value() != !mesh_path.empty(), "SceneRef: expected a house_seed or a mesh_path");
             SceneRef r;
             if (house_seed) r.house_seed = *house_seed;
             else r.kind = SceneRef::Kind::kMesh, r.mesh_path = mesh_path;
             return r;
           }), py::arg("house_seed") = py::none(), py::arg("mesh_path") = "")
      .def_readwrite("kind", &SceneRef::kind)
      .def_readwrite("house_seed", &SceneRef::house_seed)
      .def_readwrite("house", &SceneRef::house)
      .def_readwrite("mesh_path", &SceneRef::mesh_path)
      .def_readwrite("semantic_mesh_path", &SceneRef::semantic_mesh_path)
      .def_readwrite("semantic_table_path", &SceneRef::semantic_table_path)
      .def_readwrite("mesh_import", &SceneRef::mesh_import)
      .def_readwrite("fingerprint", &SceneRef::fingerprint)
      .def("describe", &SceneRef::describe)
      .def("resolved_against", &SceneRef::resolvedAgainst, py::arg("root"),
           "The same scene with relative paths joined onto root.");
  m.def("load_scene", &loadScene, py::arg("ref"), py::call_guard<py::gil_scoped_release>());
  py::class_<AltGoal>(m, "AltGoal")
      .def_readonly("instance_id", &AltGoal::instance_id)
      .def_readonly("category", &AltGoal::category)
      .def_readonly("image_index", &AltGoal::image_index)
      .def_readonly("position", &AltGoal::position)
      .def_readonly("score", &AltGoal::score);
  py::class_<StartState>(m, "StartState").def_readonly("index", &StartState::index).def_readonly("geodesic_m", &StartState::geodesic_m);
  py::class_<Episode>(m, "Episode", "A teach-and-repeat episode: teach poses ending at a goal object.")
      .def_readonly("id", &Episode::id)
      .def_readonly("scene", &Episode::scene)
      .def_readonly("navmesh", &Episode::navmesh)
      .def_readonly("seed", &Episode::seed)
      .def_readonly("goal_instance_id", &Episode::goal_instance_id)
      .def_readonly("goal_category", &Episode::goal_category)
      .def_readonly("goal_object_center", &Episode::goal_object_center)
      .def_readonly("goal_position", &Episode::goal_position)
      .def_readonly("teach_poses", &Episode::teach_poses)
      .def_readonly("teach_geodesic_m", &Episode::teach_geodesic_m)
      .def_readonly("teach_camera", &Episode::teach_camera)
      .def_readonly("robot_camera", &Episode::robot_camera)
      .def_readonly("success_distance_m", &Episode::success_distance_m)
      .def_readonly("max_steps", &Episode::max_steps)
      .def_readonly("alt_goal", &Episode::alt_goal)
      .def("start", &Episode::start, py::arg("difficulty"))
      .def("start_pose", &Episode::startPose, py::arg("difficulty"))
      .def("validate", &Episode::validate)
      .def("__repr__", [](const Episode& e) { return fmt::format("Episode('{}', {} teach poses)", e.id, e.teach_poses.size()); });
  m.def(
      "generate_episodes",
      [](const Scene& scene, const NavMesh& navmesh, const Renderer& renderer, const SceneRef& ref,
         const std::string& label, int count, std::uint64_t seed, const EpisodeConfig& config) {
        py::gil_scoped_release release;
        return generateEpisodes(EpisodeSceneContext{scene, navmesh, renderer, ref, label}, count, seed, config);
      },
      py::arg("scene"), py::arg("navmesh"), py::arg("renderer"), py::arg("ref"), py::arg("label"), py::arg("count"),
      py::arg("seed"), py::arg("config") = EpisodeConfig{},
      "`count` episodes with distinct goal objects; tango.Error if the scene cannot host them.");
  m.def("render_teach_run", &renderTeachRun, py::arg("renderer"), py::arg("episode"),
        py::call_guard<py::gil_scoped_release>(), "Teach-camera observations, depth quantised to millimetres.");
  m.def("geodesic_to_goal", &geodesicToGoal, py::arg("navmesh"), py::arg("position"), py::arg("episode"));
  m.def("reached_goal", &reachedGoal, py::arg("navmesh"), py::arg("position"), py::arg("episode"));
  m.def("save_episode", &saveEpisode, py::arg("dir"), py::arg("episode"), py::arg("frames"));
  m.def("load_episode", &loadEpisode, py::arg("dir"));
  py::class_<DatasetScene>(m, "DatasetScene", "A scene of a dataset: name, fingerprint, episodes made in it.")
      .def(py::init<>())
      .def_readwrite("name", &DatasetScene::name)
      .def_readwrite("fingerprint", &DatasetScene::fingerprint)
      .def_readwrite("episodes", &DatasetScene::episodes);
  py::class_<DatasetSkip>(m, "DatasetSkip", "A scene or episode left out, and why.")
      .def(py::init<>())
      .def_readwrite("name", &DatasetSkip::name)
      .def_readwrite("reason", &DatasetSkip::reason);
  py::class_<DatasetIndex>(m, "DatasetIndex", "DATASET/dataset.json (docs/dataset_format.md).")
      .def(py::init<>())
      .def_readwrite("kind", &DatasetIndex::kind)
      .def_readwrite("source", &DatasetIndex::source)
      .def_readwrite("seed", &DatasetIndex::seed)
      .def_readwrite("episodes_per_scene", &DatasetIndex::episodes_per_scene)
      .def_readwrite("houses", &DatasetIndex::houses)
      .def_readwrite("house_seeds", &DatasetIndex::house_seeds)
      .def_readwrite("skipped_house_seeds", &DatasetIndex::skipped_house_seeds)
      .def_readwrite("scenes_root", &DatasetIndex::scenes_root)
      .def_readwrite("scenes", &DatasetIndex::scenes)
      .def_readwrite("skipped_scenes", &DatasetIndex::skipped_scenes)
      .def_readwrite("skipped_episodes", &DatasetIndex::skipped_episodes)
      .def_readwrite("episodes", &DatasetIndex::episodes)
      .def_readwrite("config_json", &DatasetIndex::config_json);
  m.def("save_dataset_index", &saveDatasetIndex, py::arg("dataset_dir"), py::arg("index"),
        "Writes DATASET/dataset.json atomically.");
  m.def("load_dataset_index", &loadDatasetIndex, py::arg("dataset_dir"),
        "Reads and validates DATASET/dataset.json (every listed episode folder must exist).");
  m.def(
      "dataset_scenes_root",
      [](const std::filesystem::path& dir, const DatasetIndex& index, const std::optional<std::filesystem::path>& root) {
        return datasetScenesRoot(dir, index, root.value_or(std::filesystem::path()));
      },
      py::arg("dataset_dir"), py::arg("index"), py::arg("override_root") = py::none(),
      "Where the dataset's scene paths are relative to (override_root if given).");
  m.def("load_dataset_episode", &loadDatasetEpisode, py::arg("dataset_dir"), py::arg("name"), py::arg("scenes_root"),
        "An episode of a dataset, its scene paths resolved against scenes_root.");
  py::class_<ReferenceEpisode>(m, "ReferenceEpisode", "An episode of the TANGO reference archive (hm3d_iin_val.zip).")
      .def_readonly("name", &ReferenceEpisode::name)
      .def_readonly("scene", &ReferenceEpisode::scene)
      .def_readonly("index", &ReferenceEpisode::index)
      .def_readonly("category", &ReferenceEpisode::category)
      .def_readonly("goal_instance_id", &ReferenceEpisode::goal_instance_id)
      .def_readonly("poses", &ReferenceEpisode::poses)
      .def_property_readonly("positions", [](const ReferenceEpisode& e) { return rowsToArray<float, 3>(e.positions); },
                             "(N, 3) float32, as stored")
      .def_property_readonly("rotations", [](const ReferenceEpisode& e) { return rowsToArray<double, 4>(e.rotations); },
                             "(N, 4) w, x, y, z, as stored");
  m.def("read_reference_episodes", &readReferenceEpisodes, py::arg("zip_file"),
        py::call_guard<py::gil_scoped_release>(), "Every episode of the archive, sorted by folder name.");
  m.def("load_episode_folder", [](const std::filesystem::path& dir) {
          EpisodeFolder f = loadEpisodeFolder(dir);
          return py::make_tuple(std::move(f.episode), std::move(f.frames));
        }, py::arg("dir"), "(episode, teach observations)");

  bindConfig<TopDownOptions>(m, "TopDownOptions", "Top-down picture settings.");
  py::class_<TopDownFrame>(m, "TopDownFrame", "World box <-> top-down image (rows = +z, cols = +x).")
      .def_static("around", [](const Scene& s, double margin_m, double mpp) {
                    return TopDownFrame::around(s.bounds(), margin_m, mpp);
                  }, py::arg("scene"), py::arg("margin_m"), py::arg("metres_per_pixel"))
      .def_readonly("x_min", &TopDownFrame::x_min)
      .def_readonly("z_min", &TopDownFrame::z_min)
      .def_readonly("metres_per_pixel", &TopDownFrame::metres_per_pixel)
      .def_readonly("width", &TopDownFrame::width)
      .def_readonly("height", &TopDownFrame::height)
      .def("to_pixel", [](const TopDownFrame& f, const Vec3d& p) {
             const cv::Point px = f.toPixel(p);
             return py::make_tuple(px.y, px.x);
           }, py::arg("point"), "(row, col) of a world point");
  m.def(
      "draw_top_down_map",
      [](const Scene& scene, const NavMesh& navmesh, const Renderer& renderer, const Episode* episode,
         const TopDownOptions& options) {
        cv::Mat picture;
        {
          py::gil_scoped_release release;
          picture = drawTopDownMap(scene, navmesh, renderer, episode, options);
        }
        return arrayFromMat(picture);
      },
      py::arg("scene"), py::arg("navmesh"), py::arg("renderer"), py::arg("episode") = nullptr,
      py::arg("options") = TopDownOptions{}, "(H, W, 3) uint8 RGB picture; the episode's teach path when given.");
}

}  // namespace
}  // namespace tango::py_bind
