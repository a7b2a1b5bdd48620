// tango.perception: segments and the perception back-ends (gt, classical, dnn) behind one
// factory per component, chosen by PerceptionConfig.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "config_binding.hpp"
#include "numpy_mat.hpp"
#include "perception/depth_source.hpp"
#include "perception/perception_config.hpp"
#include "perception/segment_matcher.hpp"
#include "perception/segmenter.hpp"
#include "perception/segments.hpp"
#include "perception/traversability.hpp"

namespace tango::py_bind {
namespace {
using namespace tango::perception;

// A back-end plus what its context points to (the category table), kept alive with it.
template <class T>
struct Backend {
  std::unique_ptr<T> impl;
  std::shared_ptr<const InstanceCategories> categories;  // null without one
};

template <class T, class Make>
Backend<T> makeBackend(Make make, const PerceptionConfig& config, const CameraConfig& camera, const py::object& scene) {
  auto categories = categoriesFromPython(scene);
  PerceptionContext context{camera, categories.get(), std::nullopt};
  return Backend<T>{make(config, context), std::move(categories)};
}

}  // namespace

std::shared_ptr<const InstanceCategories> categoriesFromPython(const py::object& obj) {
  if (obj.is_none()) return nullptr;
  std::vector<std::pair<std::uint32_t, std::string>> table;
  if (py::isinstance<py::dict>(obj)) {
    for (const auto& kv : obj.cast<py::dict>()) table.emplace_back(kv.first.cast<std::uint32_t>(), kv.second.cast<std::string>());
  } else {
    require(py::hasattr(obj, "instances"),
            "categories: expected None, a dict {{instance id: category}} or a sim.Scene, got {}",
            std::string(py::str(obj.get_type().attr("__name__"))));
    for (const auto& inst : obj.attr("instances"))
      table.emplace_back(inst.attr("id").cast<std::uint32_t>(), inst.attr("category").cast<std::string>());
  }
  return std::make_shared<const InstanceCategories>(table);
}

const perception::Segmenter& segmenterOf(const py::handle& segmenter) {
  return *segmenter.cast<const Backend<Segmenter>&>().impl;
}
const perception::SegmentMatcher& segmentMatcherOf(const py::handle& matcher) {
  return *matcher.cast<const Backend<SegmentMatcher>&>().impl;
}

void bindPerception(py::module_& parent) {
  py::module_ m = parent.def_submodule("perception", "Segments and perception back-ends: gt, classical, dnn.");

  bindConfig<GtConfig>(m, "GtConfig", "Simulator ground-truth back-ends.");
  bindConfig<GraphSegmenterConfig>(m, "GraphSegmenterConfig", "Felzenszwalb graph segmentation.");
  bindConfig<FeatureMatcherConfig>(m, "FeatureMatcherConfig", "SIFT / ORB keypoint matching.");
  bindConfig<GeometricTraversabilityConfig>(m, "GeometricTraversabilityConfig", "Ground-plane traversability.");
  bindConfig<VladConfig>(m, "VladConfig", "VLAD place recognition over the matcher's local descriptors.");
  bindConfig<ClassicalConfig>(m, "ClassicalConfig", "Weight-free back-ends.");
  bindConfig<FastSamConfig>(m, "FastSamConfig", "FastSAM ONNX segmenter.");
  bindConfig<DepthAnythingConfig>(m, "DepthAnythingConfig", "Depth Anything ONNX metric depth.");
  bindConfig<ClipConfig>(m, "ClipConfig", "CLIP ONNX traversability.");
  bindConfig<SuperPointConfig>(m, "SuperPointConfig", "SuperPoint ONNX keypoints.");
  bindConfig<LightGlueConfig>(m, "LightGlueConfig", "LightGlue ONNX matcher.");
  bindConfig<GlobalDescriptorConfig>(m, "GlobalDescriptorConfig", "ONNX global image descriptor (place recognition).");
  bindConfig<DnnConfig>(m, "DnnConfig", "ONNX foundation-model back-ends (docs/models.md).");
  bindConfig<PerceptionConfig>(m, "PerceptionConfig", "Which back-end serves each perception component.");
  m.def("perception_preset", py::overload_cast<const std::string&>(&perceptionPreset), py::arg("name"),
        ("The preset of that name: " + enumNames(tango::perception::Backend{}).list(", ") + ".").c_str());

  py::class_<Segment>(m, "Segment", "One image segment: a mask cropped to its box.")
      .def_property_readonly(
          "bbox", [](const Segment& s) { return py::make_tuple(s.bbox.x, s.bbox.y, s.bbox.width, s.bbox.height); },
          "(x, y, width, height) pixel box")
      .def_property_readonly("mask", [](const Segment& s) { return arrayOrNone(s.mask); },
                             "(h, w) uint8 mask of the box, nonzero = inside")
      .def_readonly("area", &Segment::area)
      .def_readonly("centroid", &Segment::centroid, "mean pixel (x = col, y = row)")
      .def_readonly("instance_id", &Segment::instance_id)
      .def_readonly("descriptor", &Segment::descriptor)
      .def("contains", &Segment::contains, py::arg("row"), py::arg("col"));

  py::class_<Segments>(m, "Segments", "The segments of one image, area-descending.")
      .def(py::init([](const std::vector<py::array>& masks, const std::vector<std::uint32_t>& instance_ids) {
             require(!masks.empty(), "Segments: no masks given: expected at least one (H, W) mask");
             require(instance_ids.empty() || instance_ids.size() == masks.size(),
                     "Segments: {} instance ids for {} masks: expected one per mask or none", instance_ids.size(),
                     masks.size());
             Segments out;
             for (std::size_t i = 0; i < masks.size(); ++i) {
               py::object keep;
               cv::Mat mask = matFromArray(masks[i], "Segments mask", &keep);
               require(mask.type() == CV_8UC1, "Segments mask {}: expected a bool or uint8 (H, W) array", i);
               if (i == 0) out.width = mask.cols, out.height = mask.rows;
               require(mask.cols == out.width && mask.rows == out.height,
                       "Segments mask {}: {}x{}: expected the first mask's size {}x{}", i, mask.cols, mask.rows,
                       out.width, out.height);
               Segment s = segmentFromMask(mask);
               require(s.area > 0, "Segments mask {} is empty", i);
               if (!instance_ids.empty()) s.instance_id = instance_ids[i];
               out.items.push_back(std::move(s));
             }
             sortByAreaDescending(out);
             return out;
           }),
           py::arg("masks"), py::arg("instance_ids") = std::vector<std::uint32_t>{},
           "From full-image binary masks (bool/uint8, one size); sorted by area, largest first.")
      .def_readonly("width", &Segments::width)
      .def_readonly("height", &Segments::height)
      .def_readonly("items", &Segments::items)
      .def("__len__", &Segments::size)
      .def("__getitem__",
           [](const Segments& s, py::ssize_t i) {
             const auto n = static_cast<py::ssize_t>(s.size());
             if (i < 0) i += n;
             if (i < 0 || i >= n) throw py::index_error(fmt::format("segment {} of {}", i, n));
             return s.items[static_cast<std::size_t>(i)];
           })
      .def("full_mask", [](const Segments& s, std::size_t i) {
             require(i < s.size(), "full_mask: segment {} of {}", i, s.size());
             return arrayFromMat(s.fullMask(i));
           }, py::arg("index"), "(H, W) uint8 mask (0/255) of segment `index`.")
      .def("label_image", [](const Segments& s) { return arrayFromMat(s.labelImage()); },
           "(H, W) int32: index of the smallest segment covering each pixel, -1 where none.")
      .def("validate", &Segments::validate)
      .def("__repr__", [](const Segments& s) { return fmt::format("Segments({}x{}, {} segments)", s.width, s.height, s.size()); });

  py::class_<SegmentMatch>(m, "SegmentMatch", "A correspondence between segments of two images.")
      .def_readonly("source", &SegmentMatch::source)
      .def_readonly("target", &SegmentMatch::target)
      .def_readonly("score", &SegmentMatch::score)
      .def_readonly("votes", &SegmentMatch::votes)
      .def("__repr__", [](const SegmentMatch& s) { return fmt::format("SegmentMatch({} -> {}, votes={})", s.source, s.target, s.votes); });

  py::class_<FrameFeatures, std::shared_ptr<FrameFeatures>>(m, "FrameFeatures", "Opaque per-frame matcher features.");

  const char* context_doc = "config picks the back-end; camera is the camera of the frames; scene (a sim.Scene, or a "
                            "dict {instance id: category}) is needed by gt traversability. Raises tango.Error on an "
                            "unknown back-end or missing model.";
  py::class_<Backend<Segmenter>>(m, "Segmenter", "Image -> segments.")
      .def(py::init([](const PerceptionConfig& c, const CameraConfig& cam, const py::object& scene) {
             return makeBackend<Segmenter>(makeSegmenter, c, cam, scene);
           }),
           py::arg("config"), py::arg("camera") = CameraConfig{}, py::arg("scene") = py::none(), context_doc)
      .def(
          "segment",
          [](const Backend<Segmenter>& b, const Observation& obs) {
            py::gil_scoped_release release;
            return b.impl->segment(obs);
          },
          py::arg("observation"));

  py::class_<Backend<SegmentMatcher>>(m, "SegmentMatcher", "Segment correspondences between two images.")
      .def(py::init([](const PerceptionConfig& c, const CameraConfig& cam, const py::object& scene) {
             return makeBackend<SegmentMatcher>(makeSegmentMatcher, c, cam, scene);
           }),
           py::arg("config"), py::arg("camera") = CameraConfig{}, py::arg("scene") = py::none(), context_doc)
      .def(
          "extract",
          [](const Backend<SegmentMatcher>& b, const Observation& obs, const Segments& segments) {
            return std::const_pointer_cast<FrameFeatures>(b.impl->extract(obs, segments));
          },
          py::arg("observation"), py::arg("segments"))
      .def(
          "match",
          [](const Backend<SegmentMatcher>& b, const FrameFeatures& source, const Segments& source_segments,
             const FrameFeatures& target, const Segments& target_segments, bool match_area) {
            return b.impl->match(source, source_segments, target, target_segments, match_area);
          },
          py::arg("source"), py::arg("source_segments"), py::arg("target"), py::arg("target_segments"),
          py::arg("match_area") = false, "At most one target per source segment.");

  py::class_<Backend<DepthSource>>(m, "DepthSource", "Metric depth: the sensor's or predicted.")
      .def(py::init([](const PerceptionConfig& c, const CameraConfig& cam, const py::object& scene) {
             return makeBackend<DepthSource>(makeDepthSource, c, cam, scene);
           }),
           py::arg("config"), py::arg("camera") = CameraConfig{}, py::arg("scene") = py::none(), context_doc)
      .def(
          "depth", [](const Backend<DepthSource>& b, const Observation& obs) { return arrayFromMat(b.impl->depth(obs)); },
          py::arg("observation"), "(H, W) float32 metres, 0 = unknown.");

  py::class_<Backend<Traversability>>(m, "Traversability", "Per-pixel traversable-ground mask.")
      .def(py::init([](const PerceptionConfig& c, const CameraConfig& cam, const py::object& scene) {
             return makeBackend<Traversability>(makeTraversability, c, cam, scene);
           }),
           py::arg("config"), py::arg("camera") = CameraConfig{}, py::arg("scene") = py::none(), context_doc)
      .def(
          "traversable",
          [](const Backend<Traversability>& b, const Observation& obs, const Segments& segments,
             const py::object& depth) {
            py::object keep;
            const cv::Mat d = depth.is_none() ? obs.depth : matFromArray(asArray(depth, "depth"), "depth", &keep);
            return arrayFromMat(b.impl->traversable(obs, segments, d));
          },
          py::arg("observation"), py::arg("segments") = Segments{}, py::arg("depth") = py::none(),
          "(H, W) uint8, 1 = traversable; depth defaults to the observation's.");
}

}  // namespace tango::py_bind
