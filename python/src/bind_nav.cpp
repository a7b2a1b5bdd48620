// tango.nav: the Navigator (perception → localisation → goal mask → controller per frame)
// with numpy frames as robots give them. Frames are checked here with numpy's words:
// shapes as (rows, cols[, channels]) and dtypes by name.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "bindings.hpp"
#include "config_binding.hpp"
#include "nav/nav_step_json.hpp"
#include "nav/navigator.hpp"
#include "numpy_mat.hpp"

namespace tango::py_bind {
namespace {
using namespace tango::nav;

std::string shapeOf(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

std::string dtypeName(const py::array& a) { return py::str(static_cast<const py::handle&>(a.dtype())); }

// `obj` as an array in native byte order (big-endian arrays are converted).
py::array nativeArray(const py::object& obj, const char* what) {
  require(py::isinstance<py::array>(obj), "{}: expected a numpy array, got {}", what,
          std::string(py::str(obj.get_type().attr("__name__"))));
  py::array a = obj.cast<py::array>();
  if (a.dtype().attr("byteorder").cast<std::string>() == ">")
    a = a.attr("astype")(a.dtype().attr("newbyteorder")("=")).cast<py::array>();
  return a;
}

// The checked numpy arrays of one frame, and the Mats over them (valid while this lives).
struct FrameArrays {
  NavFrame frame;
  py::object keep[3];
};

FrameArrays frameArrays(const py::array& image_in, const py::object& depth_in, const py::object& timestamp,
                        const py::object& intrinsics, const std::string& color, const py::object& instances_in,
                        const std::optional<Pose>& pose) {
  FrameArrays f;
  const py::array image = nativeArray(image_in, "image");
  require(dtypeName(image) == "uint8", "image: dtype {}: expected uint8", dtypeName(image));
  require(image.ndim() == 2 || (image.ndim() == 3 && (image.shape(2) == 3 || image.shape(2) == 4)),
          "image: shape {}: expected (rows, cols, 3), (rows, cols, 4) or (rows, cols)", shapeOf(image));
  f.frame.image = matFromArray(image, "image", &f.keep[0]);
  f.frame.color = enumNames(ColorOrder{}).parse(color);
  if (!depth_in.is_none()) {
    const py::array depth = nativeArray(depth_in, "depth");
    const std::string dt = dtypeName(depth);
    require(dt == "float32" || dt == "float64" || dt == "uint16",
            "depth: dtype {}: expected float32 or float64 metres, or uint16 millimetres", dt);
    require(depth.ndim() == 2 || (depth.ndim() == 3 && depth.shape(2) == 1),
            "depth: shape {}: expected (rows, cols)", shapeOf(depth));
    require(depth.shape(0) == image.shape(0) && depth.shape(1) == image.shape(1),
            "depth: shape {}: expected the image's (rows, cols) = ({}, {})", shapeOf(depth), image.shape(0),
            image.shape(1));
    const py::array rows_cols =
        depth.ndim() == 3 ? depth.attr("reshape")(depth.shape(0), depth.shape(1)).cast<py::array>() : depth;
    f.frame.depth = matFromArray(rows_cols, "depth", &f.keep[1]);
  }
  if (!instances_in.is_none()) {
    const py::array instances = nativeArray(instances_in, "instances");
    require(dtypeName(instances) == "int32" && instances.ndim() == 2,
            "instances: {} array of shape {}: expected int32 (rows, cols)", dtypeName(instances), shapeOf(instances));
    f.frame.instances = matFromArray(instances, "instances", &f.keep[2]);
  }
  if (!timestamp.is_none()) f.frame.timestamp_s = timestamp.cast<double>();
  if (!intrinsics.is_none()) {
    if (py::isinstance<Intrinsics>(intrinsics)) {
      f.frame.intrinsics = intrinsics.cast<Intrinsics>();
    } else {
      const auto k = intrinsics.cast<std::vector<double>>();
      require(k.size() == 4, "intrinsics: {} values: expected (fx, fy, cx, cy) or a tango.Intrinsics", k.size());
      f.frame.intrinsics = Intrinsics{k[0], k[1], k[2], k[3], static_cast<int>(image.shape(1)),
                                      static_cast<int>(image.shape(0))};
    }
  }
  f.frame.pose = pose;
  return f;
}

// Calls a Python object's snap(point) and geodesic_to_goal(point) (e.g. over habitat-sim's
// pathfinder) for gt-metric.
class PythonOracle final : public GeodesicOracle {
 public:
  explicit PythonOracle(py::object impl) : impl_(std::move(impl)) {
    require(py::hasattr(impl_, "snap") && py::hasattr(impl_, "geodesic_to_goal"),
            "geodesic: expected an object with snap(point) and geodesic_to_goal(point) methods");
  }
  std::optional<Vec3d> snap(const Vec3d& p) override {
    py::gil_scoped_acquire gil;
    const py::object r = impl_.attr("snap")(p);
    return r.is_none() ? std::nullopt : std::optional<Vec3d>(r.cast<Vec3d>());
  }
  double geodesicToGoal(const Vec3d& p) override {
    py::gil_scoped_acquire gil;
    return impl_.attr("geodesic_to_goal")(p).cast<double>();
  }

 private:
  py::object impl_;
};

// A Navigator and what it references, kept alive with it.
struct NavigatorHolder {
  std::shared_ptr<const InstanceCategories> categories;
  std::unique_ptr<PythonOracle> python_oracle;  // a Python object's methods, or
  py::object cpp_oracle;                        // a C++ GeodesicOracle (tango.eval.NavMeshOracle)
  std::unique_ptr<Navigator> navigator;
};

std::shared_ptr<const NavMap> navMapFromPython(const py::object& map) {
  if (map.is_none()) return nullptr;
  if (py::isinstance<NavMap>(map)) return map.cast<std::shared_ptr<NavMap>>();
  if (py::isinstance<topomap::TopoMap>(map)) return std::make_shared<const NavMap>(map.cast<topomap::TopoMap>());
  return NavMap::load(map.cast<std::filesystem::path>());
}

NavGoal navGoalFromPython(const py::object& goal) {
  if (py::isinstance<py::str>(goal)) return parseNavGoal(goal.cast<std::string>());
  return goal.cast<NavGoal>();
}

py::object jsonToPython(const nlohmann::json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

template <class T>
py::object orNone(const std::optional<T>& v) {
  return v ? py::cast(*v) : py::none();
}

}  // namespace

void bindNav(py::module_& parent) {
  py::module_ m = parent.def_submodule("nav", "The Navigator: one step per camera frame, as a robot drives it.");

  bindConfig<VelocityConfig>(m, "VelocityConfig", "Limits of the velocity command.");
  bindConfig<LostRecoveryConfig>(m, "LostRecoveryConfig", "Turning in place after a lost stretch.");
  bindConfig<NavigatorConfig>(m, "NavigatorConfig", "Everything a Navigator runs with.");
  m.def(
      "load_navigator_config",
      [](const NavigatorConfig& base, const std::string& path, const std::vector<std::string>& overrides) {
        return loadNavigatorConfig(base, path, overrides);
      },
      py::arg("base") = NavigatorConfig{}, py::arg("path") = "", py::arg("overrides") = std::vector<std::string>{},
      "`base`, then a YAML file (empty = none), then 'key=value' overrides; validated.");
  m.attr("CONTROLLERS") = py::cast(enumNames(ControllerKind{}).names());
  m.attr("GOAL_SOURCES") = py::cast(enumNames(GoalSourceKind{}).names(true));

  py::class_<GeodesicOracle>(m, "GeodesicOracle", "Simulator geodesics for gt-metric (tango.eval.NavMeshOracle).");

  py::class_<NavGoal>(m, "NavGoal", "Where to go, in terms of the map.")
      .def_static("stored", &NavGoal::stored, "The map's stored goal node.")
      .def_static("node", &NavGoal::mapNode, py::arg("node"))
      .def_static(
          "image_mask",
          [](int image, const py::array& mask) {
            py::object keep;
            const cv::Mat m8 = matFromArray(mask, "mask", &keep) != 0;  // any nonzero value, any dtype
            return NavGoal::imageMask(image, m8);
          },
          py::arg("image"), py::arg("mask"), "The object of teach image `image` under `mask` (nonzero = goal).")
      .def_static("image_pixel", &NavGoal::imagePixel, py::arg("image"), py::arg("row"), py::arg("col"))
      .def_static("category", &NavGoal::lastImageCategory, py::arg("name"),
                  "The last teach image's (largest) object of a category (needs categories).")
      .def_static("instance", &NavGoal::instance, py::arg("id"), "The last map node showing a simulator instance.")
      .def_static("parse", &parseNavGoal, py::arg("text"),
                  "map | node:N | image:I,pixel:ROW,COL | image:I,mask:PNG | category:NAME | instance:ID")
      .def("describe", &NavGoal::describe)
      .def("__repr__", [](const NavGoal& g) { return "NavGoal(" + g.describe() + ")"; });

  py::class_<NavMap, std::shared_ptr<NavMap>>(m, "NavMap",
                                              "A map with its matcher and image features, held once and shared.")
      .def(py::init([](const topomap::TopoMap& map) { return std::make_shared<NavMap>(map); }), py::arg("map"))
      .def_static(
          "load", [](const std::filesystem::path& dir) { return std::const_pointer_cast<NavMap>(NavMap::load(dir)); },
          py::arg("dir"))
      .def_property_readonly("map", &NavMap::map, py::return_value_policy::reference_internal)
      .def_property_readonly("feature_count", [](const NavMap& m) { return m.features().size(); },
                             "map images with features (extracted on first use)");

  py::class_<VelocityCommand>(m, "VelocityCommand", "Base velocity, REP 103: x forward, angular > 0 turns LEFT.")
      .def_readonly("linear_m_s", &VelocityCommand::linear_m_s)
      .def_readonly("angular_rad_s", &VelocityCommand::angular_rad_s)
      .def_readonly("limited", &VelocityCommand::limited)
      .def("__repr__", [](const VelocityCommand& v) {
        return fmt::format("VelocityCommand(linear_m_s={}, angular_rad_s={}, limited={})", v.linear_m_s,
                           v.angular_rad_s, v.limited);
      });

  py::class_<NavStep>(m, "NavStep", "One Navigator step: the command and what decided it (arrays share its memory).")
      .def_readonly("displacement", &NavStep::displacement, "per-step motion: v_m metres, yaw_rad > 0 turns RIGHT")
      .def_readonly("velocity", &NavStep::velocity)
      .def_readonly("dt_s", &NavStep::dt_s)
      .def_property_readonly("localization", [](const NavStep& s) { return enumName(s.localization); },
                             "localized | relocalized | tracked | lost")
      .def_property_readonly("image", [](const NavStep& s) { return orNone(s.image); }, "teach-image estimate")
      .def_property_readonly("confidence", [](const NavStep& s) { return orNone(s.confidence); },
                             "localiser's belief within 2 images of the estimate, 0..1")
      .def_property_readonly("path_length", [](const NavStep& s) { return orNone(s.path_length); })
      .def_property_readonly("goal_distance_m", [](const NavStep& s) { return orNone(s.goal_distance_m); })
      .def_readonly("arrived", &NavStep::arrived)
      .def_readonly("control", &NavStep::control, "acting controller, reason, BEV, path")
      .def_readonly("segments", &NavStep::segments)
      .def_readonly("goal", &NavStep::goal, "goal mask: costs (H, W) float32, per-segment costs")
      .def_property_readonly("depth", [](const NavStep& s) { return arrayOrNone(s.depth); }, "(H, W) float32 metres")
      .def_property_readonly("traversable", [](const NavStep& s) { return arrayOrNone(s.traversable); },
                             "(H, W) uint8 0/1")
      .def("to_dict", [](const NavStep& s) { return jsonToPython(navStepJson(s)); },
           "The JSON line `tango navigate` writes for the step.")
      .def("__repr__", [](const NavStep& s) { return "NavStep(" + navStepJson(s).dump() + ")"; });

  const char* step_doc =
      "One step. image: (rows, cols, 3) uint8 (or 4 channels, or (rows, cols) grey) in `color` order ('rgb' or "
      "'bgr'); depth: (rows, cols) float32 / float64 metres or uint16 millimetres, NaN / inf / 0 = no reading; "
      "timestamp: seconds (monotonic) or None (steps tango.time_delta_s apart); intrinsics: (fx, fy, cx, cy) or a "
      "tango.Intrinsics (None: the config camera's); instances, pose: simulator ground truth for the gt sources.";
  py::class_<NavigatorHolder>(m, "Navigator", "The navigation loop as a library (one per robot).")
      .def(py::init([](const NavigatorConfig& config, const py::object& map, const py::object& goal,
                       const py::object& categories, const py::object& geodesic, std::optional<int> start_image) {
             auto h = std::make_unique<NavigatorHolder>();
             h->categories = categoriesFromPython(categories);
             GeodesicOracle* oracle = nullptr;
             if (py::isinstance<GeodesicOracle>(geodesic)) {
               h->cpp_oracle = geodesic;
               oracle = geodesic.cast<GeodesicOracle*>();
             } else if (!geodesic.is_none()) {
               h->python_oracle = std::make_unique<PythonOracle>(geodesic);
               oracle = h->python_oracle.get();
             }
             NavContext context{h->categories.get(), oracle, nullptr};
             h->navigator = std::make_unique<Navigator>(config, navMapFromPython(map), navGoalFromPython(goal),
                                                        context, start_image);
             return h;
           }),
           py::arg("config"), py::arg("map"), py::arg("goal") = "map", py::arg("categories") = py::none(),
           py::arg("geodesic") = py::none(), py::arg("start_image") = py::none(),
           "map: NavMap, TopoMap, a map folder or None (gt-metric); goal: NavGoal or its text; categories: dict {id: "
           "category} or a sim.Scene (gt back-ends, category goals); geodesic (gt-metric): a GeodesicOracle "
           "(tango.eval.NavMeshOracle) or any object with snap(point) and geodesic_to_goal(point); start_image "
           "seeds the localiser.")
      .def(
          "step",
          [](NavigatorHolder& h, const py::array& image, const py::object& depth, const py::object& timestamp,
             const py::object& intrinsics, const std::string& color, const py::object& instances,
             const std::optional<Pose>& pose) {
            const FrameArrays f = frameArrays(image, depth, timestamp, intrinsics, color, instances, pose);
            py::gil_scoped_release release;
            NavStep s = h.navigator->step(f.frame);
            // Float32 depth is used in place: the step outlives the caller's array, so it gets its own copy.
            if (!s.depth.empty() && s.depth.data == f.frame.depth.data) s.depth = s.depth.clone();
            return s;
          },
          py::arg("image"), py::arg("depth") = py::none(), py::arg("timestamp") = py::none(),
          py::arg("intrinsics") = py::none(), py::arg("color") = "rgb", py::arg("instances") = py::none(),
          py::arg("pose") = py::none(), step_doc)
      .def(
          "time_steps",
          [](NavigatorHolder& h, const py::array& image, const py::object& depth, const py::object& instances,
             const std::optional<Pose>& pose, int repeats) {
            require(repeats > 0, "time_steps: repeats = {}: expected > 0", repeats);
            const FrameArrays f = frameArrays(image, depth, py::none(), py::none(), "rgb", instances, pose);
            py::gil_scoped_release release;
            const auto t0 = std::chrono::steady_clock::now();
            for (int i = 0; i < repeats; ++i) h.navigator->step(f.frame);
            return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / repeats;
          },
          py::arg("image"), py::arg("depth") = py::none(), py::arg("instances") = py::none(),
          py::arg("pose") = py::none(), py::arg("repeats") = 100,
          "Seconds per step of a C++ loop of `repeats` steps on this frame (for the overhead benchmark).")
      .def("reset", [](NavigatorHolder& h, std::optional<int> start) { h.navigator->reset(start); },
           py::arg("start_image") = py::none(), "A new episode towards the same goal.")
      .def(
          "set_goal",
          [](NavigatorHolder& h, const py::object& goal, std::optional<int> start) {
            h.navigator->setGoal(navGoalFromPython(goal), start);
          },
          py::arg("goal"), py::arg("start_image") = py::none(), "A new goal on the same map (no re-extraction).")
      .def_property_readonly("config", [](const NavigatorHolder& h) { return h.navigator->config(); })
      .def_property_readonly("goal", [](const NavigatorHolder& h) { return h.navigator->goal(); })
      .def_property_readonly(
          "resolved_goal",
          [](const NavigatorHolder& h) -> py::object {
            const auto& g = h.navigator->resolvedGoal();
            if (!g) return py::none();
            return py::make_tuple(g->node, g->image, g->instance_id);
          },
          "(node, teach image, instance id) of the goal in the map, or None without a map");
}

}  // namespace tango::py_bind
