// tango.sim: the scene model and mesh / HM3D import.
#include <pybind11/eigen.h>
#include <pybind11/stl/filesystem.h>

#include <cstring>

#include "bindings.hpp"
#include "config_binding.hpp"
#include "numpy_mat.hpp"
#include "sim/hm3d_semantic.hpp"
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
  m.def("import_hm3d_semantic", &sim::importHm3dSemantic, py::arg("semantic_mesh"), py::arg("semantic_txt"),
        py::arg("options") = sim::MeshImportOptions{}, py::call_guard<py::gil_scoped_release>(),
        "Scene of an HM3D semantic mesh (vertex colours) and its .semantic.txt table; instance ids = table ids.");
}

}  // namespace tango::py_bind
