// tango.control: the TANGO and RoboHop local controllers, their configs and debug records.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <chrono>

#include "bindings.hpp"
#include "config_binding.hpp"
#include "control/control_io.hpp"
#include "control/controller_vis.hpp"
#include "control/robohop_controller.hpp"
#include "control/tango_controller.hpp"
#include "numpy_mat.hpp"

namespace tango::py_bind {
namespace {
using namespace tango::control;

// Arrays given to one step, kept alive (and their contiguous copies) for its duration.
struct StepArrays {
  ControlInput input;
  py::object keep[4];
};

std::vector<SegmentCost> segmentCostsFromPython(const py::handle& obj) {
  if (py::isinstance<py::sequence>(obj) && !py::isinstance<py::array>(obj)) {
    const auto seq = py::reinterpret_borrow<py::sequence>(obj);
    if (py::len(seq) == 0) return {};
    if (py::isinstance<SegmentCost>(seq[0])) return obj.cast<std::vector<SegmentCost>>();
  }
  const auto rows = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(obj);
  require(rows && rows.ndim() == 2 && rows.shape(1) == 3,
          "segments: expected an (N, 3) array of (cost, x, y) rows or a list of SegmentCost");
  std::vector<SegmentCost> out;
  for (py::ssize_t i = 0; i < rows.shape(0); ++i) out.push_back({rows.at(i, 0), rows.at(i, 1), rows.at(i, 2)});
  return out;
}

StepArrays stepArrays(const py::object& depth, const py::object& traversable, const py::array& goal_mask,
                      const py::object& segments, const py::object& instances) {
  StepArrays a;
  if (!depth.is_none()) a.input.depth = matFromArray(asArray(depth, "depth"), "depth", &a.keep[0]);
  if (!traversable.is_none())
    a.input.traversable = matFromArray(asArray(traversable, "traversable"), "traversable", &a.keep[1]);
  a.input.goal_mask = matFromArray(goal_mask, "goal_mask", &a.keep[2]);
  if (!instances.is_none()) a.input.instances = matFromArray(asArray(instances, "instances"), "instances", &a.keep[3]);
  if (!segments.is_none()) a.input.segments = segmentCostsFromPython(segments);
  return a;
}

py::array cellsArray(const std::vector<BevCell>& cells) {
  py::array_t<int> out({static_cast<py::ssize_t>(cells.size()), py::ssize_t{2}});
  auto m = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < cells.size(); ++i) {
    m(i, 0) = cells[i].row;
    m(i, 1) = cells[i].col;
  }
  return out;
}

py::object jsonToPython(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

}  // namespace

void bindControl(py::module_& parent) {
  py::module_ m = parent.def_submodule("control", "TANGO BEV planner and RoboHop segment servoing (docs/reference.md §11, §12).");

  bindConfig<BevConfig>(m, "BevConfig", "Bird's-eye-view grid and cost map of the TANGO controller.")
      .def_property_readonly("rows", &BevConfig::rows)
      .def_property_readonly("cols", &BevConfig::cols);
  bindConfig<RoboHopConfig>(m, "RoboHopConfig", "RoboHop segment servoing (paper Eq. 1).");
  bindConfig<TangoControllerConfig>(m, "TangoControllerConfig", "The TANGO local controller.");
  m.def("tango_fallback_preset", &tangoFallbackPreset, "The RoboHop settings of the TANGO fallback (docs/reference.md §11.8).");

  py::enum_<ActingController>(m, "ActingController")
      .value("TANGO", ActingController::kTango)
      .value("ROBOHOP", ActingController::kRoboHop)
      .value("NONE", ActingController::kNone);
  py::enum_<StepReason>(m, "StepReason")
      .value("TANGO_PATH", StepReason::kTangoPath)
      .value("TOO_FEW_FREE_CELLS", StepReason::kTooFewFreeCells)
      .value("PATH_TOO_SHORT", StepReason::kPathTooShort)
      .value("GOAL_WITHOUT_DEPTH", StepReason::kGoalWithoutDepth)
      .value("ROBOHOP_ONLY", StepReason::kRoboHopOnly)
      .value("LOST_TURN", StepReason::kLostTurn);

  py::class_<SegmentCost>(m, "SegmentCost", "A segment as RoboHop sees it: path-length cost and centroid (x = col, y = row).")
      .def(py::init([](double cost, double x, double y) { return SegmentCost{cost, x, y}; }), py::arg("cost"),
           py::arg("x"), py::arg("y"))
      .def_readwrite("cost", &SegmentCost::cost)
      .def_readwrite("x", &SegmentCost::x)
      .def_readwrite("y", &SegmentCost::y)
      .def("__repr__", [](const SegmentCost& s) { return fmt::format("SegmentCost(cost={}, x={}, y={})", s.cost, s.x, s.y); });

  py::class_<GoalPoint>(m, "GoalPoint", "The metric sub-goal: farthest pixel of the least-cost goal region.")
      .def_readonly("min_cost", &GoalPoint::min_cost)
      .def_readonly("goal_known", &GoalPoint::goal_known)
      .def_readonly("has_depth", &GoalPoint::has_depth)
      .def_readonly("pixel_row", &GoalPoint::pixel_row)
      .def_readonly("pixel_col", &GoalPoint::pixel_col)
      .def_readonly("tied_pixels", &GoalPoint::tied_pixels)
      .def_readonly("depth_m", &GoalPoint::depth_m)
      .def_readonly("camera_point", &GoalPoint::camera_point)
      .def_property_readonly("cell", [](const GoalPoint& g) { return py::make_tuple(g.cell.row, g.cell.col); },
                             "(row, col) in the BEV grid");

  py::class_<TangoDebug>(m, "TangoDebug", "What the TANGO controller computed this step (arrays share its memory).")
      .def_readonly("reference_compat", &TangoDebug::reference_compat)
      .def_property_readonly("bev_free", [](const TangoDebug& d) { return arrayOrNone(d.bev.free); },
                             "(rows, cols) uint8 0/1, row 0 nearest the robot")
      .def_property_readonly("bev_occupied", [](const TangoDebug& d) { return arrayOrNone(d.bev.occupied); },
                             "(rows, cols) uint8 0/1")
      .def_property_readonly("points_used", [](const TangoDebug& d) { return d.bev.points_used; })
      .def_property_readonly("eroded", [](const TangoDebug& d) { return arrayOrNone(d.eroded); },
                             "(rows, cols) uint8 free cells after the safety margin")
      .def_property_readonly("cost", [](const TangoDebug& d) { return arrayOrNone(d.cost); },
                             "(rows, cols) float32 planning cost, or None when not planned")
      .def_readonly("free_cells", &TangoDebug::free_cells)
      .def_readonly("goal", &TangoDebug::goal)
      .def_property_readonly("start", [](const TangoDebug& d) { return py::make_tuple(d.start.row, d.start.col); })
      .def_property_readonly("cells", [](const TangoDebug& d) { return cellsArray(d.cells); },
                             "(N, 2) int32 planned (row, col) cells, start first")
      .def_property_readonly(
          "path",
          [](const TangoDebug& d) {
            py::array_t<double> out({static_cast<py::ssize_t>(d.path.poses.size()), py::ssize_t{3}});
            auto a = out.mutable_unchecked<2>();
            for (std::size_t i = 0; i < d.path.poses.size(); ++i) {
              a(i, 0) = d.path.poses[i].x_m;
              a(i, 1) = d.path.poses[i].z_m;
              a(i, 2) = d.path.poses[i].heading_rad;
            }
            return out;
          },
          "(N, 3) float64 smoothed path (x_m, z_m, heading_rad), camera frame on the floor")
      .def_property_readonly("spline_used", [](const TangoDebug& d) { return d.path.spline_used; })
      .def_readonly("theta_target_rad", &TangoDebug::theta_target_rad);

  py::class_<RoboHopDebug>(m, "RoboHopDebug", "What RoboHop servoing computed this step.")
      .def_readonly("segments", &RoboHopDebug::segments)
      .def_readonly("weights", &RoboHopDebug::weights)
      .def_readonly("inliers", &RoboHopDebug::inliers)
      .def_readonly("degenerate", &RoboHopDebug::degenerate)
      .def_readonly("x_offset_px", &RoboHopDebug::x_offset_px);

  py::class_<ControlOutput>(m, "ControlOutput", "One controller step: the command and the debug record.")
      .def_readonly("command", &ControlOutput::command, "v_m forward, yaw_rad > 0 turns RIGHT")
      .def_readonly("acting", &ControlOutput::acting)
      .def_readonly("reason", &ControlOutput::reason)
      .def_readonly("fallback_allowed", &ControlOutput::fallback_allowed)
      .def_readonly("tango", &ControlOutput::tango)
      .def_readonly("robohop", &ControlOutput::robohop)
      .def(
          "to_json", [](const ControlOutput& o, bool cells) { return controlOutputJson(o, cells); },
          py::arg("cells") = true, "The JSON summary `tango control step --json` prints.")
      .def(
          "to_dict", [](const ControlOutput& o, bool cells) { return jsonToPython(controlOutputJson(o, cells)); },
          py::arg("cells") = true, "to_json() parsed into a dict.")
      .def("__str__", [](const ControlOutput& o) { return controlOutputText(o); })
      .def("__repr__", [](const ControlOutput& o) {
        return fmt::format("ControlOutput(command=Command(v_m={}, yaw_rad={}), acting={}, reason={})", o.command.v_m,
                           o.command.yaw_rad, toString(o.acting), toString(o.reason));
      });

  m.def("controller_intrinsics", &controllerIntrinsics, py::arg("camera"), py::arg("reference_compat") = false,
        "The intrinsics the controller uses for `camera` (the reference's when reference_compat).");

  const char* step_doc =
      "One step. depth: (H, W) float32 metres (0 = no hit); traversable: (H, W) bool/uint8; goal_mask: (H, W) "
      "float32 path-length costs (>= 99 unknown); optional RoboHop segments: (N, 3) (cost, x, y) array or list of "
      "SegmentCost; optional instances: (H, W) int32. Arrays are used in place when C-contiguous. Raises "
      "tango.Error on wrong shapes, dtypes or values.";
  py::class_<TangoController>(m, "TangoController", "The TANGO local controller (docs/reference.md §11); one per episode.")
      .def(py::init<TangoControllerConfig, const Intrinsics&>(), py::arg("config"), py::arg("intrinsics"))
      .def(py::init([](const TangoControllerConfig& config, const CameraConfig& camera) {
             return TangoController(config, controllerIntrinsics(camera, config.reference_compat));
           }),
           py::arg("config"), py::arg("camera"), "Intrinsics from the camera (controller_intrinsics).")
      .def(
          "step",
          [](TangoController& c, const py::array& depth, const py::array& traversable, const py::array& goal_mask,
             const py::object& segments, const py::object& instances) {
            StepArrays a = stepArrays(depth, traversable, goal_mask, segments, instances);
            py::gil_scoped_release release;
            return c.step(a.input);
          },
          py::arg("depth"), py::arg("traversable"), py::arg("goal_mask"), py::arg("segments") = py::none(),
          py::arg("instances") = py::none(), step_doc)
      .def(
          "time_steps",
          [](TangoController& c, const py::array& depth, const py::array& traversable, const py::array& goal_mask,
             int repeats) {
            require(repeats > 0, "time_steps: repeats = {}: expected > 0", repeats);
            StepArrays a = stepArrays(depth, traversable, goal_mask, py::none(), py::none());
            py::gil_scoped_release release;
            const auto t0 = std::chrono::steady_clock::now();
            for (int i = 0; i < repeats; ++i) c.step(a.input);
            return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / repeats;
          },
          py::arg("depth"), py::arg("traversable"), py::arg("goal_mask"), py::arg("repeats") = 100,
          "Seconds per step of a C++ loop of `repeats` steps on these inputs (for the overhead benchmark).")
      .def("reset", &TangoController::reset, "New episode: clears the PID state.")
      .def_property_readonly("config", &TangoController::config)
      .def_property_readonly("intrinsics", &TangoController::intrinsics);

  py::class_<RoboHopController>(m, "RoboHopController", "RoboHop segment servoing as a controller (docs/reference.md §12).")
      .def(py::init<RoboHopConfig, bool>(), py::arg("config") = RoboHopConfig{}, py::arg("reference_compat") = false)
      .def(
          "step",
          [](const RoboHopController& c, const py::array& goal_mask, const py::object& segments,
             const py::object& instances) {
            StepArrays a = stepArrays(py::none(), py::none(), goal_mask, segments, instances);
            py::gil_scoped_release release;
            return c.step(a.input);
          },
          py::arg("goal_mask"), py::arg("segments") = py::none(), py::arg("instances") = py::none(),
          "One step from the goal mask and optional segments / instance ids (see TangoController.step).");

  m.def(
      "segments_from_instances",
      [](const py::array& instances, const py::array& goal_mask) {
        py::object k1, k2;
        return segmentsFromInstances(matFromArray(instances, "instances", &k1), matFromArray(goal_mask, "goal_mask", &k2));
      },
      py::arg("instances"), py::arg("goal_mask"), "One SegmentCost per instance id (docs/reference.md §12.1).");
  m.def(
      "segments_from_goal_mask",
      [](const py::array& goal_mask) {
        py::object k;
        return segmentsFromGoalMask(matFromArray(goal_mask, "goal_mask", &k));
      },
      py::arg("goal_mask"), "One SegmentCost per 4-connected region of equal cost.");
  m.def(
      "render_control_debug",
      [](const ControlOutput& out, const BevConfig& bev, int cell_px) {
        return arrayFromMat(renderControlDebug(out, bev, cell_px));
      },
      py::arg("output"), py::arg("bev") = BevConfig{}, py::arg("cell_px") = 4,
      "(H, W, 3) uint8 RGB picture of a TANGO step: occupancy and cost map with the path.");

  py::enum_<ArrayKind>(m, "ArrayKind")
      .value("DEPTH", ArrayKind::kDepth)
      .value("TRAVERSABLE", ArrayKind::kTraversable)
      .value("GOAL_MASK", ArrayKind::kGoalMask)
      .value("INSTANCES", ArrayKind::kInstances);
  m.def(
      "load_control_array",
      [](const std::filesystem::path& path, ArrayKind kind, double png_depth_scale) {
        return arrayFromMat(loadControlArray(path, kind, png_depth_scale));
      },
      py::arg("path"), py::arg("kind"), py::arg("png_depth_scale") = 0.001,
      "Reads a saved controller input (.npy, .png, .tif) as `tango control step` does.");
}

}  // namespace tango::py_bind
