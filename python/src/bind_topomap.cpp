// tango.topomap: the object-level topological map (build, save/load), global planning,
// localisation and the goal masks the controllers consume.
#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.hpp"
#include "config_binding.hpp"
#include "numpy_mat.hpp"
#include "perception/segment_matcher.hpp"
#include "perception/segmenter.hpp"
#include "topomap/global_planner.hpp"
#include "topomap/goal_mask.hpp"
#include "topomap/gt_metric.hpp"
#include "topomap/image_folder.hpp"
#include "topomap/gt_topological.hpp"
#include "topomap/localizer.hpp"
#include "topomap/map_builder.hpp"
#include "topomap/map_io.hpp"
#include "topomap/sequence_bridges.hpp"
#include "topomap/teach_run.hpp"
#include "topomap/topological_goal.hpp"

namespace tango::py_bind {
namespace {
using namespace tango::topomap;

// A Localizer / TopologicalGoalSource plus the map and matcher it references.
template <class T>
struct Holder {
  py::object map, matcher;
  std::optional<T> impl;
};

}  // namespace

void bindTopomap(py::module_& parent) {
  py::module_ m = parent.def_submodule("topomap", "Object-level topological map, planning, localisation, goal masks.");

  bindConfig<MapBuildConfig>(m, "MapBuildConfig", "Map building from a teach run (docs/reference.md §7).");
  bindConfig<PlannerConfig>(m, "PlannerConfig", "Goal target set (docs/reference.md §9.2).");
  bindConfig<LocalizerConfig>(m, "LocalizerConfig", "Localisation window and history (docs/reference.md §8).");
  bindConfig<TopologicalGoalConfig>(m, "TopologicalGoalConfig", "Localiser + planner of the no-gt goal source.");
  bindConfig<GtMetricConfig>(m, "GtMetricConfig", "gt-metric goal masks (docs/reference.md §10.1).");
  m.attr("UNKNOWN_COST") = kUnknownCost;
  m.attr("UNMATCHED_COST") = kUnmatchedCost;
  m.attr("UNREACHABLE") = kUnreachable;

  py::class_<MapMetadata>(m, "MapMetadata", "What a map was built with.")
      .def(py::init<>())
      .def_readwrite("camera", &MapMetadata::camera)
      .def_readwrite("perception", &MapMetadata::perception)
      .def_readwrite("window", &MapMetadata::window)
      .def_readwrite("goal_instance_id", &MapMetadata::goal_instance_id)
      .def_readwrite("goal_node", &MapMetadata::goal_node)
      .def_readwrite("source", &MapMetadata::source);

  py::class_<MapNode>(m, "MapNode", "One graph node: a segment of a teach image.")
      .def_readonly("image", &MapNode::image)
      .def_readonly("segment", &MapNode::segment)
      .def_readonly("area", &MapNode::area)
      .def_readonly("centroid", &MapNode::centroid)
      .def_property_readonly("bbox", [](const MapNode& n) { return py::make_tuple(n.bbox.x, n.bbox.y, n.bbox.width, n.bbox.height); })
      .def_readonly("instance_id", &MapNode::instance_id);
  py::enum_<EdgeKind>(m, "EdgeKind")
      .value("INTRA", EdgeKind::kIntra)
      .value("INTER", EdgeKind::kInter)
      .value("SEQUENCE", EdgeKind::kSequence);
  py::class_<MapEdge>(m, "MapEdge",
                      "Undirected edge: intra-image (weight 1), inter-image (weight 0) or a sequence edge "
                      "across a gap of the teach run (weight 1).")
      .def_readonly("a", &MapEdge::a)
      .def_readonly("b", &MapEdge::b)
      .def_readonly("kind", &MapEdge::kind);

  py::class_<ObjectGraph>(m, "ObjectGraph", "Nodes = segments of every teach image; CSR adjacency.")
      .def_property_readonly("image_count", &ObjectGraph::imageCount)
      .def_property_readonly("node_count", &ObjectGraph::nodeCount)
      .def_property_readonly("nodes", &ObjectGraph::nodes)
      .def_property_readonly("edges", &ObjectGraph::edges)
      .def("node", [](const ObjectGraph& g, int id) {
             require(id >= 0 && id < g.nodeCount(), "node {}: expected 0..{}", id, g.nodeCount() - 1);
             return g.node(id);
           }, py::arg("id"))
      .def("neighbours", [](const ObjectGraph& g, int id) {
             require(id >= 0 && id < g.nodeCount(), "node {}: expected 0..{}", id, g.nodeCount() - 1);
             std::vector<std::pair<int, int>> out;
             for (const auto& nb : g.neighbours(id)) out.emplace_back(nb.node, nb.weight);
             return out;
           }, py::arg("node"), "(node, weight) pairs")
      .def("nodes_of_image", [](const ObjectGraph& g, int image) {
             require(image >= 0 && image < g.imageCount(), "image {}: expected 0..{}", image, g.imageCount() - 1);
             return py::make_tuple(g.firstNode(image), g.firstNode(image) + g.nodeCountOf(image));
           }, py::arg("image"), "[first, end) node ids of a teach image")
      .def("node_of", &ObjectGraph::nodeOf, py::arg("image"), py::arg("segment"), "-1 if out of range");
  m.def("graph_distances", [](const ObjectGraph& g, const std::vector<int>& targets) { return graphDistances(g, targets); },
        py::arg("graph"), py::arg("targets"), "Path length of every node to the nearest target (0-1 BFS).");

  py::class_<TopoMap>(m, "TopoMap", "A built map: teach images, their segments and the object graph.")
      .def_readonly("meta", &TopoMap::meta)
      .def_property_readonly("images", [](const TopoMap& t) {
             py::list out;
             for (const auto& img : t.images) out.append(arrayFromMat(img));
             return out;
           }, "teach RGB images (may be empty)")
      .def_readonly("segments", &TopoMap::segments)
      .def_readonly("graph", &TopoMap::graph)
      .def_property_readonly("image_count", &TopoMap::imageCount)
      .def("memory_bytes", &TopoMap::memoryBytes)
      .def("validate", &TopoMap::validate)
      .def("save", [](const TopoMap& t, const std::filesystem::path& dir) { saveMap(t, dir); }, py::arg("dir"),
           "Writes the map folder atomically.")
      .def_static("load", &loadMap, py::arg("dir"), "Reads and checks a map folder; tango.Error on damage.");
  m.def("save_map", &saveMap, py::arg("map"), py::arg("dir"));
  m.def("load_map", &loadMap, py::arg("dir"));

  m.def(
      "build_map",
      [](const std::vector<Observation>& teach, const py::object& segmenter, const py::object& matcher,
         const MapBuildConfig& config, const MapMetadata& meta) {
        const auto& seg = segmenterOf(segmenter);
        const auto& match = segmentMatcherOf(matcher);
        py::gil_scoped_release release;
        return buildMap(teach, seg, match, config, meta);
      },
      py::arg("teach"), py::arg("segmenter"), py::arg("matcher"), py::arg("config") = MapBuildConfig{},
      py::arg("meta") = MapMetadata{}, "Map of teach observations with perception back-ends (docs/reference.md §7).");
  m.def(
      "build_map_from_segments",
      [](const std::vector<py::array>& images, const std::vector<perception::Segments>& segments,
         const std::map<std::pair<int, int>, std::vector<std::pair<int, int>>>& correspondences,
         const MapMetadata& meta, bool bridge_gaps) {
        require(!segments.empty(), "build_map_from_segments: no segments: expected one Segments per teach image");
        require(images.empty() || images.size() == segments.size(),
                "build_map_from_segments: {} images for {} segment sets: expected as many or none", images.size(),
                segments.size());
        TopoMap map;
        map.meta = meta;
        for (const auto& img : images) {
          py::object keep;
          map.images.push_back(matFromArray(img, "image", &keep).clone());
        }
        map.segments = segments;
        const int n = static_cast<int>(segments.size());
        const std::vector<int> first = firstNodeIds(segments);  // node (image i, segment s) = first[i] + s
        std::vector<MapEdge> edges;
        for (int i = 0; i < n; ++i)
          for (const MapEdge& e : intraImageEdges(segments[i], first[i])) edges.push_back(e);
        for (const auto& [pair, matches] : correspondences) {
          const auto [i, j] = pair;
          require(i >= 0 && i < n && j >= 0 && j < n && i != j,
                  "correspondences ({}, {}): expected two different images in 0..{}", i, j, n - 1);
          for (const auto& [src, dst] : matches) {
            require(src >= 0 && src < first[i + 1] - first[i] && dst >= 0 && dst < first[j + 1] - first[j],
                    "correspondence ({}, {}) of images ({}, {}): segment out of range", src, dst, i, j);
            edges.push_back({first[i] + src, first[j] + dst, EdgeKind::kInter});
          }
        }
        if (bridge_gaps)
          for (const MapEdge& e : sequenceBridges(segments, edges)) edges.push_back(e);
        map.graph = ObjectGraph(n, nodesFromSegments(segments), std::move(edges));
        map.validate();
        return map;
      },
      py::arg("images"), py::arg("segments"), py::arg("correspondences"), py::arg("meta") = MapMetadata{},
      py::arg("bridge_gaps") = true,
      "Map from your own segments: one Segments per teach image, Delaunay intra-image edges, inter-image "
      "edges from correspondences {(image_i, image_j): [(segment_in_i, segment_in_j), ...]} and, with "
      "bridge_gaps, sequence edges joining consecutive images that nothing else joins (by mask overlap).");

  py::class_<TeachRun>(m, "TeachRun", "A teach run read from an episode folder.")
      .def_readonly("frames", &TeachRun::frames)
      .def_readonly("camera", &TeachRun::camera)
      .def_readonly("goal_instance_id", &TeachRun::goal_instance_id)
      .def_readonly("source", &TeachRun::source);
  m.def("load_teach_run", &loadTeachRun, py::arg("dir"),
        "Plain teach folder (images/, depth/, instances/, episode.json); simulator builds also read benchmark "
        "episode folders.");
  m.def(
      "load_image_folder",
      [](const std::filesystem::path& images, const std::filesystem::path& depth, std::optional<double> hfov_deg,
         std::optional<double> fx, std::optional<double> fy, std::optional<double> cx, std::optional<double> cy) {
        return loadImageFolder(images, depth, ImageFolderCamera{hfov_deg, fx, fy, cx, cy});
      },
      py::arg("images"), py::arg("depth") = std::filesystem::path(), py::arg("hfov_deg") = py::none(),
      py::arg("fx") = py::none(), py::arg("fy") = py::none(), py::arg("cx") = py::none(), py::arg("cy") = py::none(),
      "A teach run from one's own PNG / JPG frames (natural order, no gaps) and optional depth files.");
  m.def("build_map_for_teach_run", &buildMapForTeachRun, py::arg("run"), py::arg("perception"),
        py::arg("config") = MapBuildConfig{}, py::arg("progress") = BuildProgress{},
        py::call_guard<py::gil_scoped_release>(), "Map of a teach run, goal node stored when the run names one.");

  py::class_<GoalNode>(m, "GoalNode").def_readonly("node", &GoalNode::node).def_readonly("iou", &GoalNode::iou);
  m.def(
      "select_goal_node",
      [](const TopoMap& map, int goal_image, const py::array& goal_mask) {
        py::object keep;
        return selectGoalNode(map, goal_image, matFromArray(goal_mask, "goal_mask", &keep));
      },
      py::arg("map"), py::arg("goal_image"), py::arg("goal_mask"),
      "Node of goal_image with the largest IoU with the (H, W) bool/uint8 goal mask, or None.");
  m.def("last_node_of_instance", &lastNodeOfInstance, py::arg("graph"), py::arg("instance_id"));
  m.def("goal_targets", &goalTargets, py::arg("graph"), py::arg("goal_node"), py::arg("use_goal_nbrs") = true);

  py::class_<GlobalPlanner>(m, "GlobalPlanner", "Path lengths of every node to the target set, computed once.")
      .def(py::init<const ObjectGraph&, std::vector<int>>(), py::arg("graph"), py::arg("targets"))
      .def("distance", [](const GlobalPlanner& p, int node) {
             require(node >= 0 && node < p.nodeCount(), "node {}: expected 0..{}", node, p.nodeCount() - 1);
             return p.distance(node);
           }, py::arg("node"))
      .def_property_readonly("distances", [](const GlobalPlanner& p) {
             return py::array_t<int>(static_cast<py::ssize_t>(p.distances().size()), p.distances().data());
           }, "(nodes,) int32 path lengths, UNREACHABLE where none")
      .def_property_readonly("targets", &GlobalPlanner::targets);

  py::class_<SegmentCost>(m, "SegmentCost", "A costed region of the view (query segment or visible instance).")
      .def_readonly("segment", &SegmentCost::segment)
      .def_readonly("instance_id", &SegmentCost::instance_id)
      .def_readonly("cost", &SegmentCost::cost)
      .def_readonly("centroid", &SegmentCost::centroid);
  py::class_<GoalMask>(m, "GoalMask", "Per-pixel path lengths of the view plus per-segment costs.")
      .def_property_readonly("costs", [](const GoalMask& g) { return arrayOrNone(g.costs); }, "(H, W) float32")
      .def_readonly("segments", &GoalMask::segments)
      .def_readonly("pairs", &GoalMask::pairs)
      .def_readonly("lost", &GoalMask::lost)
      .def("segment_array", [](const GoalMask& g, bool pairs) {
             const auto& v = pairs ? g.pairs : g.segments;
             py::array_t<double> out({static_cast<py::ssize_t>(v.size()), py::ssize_t{3}});
             auto a = out.mutable_unchecked<2>();
             for (std::size_t i = 0; i < v.size(); ++i) {
               a(i, 0) = v[i].cost;
               a(i, 1) = v[i].centroid.x();
               a(i, 2) = v[i].centroid.y();
             }
             return out;
           }, py::arg("pairs") = true, "(N, 3) (cost, x, y) rows for the controllers' `segments` argument.");
  m.def("cost_of_distance", &costOfDistance, py::arg("distance"));

  py::enum_<LocalizeStatus>(m, "LocalizeStatus")
      .value("LOCALIZED", LocalizeStatus::kLocalized)
      .value("RELOCALIZED", LocalizeStatus::kRelocalized)
      .value("TRACKED", LocalizeStatus::kTracked)
      .value("LOST", LocalizeStatus::kLost)
      .value("NO_SEGMENTS", LocalizeStatus::kNoSegments);
  py::class_<NodeMatch>(m, "NodeMatch")
      .def_readonly("query_segment", &NodeMatch::query_segment)
      .def_readonly("node", &NodeMatch::node)
      .def_readonly("votes", &NodeMatch::votes);
  py::class_<LocalizeResult>(m, "LocalizeResult")
      .def_readonly("status", &LocalizeResult::status)
      .def_readonly("image", &LocalizeResult::image)
      .def_readonly("confidence", &LocalizeResult::confidence, "filter belief within 2 images of image, 0..1")
      .def_readonly("matches", &LocalizeResult::matches)
      .def_property_readonly("window", [](const LocalizeResult& r) { return py::make_tuple(r.window_begin, r.window_end); })
      .def_property_readonly("lost", &LocalizeResult::lost);

  using LocalizerHolder = Holder<Localizer>;
  py::class_<LocalizerHolder>(m, "Localizer", "Localisation of a view against the map (docs/reference.md §8).")
      .def(py::init([](py::object map, py::object matcher, int goal_image, const LocalizerConfig& config,
                       std::optional<int> start_image) {
             auto h = std::make_unique<LocalizerHolder>();
             h->map = map;
             h->matcher = matcher;
             const TopoMap& tm = map.cast<const TopoMap&>();
             const auto& mt = segmentMatcherOf(matcher);
             require(goal_image >= 0 && goal_image < tm.imageCount(), "goal_image {}: expected 0..{}", goal_image,
                     tm.imageCount() - 1);
             MapLocalizationData prepared = prepareLocalization(tm, mt);
             h->impl.emplace(tm, mt, std::move(prepared.features), goal_image, config, start_image,
                             std::move(prepared.places));
             return h;
           }),
           py::arg("map"), py::arg("matcher"), py::arg("goal_image"), py::arg("config") = LocalizerConfig{},
           py::arg("start_image") = py::none())
      .def("localize", [](LocalizerHolder& h, const Observation& obs, const perception::Segments& segments) {
             return h.impl->localize(obs, segments);
           }, py::arg("observation"), py::arg("segments"))
      .def_property_readonly("estimate", [](const LocalizerHolder& h) { return h.impl->estimate(); });

  using SourceHolder = Holder<TopologicalGoalSource>;
  py::class_<SourceHolder>(m, "TopologicalGoalSource", "Per-step goal masks of the no-gt flow (docs/reference.md §10.3).")
      .def(py::init([](py::object map, py::object matcher, int goal_node, const TopologicalGoalConfig& config,
                       std::optional<int> start_image) {
             auto h = std::make_unique<SourceHolder>();
             h->map = map;
             h->matcher = matcher;
             const TopoMap& tm = map.cast<const TopoMap&>();
             require(goal_node >= 0 && goal_node < tm.graph.nodeCount(), "goal_node {}: expected 0..{}", goal_node,
                     tm.graph.nodeCount() - 1);
             h->impl.emplace(tm, segmentMatcherOf(matcher), goal_node, config, start_image);
             return h;
           }),
           py::arg("map"), py::arg("matcher"), py::arg("goal_node"), py::arg("config") = TopologicalGoalConfig{},
           py::arg("start_image") = py::none())
      .def("step", [](SourceHolder& h, const Observation& obs, const perception::Segments& segments) {
             return h.impl->step(obs, segments);
           }, py::arg("observation"), py::arg("segments"), "Localise, look up path lengths, paint the goal mask.")
      .def_property_readonly("last_localization", [](const SourceHolder& h) { return h.impl->lastLocalization(); })
      .def_property_readonly("planner", [](const SourceHolder& h) { return h.impl->planner(); });

  py::class_<GtTopologicalGoal>(m, "GtTopologicalGoal", "gt-topological goal source (docs/reference.md §10.2).")
      .def(py::init<const ObjectGraph&, std::uint32_t, const std::vector<std::uint32_t>&>(), py::arg("graph"),
           py::arg("goal_instance_id"), py::arg("bad_goal_ids") = std::vector<std::uint32_t>{})
      .def("instance_cost", &GtTopologicalGoal::instanceCost, py::arg("id"))
      .def("goal_mask", [](const GtTopologicalGoal& g, const py::array& instances) {
             py::object keep;
             return g.goalMask(matFromArray(instances, "instances", &keep));
           }, py::arg("instances"))
      .def_property_readonly("goal_node", &GtTopologicalGoal::goalNode);
}

}  // namespace tango::py_bind
