// tango.eval: the simulated world of a scene, the episode runner and dataset evaluation.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <opencv2/imgproc.hpp>

#include "bindings.hpp"
#include "config_binding.hpp"
#include "eval/episode_runner.hpp"
#include "eval/eval_config.hpp"
#include "eval/evaluation.hpp"
#include "eval/navmesh_oracle.hpp"
#include "eval/run_figure.hpp"
#include "eval/teach_folder.hpp"
#include "eval/world.hpp"
#include "numpy_mat.hpp"

namespace tango::py_bind {
namespace {
using namespace tango::eval;

// EpisodeRunner keeps references to what it is given: this holds copies that live as long.
struct Runner {
  std::shared_ptr<const World> world;
  sim::Episode episode;
  std::vector<Observation> teach;
  EvalConfig config;
  std::unique_ptr<EpisodeRunner> runner;
  std::optional<RunFigureBase> figure;
};

py::object jsonToPython(const nlohmann::json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

// An enum member of C as a str property (its name; setting parses through the one table).
template <class C, class E>
void nameProperty(py::class_<C>& cls, const char* name, E C::*member) {
  cls.def_property(
      name, [member](const C& self) { return enumName(self.*member); },
      [member](C& self, const std::string& value) { self.*member = parseEnum<E>(value); });
}

}  // namespace

namespace {

// What tango.topomap gains from the simulator: gt-metric masks on a navmesh, benchmark episode folders.
void bindTopomapSimulator(py::module_ topomap) {
  using namespace tango::topomap;
  topomap.def(
      "gt_metric_goal_mask",
      [](const py::array& instances, const py::array& depth, const Intrinsics& intrinsics, const Pose& pose,
         double camera_height_m, const sim::NavMesh& navmesh, const Vec3d& goal_position, const GtMetricConfig& config) {
        py::object k1, k2;
        const GtMetricView view{matFromArray(instances, "instances", &k1), matFromArray(depth, "depth", &k2),
                                intrinsics, worldFromCamera(pose, camera_height_m), pose.position, {}};
        py::gil_scoped_release release;
        return gtMetricGoalMask(view, navmesh, goal_position, config);
      },
      py::arg("instances"), py::arg("depth"), py::arg("intrinsics"), py::arg("pose"), py::arg("camera_height_m"),
      py::arg("navmesh"), py::arg("goal_position"), py::arg("config") = GtMetricConfig{},
      "gt-metric goal mask: each visible instance costs its geodesic distance to the goal.");
  topomap.attr("load_teach_run") = py::cpp_function(
      &loadTeachFolder, py::name("load_teach_run"), py::scope(topomap), py::sibling(py::none()), py::arg("dir"),
      "Plain teach folder (images/, depth/, instances/, episode.json) or benchmark episode folder.");
}

}  // namespace

void bindEval(py::module_& parent) {
  bindTopomapSimulator(parent.attr("topomap").cast<py::module_>());
  py::module_ m = parent.def_submodule("eval", "Simulated worlds, the episode runner and dataset evaluation.");

  bindConfig<EvalConfig>(m, "EvalConfig", "Everything `tango eval` runs with.");
  m.def("load_eval_config", &loadEvalConfig, py::arg("path") = "", py::arg("overrides") = std::vector<std::string>{},
        "YAML file (empty = defaults) plus 'key=value' overrides.");

  py::class_<World, std::shared_ptr<World>>(m, "World", "Scene + navmesh + renderer of one scene, built once.")
      .def(py::init([](sim::Scene scene, const sim::NavMeshConfig& navmesh, const sim::RenderConfig& render) {
             py::gil_scoped_release release;
             return std::make_shared<World>(std::move(scene), navmesh, render);
           }),
           py::arg("scene"), py::arg("navmesh") = sim::NavMeshConfig{}, py::arg("render") = sim::RenderConfig{})
      .def_static("of_episode", [](const sim::Episode& e, const sim::RenderConfig& render) {
                    return std::const_pointer_cast<World>(loadWorld(e, render));
                  }, py::arg("episode"), py::arg("render") = sim::RenderConfig{},
                  "The world of an episode's scene (regenerated house or imported mesh).")
      .def_property_readonly("scene", [](const World& w) -> const sim::Scene& { return w.scene; },
                             py::return_value_policy::reference_internal)
      .def_property_readonly("navmesh", [](const World& w) -> const sim::NavMesh& { return w.navmesh; },
                             py::return_value_policy::reference_internal)
      .def_property_readonly("renderer", [](const World& w) -> const sim::Renderer& { return w.renderer; },
                             py::return_value_policy::reference_internal);

  py::class_<NavMeshOracle, nav::GeodesicOracle>(m, "NavMeshOracle",
                                                 "gt-metric geodesics on a navmesh to a goal, memoised on a 2 cm grid.")
      .def(py::init([](py::object navmesh, const Vec3d& goal) {
             return std::make_unique<NavMeshOracle>(navmesh.cast<const sim::NavMesh&>(), goal);
           }),
           py::arg("navmesh"), py::arg("goal"), py::keep_alive<1, 2>())
      .def("snap", &NavMeshOracle::snap, py::arg("point"))
      .def("geodesic_to_goal", &NavMeshOracle::geodesicToGoal, py::arg("point"));

  py::enum_<Outcome>(m, "Outcome")
      .value("SUCCESS", Outcome::kSuccess)
      .value("EXCEEDED_STEPS", Outcome::kExceededSteps)
      .value("ERROR", Outcome::kError);
  // RunKey's modes are their names, as in results.jsonl and the config classes.
  py::class_<RunKey> run_key(m, "RunKey", "One run: episode x controller x goal source x difficulty x goal kind.");
  run_key
      .def(py::init([](std::string episode_id, const std::string& controller, const std::string& goal_source,
                       const std::string& difficulty, const std::string& goals, int max_steps) {
             return RunKey{std::move(episode_id), parseEnum<nav::ControllerKind>(controller),
                           parseEnum<nav::GoalSourceKind>(goal_source), parseEnum<sim::Difficulty>(difficulty),
                           parseEnum<GoalKind>(goals), max_steps};
           }),
           py::arg("episode_id"), py::arg("controller") = enumName(RunKey{}.controller),
           py::arg("goal_source") = enumName(RunKey{}.goal_source), py::arg("difficulty") = enumName(RunKey{}.difficulty),
           py::arg("goals") = enumName(RunKey{}.goals), py::arg("max_steps") = RunKey{}.max_steps)
      .def_readwrite("episode_id", &RunKey::episode_id)
      .def_readwrite("max_steps", &RunKey::max_steps)
      .def("__str__", &RunKey::str);
  nameProperty(run_key, "controller", &RunKey::controller);
  nameProperty(run_key, "goal_source", &RunKey::goal_source);
  nameProperty(run_key, "difficulty", &RunKey::difficulty);
  nameProperty(run_key, "goals", &RunKey::goals);
  py::class_<EpisodeResult>(m, "EpisodeResult", "The outcome and metrics of one run.")
      .def_readonly("key", &EpisodeResult::key)
      .def_readonly("outcome", &EpisodeResult::outcome)
      .def_readonly("error", &EpisodeResult::error)
      .def_readonly("steps", &EpisodeResult::steps)
      .def_readonly("start_geodesic_m", &EpisodeResult::start_geodesic_m)
      .def_readonly("final_geodesic_m", &EpisodeResult::final_geodesic_m)
      .def_readonly("path_length_m", &EpisodeResult::path_length_m)
      .def_readonly("spl", &EpisodeResult::spl)
      .def_readonly("collisions", &EpisodeResult::collisions)
      .def_readonly("fallback_fraction", &EpisodeResult::fallback_fraction)
      .def_readonly("lost_fraction", &EpisodeResult::lost_fraction)
      .def_readonly("tracked_fraction", &EpisodeResult::tracked_fraction)
      .def_readonly("localized_fraction", &EpisodeResult::localized_fraction)
      .def_readonly("wall_time_s", &EpisodeResult::wall_time_s)
      .def_property_readonly("success", &EpisodeResult::success)
      .def("to_dict", [](const EpisodeResult& r) { return jsonToPython(toJson(r)); }, "The results.jsonl line.");

  py::class_<Runner>(m, "EpisodeRunner", "Runs one episode's runs in its world (docs/reference.md §1 per-step loop).")
      .def(py::init([](std::shared_ptr<World> world, sim::Episode episode, std::vector<Observation> teach,
                       EvalConfig config) {
             config.validate();
             auto r = std::make_unique<Runner>();
             r->world = std::move(world);
             r->episode = std::move(episode);
             r->teach = std::move(teach);
             r->config = std::move(config);
             r->runner = std::make_unique<EpisodeRunner>(*r->world, r->episode, r->teach, r->config);
             return r;
           }),
           py::arg("world"), py::arg("episode"), py::arg("teach"), py::arg("config") = EvalConfig{})
      .def(
          "run",
          [](Runner& r, const RunKey& key) {
            RunTrace trace;
            EpisodeResult result;
            {
              py::gil_scoped_release release;
              result = r.runner->run(key, &trace);
            }
            std::vector<std::string> acting;
            for (auto a : trace.acting) acting.emplace_back(control::toString(a));
            py::array_t<double> positions({static_cast<py::ssize_t>(trace.positions.size()), py::ssize_t{3}});
            for (std::size_t i = 0; i < trace.positions.size(); ++i)
              for (int k = 0; k < 3; ++k) positions.mutable_at(i, k) = trace.positions[i][k];
            cv::Mat rgb;
            {
              py::gil_scoped_release release;
              if (!r.figure) r.figure = makeRunFigureBase(*r.world, r.episode);
              cv::cvtColor(drawRunFigure(*r.figure, trace, result), rgb, cv::COLOR_BGR2RGB);
            }
            py::dict out;
            out["result"] = result;
            out["positions"] = positions;
            out["acting"] = acting;
            out["picture"] = arrayFromMat(rgb);
            return out;
          },
          py::arg("key"),
          "Runs `key` to success or the step budget: {'result': EpisodeResult, 'positions': (steps+1, 3), "
          "'acting': per-step controller names, 'picture': (H, W, 3) RGB top-down picture of the run}.");

  m.def("run_keys_for", &runKeysFor, py::arg("episode"), py::arg("config"));
  py::class_<EvalSummary>(m, "EvalSummary")
      .def_readonly("runs_total", &EvalSummary::runs_total)
      .def_readonly("runs_skipped", &EvalSummary::runs_skipped)
      .def_readonly("runs_done", &EvalSummary::runs_done)
      .def_readonly("successes", &EvalSummary::successes)
      .def_readonly("wall_time_s", &EvalSummary::wall_time_s);
  m.def(
      "evaluate_dataset",
      [](const std::filesystem::path& dataset_dir, const std::filesystem::path& out_dir, const EvalConfig& config,
         bool progress, int stop_after, std::vector<std::string> episodes, const std::string& shard) {
        RunSelection selection;
        selection.episodes = std::move(episodes);
        if (!shard.empty()) selection.shard = parseShard(shard);
        return evaluateDataset(dataset_dir, out_dir, config, progress, stop_after, selection);
      },
      py::arg("dataset_dir"), py::arg("out_dir"), py::arg("config"), py::arg("progress") = false,
      py::arg("stop_after") = -1, py::arg("episodes") = std::vector<std::string>{}, py::arg("shard") = "",
      py::call_guard<py::gil_scoped_release>(),
      "Every run of a dataset (resumable), results.jsonl and the report in out_dir; `episodes` (ids) and "
      "`shard` ('I/N') select part of them.");
}

}  // namespace tango::py_bind
