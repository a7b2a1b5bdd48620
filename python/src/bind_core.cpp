// tango (core): camera configuration and intrinsics, poses, commands, npy files.
#include <pybind11/eigen.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>

#include "bindings.hpp"
#include "config_binding.hpp"
#include <opencv2/imgproc.hpp>

#include "core/atomic_file.hpp"
#include "core/camera.hpp"
#include "core/geometry.hpp"
#include "core/npy.hpp"
#include "core/observation.hpp"
#include "numpy_mat.hpp"

namespace tango::py_bind {
namespace {

// A config with a list field and a nested config, bound only to test bindConfig.
struct NestedConfigForTests {
  int steps = 500;
  std::vector<std::string> labels{"floor", "rug"};
  CameraConfig camera;
  void validate(const ConfigKey& key = {}) const {
    require(steps > 0, "{} = {}: expected > 0", key("steps"), steps);
    camera.validate(key / "camera");
  }
  template <class V>
  void visit(V&& v) {
    v("steps", steps, "max steps");
    v("labels", labels, "category names");
    v("camera", camera, "camera model");
  }
};

}  // namespace

void bindCore(py::module_& m) {
  bindConfig<CameraConfig>(m, "CameraConfig", "Pinhole camera of the robot or the simulator.");

  py::class_<Intrinsics>(m, "Intrinsics",
                         "Pinhole intrinsics. Pixel (row r, col c) has image coordinates u = c, v = r; camera frame "
                         "x right, y down, z forward.")
      .def(py::init<>())
      .def_static("from_config", &Intrinsics::fromConfig, py::arg("config"),
                  "Square pixels, principal point at the image centre, unless config.reference_intrinsics.")
      .def_readwrite("fx", &Intrinsics::fx)
      .def_readwrite("fy", &Intrinsics::fy)
      .def_readwrite("cx", &Intrinsics::cx)
      .def_readwrite("cy", &Intrinsics::cy)
      .def_readwrite("width", &Intrinsics::width)
      .def_readwrite("height", &Intrinsics::height)
      .def(
          "project",
          [](const Intrinsics& k, const Vec3d& p) {
            require(p.allFinite() && p.z() > 0, "Intrinsics.project: point ({}, {}, {}): expected finite with z > 0",
                    p.x(), p.y(), p.z());
            return k.project(p);
          },
          py::arg("point"), "Image coordinates (u, v) of a camera-frame point with z > 0.")
      .def(
          "unproject",
          [](const Intrinsics& k, double u, double v, double depth_m) {
            require(std::isfinite(u) && std::isfinite(v) && std::isfinite(depth_m) && depth_m >= 0,
                    "Intrinsics.unproject: (u, v, depth) = ({}, {}, {}): expected finite, depth >= 0", u, v, depth_m);
            return k.unproject(u, v, depth_m);
          },
          py::arg("u"), py::arg("v"), py::arg("depth_m"), "Camera-frame point of pixel (u, v) at planar depth.")
      .def("__repr__", [](const Intrinsics& k) {
        return fmt::format("Intrinsics(fx={}, fy={}, cx={}, cy={}, width={}, height={})", k.fx, k.fy, k.cx, k.cy,
                           k.width, k.height);
      });

  py::class_<Pose>(m, "Pose", "Agent pose: base position (world metres, y up) and yaw about +y (0 faces -z).")
      .def(py::init([](const Vec3d& position, double yaw_rad) { return Pose{position, yaw_rad}; }),
           py::arg("position") = Vec3d::Zero(), py::arg("yaw_rad") = 0.0)
      .def_readwrite("position", &Pose::position)
      .def_readwrite("yaw_rad", &Pose::yaw_rad)
      .def("forward", &Pose::forward, "Unit vector the agent faces, world frame.")
      .def("__repr__", [](const Pose& p) {
        return fmt::format("Pose(position=[{}, {}, {}], yaw_rad={})", p.position.x(), p.position.y(), p.position.z(),
                           p.yaw_rad);
      });

  py::class_<Command>(m, "Command",
                      "Controller output for one step: v_m forward (metres per step), yaw_rad > 0 turns RIGHT.")
      .def(py::init([](double v_m, double yaw_rad) { return Command{v_m, yaw_rad}; }), py::arg("v_m") = 0.0,
           py::arg("yaw_rad") = 0.0)
      .def_readwrite("v_m", &Command::v_m)
      .def_readwrite("yaw_rad", &Command::yaw_rad)
      .def("__repr__", [](const Command& c) { return fmt::format("Command(v_m={}, yaw_rad={})", c.v_m, c.yaw_rad); });

  py::class_<Observation>(m, "Observation",
                          "One camera frame: rgb (H, W, 3) uint8 RGB, depth (H, W) float32 metres (0 = no hit), "
                          "instances (H, W) int32 ids (0 = none); depth / instances are None when absent. The "
                          "constructor copies the arrays; the properties share the frame's memory.")
      .def(py::init([](const py::array& rgb, const py::object& depth, const py::object& instances) {
             Observation obs;
             py::object keep;
             obs.rgb = matFromArray(rgb, "rgb", &keep).clone();
             if (!depth.is_none()) obs.depth = matFromArray(asArray(depth, "depth"), "depth", &keep).clone();
             if (!instances.is_none())
               obs.instances = matFromArray(asArray(instances, "instances"), "instances", &keep).clone();
             validateObservation(obs, "Observation");
             return obs;
           }),
           py::arg("rgb"), py::arg("depth") = py::none(), py::arg("instances") = py::none())
      .def_property_readonly("rgb", [](const Observation& o) { return arrayOrNone(o.rgb); })
      .def_property_readonly("depth", [](const Observation& o) { return arrayOrNone(o.depth); })
      .def_property_readonly("instances", [](const Observation& o) { return arrayOrNone(o.instances); })
      .def("__repr__", [](const Observation& o) {
        return fmt::format("Observation({}x{}, depth={}, instances={})", o.rgb.cols, o.rgb.rows, !o.depth.empty(),
                           !o.instances.empty());
      });

  m.def("wrap_angle", &wrapAngle, py::arg("angle_rad"), "Wraps an angle into (-pi, pi].");
  m.def(
      "world_from_agent", [](const Pose& p) { return Eigen::Matrix4d(worldFromAgent(p).matrix()); }, py::arg("pose"),
      "4x4 transform from agent-base coordinates (x right, y up, z back) to world.");
  m.def(
      "world_from_camera",
      [](const Pose& p, double camera_height_m) { return Eigen::Matrix4d(worldFromCamera(p, camera_height_m).matrix()); },
      py::arg("pose"), py::arg("camera_height_m"),
      "4x4 transform from camera coordinates (x right, y down, z forward) to world.");

  m.def(
      "read_npy", [](const std::filesystem::path& path) { return arrayFromMat(readNpy(path)); }, py::arg("path"),
      "Reads a (H, W) or (H, W, C) .npy array through the C++ reader.");
  m.def(
      "write_npy",
      [](const std::filesystem::path& path, const py::array& array) {
        py::object keep;
        writeNpy(path, matFromArray(array, "write_npy", &keep));
      },
      py::arg("path"), py::arg("array"), "Writes a (H, W) or (H, W, C) array atomically through the C++ writer.");

  m.def(
      "write_image",
      [](const std::filesystem::path& path, const py::array& image) {
        py::object keep;
        cv::Mat mat = matFromArray(image, "write_image", &keep);
        if (mat.channels() == 3) cv::cvtColor(mat, mat, cv::COLOR_RGB2BGR);
        writeImageAtomic(path, mat);
      },
      py::arg("path"), py::arg("image"),
      "Writes an image atomically by extension (.png, .jpg, .tiff); (H, W, 3) arrays are RGB.");
  m.def(
      "read_image",
      [](const std::filesystem::path& path) {
        cv::Mat mat = readImage(path);
        if (mat.channels() == 3) cv::cvtColor(mat, mat, cv::COLOR_BGR2RGB);
        return arrayFromMat(mat);
      },
      py::arg("path"), "Reads an image unchanged; 3-channel images come back RGB.");

  // Checks of the numpy bridge for the tests (not public API).
  auto testing = m.def_submodule("_testing", "internal checks of the numpy <-> cv::Mat bridge");
  testing.def(
      "mat_data_address",
      [](const py::array& array) {
        py::object keep;
        return reinterpret_cast<std::uintptr_t>(matFromArray(array, "mat_data_address", &keep).data);
      },
      "Address of the pixels of the cv::Mat made from `array`.");
  testing.def(
      "mat_roundtrip",
      [](const py::array& array) {
        py::object keep;
        return arrayFromMat(matFromArray(array, "mat_roundtrip", &keep).clone());
      },
      "numpy -> cv::Mat -> clone -> numpy.");
  bindConfig<NestedConfigForTests>(testing, "NestedConfig", "A config with a nested CameraConfig.");
}

}  // namespace tango::py_bind
