#include "eval/perception_check.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <unordered_set>

#include "core/error.hpp"
#include "perception/depth_source.hpp"
#include "perception/segment_matcher.hpp"
#include "perception/segmenter.hpp"
#include "perception/traversability.hpp"
#include "sim/dataset.hpp"
#include "topomap/global_planner.hpp"
#include "topomap/map_builder.hpp"
#include "topomap/topological_goal.hpp"

namespace tango::eval {

namespace {

constexpr double kMinAreaRatio = 0.5;  // docs/reference.md §6.2: the mapper's area-ratio test

template <class F>
auto timed(double& ms, F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  auto r = f();
  ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

void append(std::vector<double>& to, const std::vector<double>& from) { to.insert(to.end(), from.begin(), from.end()); }

// CV_8UC1, 1 where the instance is of a traversable category.
cv::Mat truthTraversable(const cv::Mat& instances, const std::unordered_set<int>& traversable_ids) {
  cv::Mat out(instances.size(), CV_8UC1, cv::Scalar(0));
  for (int r = 0; r < instances.rows; ++r) {
    const int* in = instances.ptr<int>(r);
    std::uint8_t* o = out.ptr<std::uint8_t>(r);
    for (int c = 0; c < instances.cols; ++c) o[c] = traversable_ids.count(in[c]) ? 1 : 0;
  }
  return out;
}

}  // namespace

Pose interpolateTeachPose(const std::vector<Pose>& poses, double t) {
  require(!poses.empty(), "interpolateTeachPose: no poses");
  require(std::isfinite(t) && t >= 0.0 && t <= static_cast<double>(poses.size() - 1),
          "interpolateTeachPose: t = {}: expected in [0, {}]", t, poses.size() - 1);
  const std::size_t k = std::min(static_cast<std::size_t>(t), poses.size() - 1);
  if (k + 1 == poses.size()) return poses[k];
  const double f = t - static_cast<double>(k);
  const Pose& a = poses[k];
  const Pose& b = poses[k + 1];
  // Shortest turn from a to b.
  const double turn = std::remainder(b.yaw_rad - a.yaw_rad, 2.0 * std::numbers::pi);
  return Pose{a.position + f * (b.position - a.position), a.yaw_rad + f * turn};
}

void PerceptionCheckOptions::validate() const {
  require(episodes >= 0, "perception check episodes = {}: expected >= 0 (0 = all)", episodes);
  require(robot_stride >= 1, "perception check robot_stride = {}: expected >= 1", robot_stride);
  require(views_per_pose >= 1, "perception check views_per_pose = {}: expected >= 1", views_per_pose);
  require(localization_tolerance >= 0, "perception check localization_tolerance = {}: expected >= 0",
          localization_tolerance);
}

void AssociationCounts::add(const AssociationCounts& o) {
  predicted += o.predicted;
  correct += o.correct;
  matchable += o.matchable;
  recalled += o.recalled;
}

void IouCounts::add(const IouCounts& o) {
  intersection_px += o.intersection_px;
  union_px += o.union_px;
  images += o.images;
}

void LocalizationCounts::add(const LocalizationCounts& o) {
  steps += o.steps;
  within += o.within;
  lost += o.lost;
  error_sum += o.error_sum;
  abs_error_sum += o.abs_error_sum;
}

void LatencySamples::add(const LatencySamples& o) {
  append(segment_ms, o.segment_ms);
  append(extract_ms, o.extract_ms);
  append(match_ms, o.match_ms);
  append(traversability_ms, o.traversability_ms);
  append(step_ms, o.step_ms);
}

void PerceptionCheck::add(const PerceptionCheck& o) {
  association.add(o.association);
  teach_traversability.add(o.teach_traversability);
  robot_traversability.add(o.robot_traversability);
  localization.add(o.localization);
  latency.add(o.latency);
}

std::vector<std::uint32_t> majorityInstances(const perception::Segments& segments, const cv::Mat& instances) {
  require(instances.type() == CV_32SC1, "instance image: expected CV_32SC1");
  require(instances.cols == segments.width && instances.rows == segments.height,
          "instance image {}x{}: expected the segments' size {}x{}", instances.cols, instances.rows, segments.width,
          segments.height);
  std::vector<std::uint32_t> out;
  out.reserve(segments.size());
  std::map<int, int> counts;  // ordered: ties go to the smallest id (deterministic)
  for (const auto& s : segments.items) {
    counts.clear();
    for (int r = 0; r < s.bbox.height; ++r) {
      const std::uint8_t* m = s.mask.ptr<std::uint8_t>(r);
      const int* in = instances.ptr<int>(s.bbox.y + r) + s.bbox.x;
      for (int c = 0; c < s.bbox.width; ++c)
        if (m[c]) ++counts[in[c]];
    }
    int best = 0, best_count = 0;
    for (const auto& [id, n] : counts)
      if (n > best_count) best = id, best_count = n;
    out.push_back(static_cast<std::uint32_t>(std::max(best, 0)));
  }
  return out;
}

AssociationCounts scoreAssociation(const std::vector<perception::SegmentMatch>& matches,
                                   const perception::Segments& source, const std::vector<std::uint32_t>& source_ids,
                                   const perception::Segments& target, const std::vector<std::uint32_t>& target_ids,
                                   bool match_area) {
  require(source_ids.size() == source.size() && target_ids.size() == target.size(),
          "association: {} / {} instance ids for {} / {} segments", source_ids.size(), target_ids.size(),
          source.size(), target.size());
  std::vector<char> matchable(source.size(), 0);
  AssociationCounts counts;
  for (std::size_t s = 0; s < source.size(); ++s) {
    if (source_ids[s] == 0) continue;
    for (std::size_t t = 0; t < target.size() && !matchable[s]; ++t) {
      if (target_ids[t] != source_ids[s]) continue;
      const double a = source.items[s].area, b = target.items[t].area;
      matchable[s] = !match_area || std::min(a / b, b / a) > kMinAreaRatio;
    }
    counts.matchable += matchable[s];
  }
  for (const auto& m : matches) {
    require(m.source >= 0 && m.source < static_cast<int>(source.size()) && m.target >= 0 &&
                m.target < static_cast<int>(target.size()),
            "association: match ({}, {}) outside {} x {} segments", m.source, m.target, source.size(), target.size());
    ++counts.predicted;
    const bool correct = source_ids[m.source] != 0 && source_ids[m.source] == target_ids[m.target];
    counts.correct += correct;
    counts.recalled += correct && matchable[m.source];
  }
  return counts;
}

IouCounts scoreTraversability(const cv::Mat& predicted, const cv::Mat& truth) {
  require(predicted.type() == CV_8UC1 && truth.type() == CV_8UC1, "traversability masks: expected CV_8UC1");
  require(predicted.size() == truth.size(), "traversability masks {}x{} and {}x{}: expected one size", predicted.cols,
          predicted.rows, truth.cols, truth.rows);
  IouCounts counts;
  counts.images = 1;
  for (int r = 0; r < truth.rows; ++r) {
    const std::uint8_t* p = predicted.ptr<std::uint8_t>(r);
    const std::uint8_t* t = truth.ptr<std::uint8_t>(r);
    for (int c = 0; c < truth.cols; ++c) {
      counts.intersection_px += (p[c] != 0) && (t[c] != 0);
      counts.union_px += (p[c] != 0) || (t[c] != 0);
    }
  }
  return counts;
}

PerceptionCheck checkEpisodePerception(const World& world, const sim::Episode& episode,
                                       const std::vector<Observation>& teach, const EvalConfig& config,
                                       const PerceptionCheckOptions& options) {
  config.validate();
  options.validate();
  require(!teach.empty() && teach.size() == episode.teach_poses.size(),
          "episode '{}': {} teach frames for {} teach poses", episode.id, teach.size(), episode.teach_poses.size());
  for (const auto& f : teach)
    require(!f.instances.empty(), "episode '{}': teach frames need instance ids", episode.id);
  PerceptionCheck check;
  check.name = episode.id;
  const perception::PerceptionConfig& pc = config.perception;
  const perception::PerceptionContext teach_ctx{episode.teach_camera, &world.categories, std::nullopt};
  const perception::PerceptionContext robot_ctx{episode.robot_camera, &world.categories, std::nullopt};
  std::unordered_set<int> traversable_ids;
  for (auto id : world.categories.idsOf(traversableCategories()))
    traversable_ids.insert(static_cast<int>(id));

  // Teach images: segments, features, association of the mapper's pairs, traversability.
  const auto segmenter = perception::makeSegmenter(pc, teach_ctx);
  const auto matcher = perception::makeSegmentMatcher(pc, teach_ctx);
  const auto teach_depth = perception::makeDepthSource(pc, teach_ctx);
  const auto teach_trav = perception::makeTraversability(pc, teach_ctx);
  const int n = static_cast<int>(teach.size());
  std::vector<perception::Segments> segments(n);
  std::vector<std::vector<std::uint32_t>> ids(n);
  std::vector<std::shared_ptr<const perception::FrameFeatures>> features(n);
  for (int i = 0; i < n; ++i) {
    segments[i] = segmenter->segment(teach[i]);
    ids[i] = majorityInstances(segments[i], teach[i].instances);
    features[i] = matcher->extract(teach[i], segments[i]);
    const cv::Mat predicted = teach_trav->traversable(teach[i], segments[i], teach_depth->depth(teach[i]));
    check.teach_traversability.add(scoreTraversability(predicted, truthTraversable(teach[i].instances, traversable_ids)));
  }
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j <= std::min(n - 1, i + config.map.window); ++j) {
      double ms = 0;
      const auto matches = timed(ms, [&] {
        return matcher->match(*features[i], segments[i], *features[j], segments[j], config.map.match_area);
      });
      check.latency.match_ms.push_back(ms);
      check.association.add(scoreAssociation(matches, segments[i], ids[i], segments[j], ids[j], config.map.match_area));
    }
  }

  // The no-gt flow along robot views of the teach poses.
  topomap::MapMetadata meta;
  meta.camera = episode.teach_camera;
  meta.perception = pc;
  meta.source = episode.id;
  const topomap::TopoMap map = topomap::buildMap(teach, *segmenter, *matcher, config.map, meta);
  const int goal_image = n - 1;
  const cv::Mat goal_mask = teach[goal_image].instances == static_cast<int>(episode.goal_instance_id);
  const auto goal_node = topomap::selectGoalNode(map, goal_image, goal_mask);
  std::optional<topomap::TopologicalGoalSource> source;
  if (goal_node)
    source.emplace(map, *matcher, goal_node->node, config.topological,
                   config.start_image == StartImage::kKnown ? std::optional<int>(0) : std::nullopt);
  else
    check.error = "no segment of the last teach image overlaps the goal instance: localisation not measured";
  const auto robot_segmenter = perception::makeSegmenter(pc, robot_ctx);
  const auto robot_depth = perception::makeDepthSource(pc, robot_ctx);
  const auto robot_trav = perception::makeTraversability(pc, robot_ctx);
  Observation obs;
  const double dt = static_cast<double>(options.robot_stride) / options.views_per_pose;
  const int views = static_cast<int>(std::floor((n - 1) / dt + 1e-9)) + 1;
  for (int v = 0; v < views; ++v) {
    const double t = v * dt;
    const int truth = static_cast<int>(std::lround(t));
    world.renderer.render(interpolateTeachPose(episode.teach_poses, t), episode.robot_camera, obs);
    double seg_ms = 0, goal_ms = 0, depth_ms = 0, trav_ms = 0, extract_ms = 0;
    const perception::Segments segs = timed(seg_ms, [&] { return robot_segmenter->segment(obs); });
    if (source) {
      timed(goal_ms, [&] { return source->step(obs, segs); });
      const topomap::LocalizeResult& loc = source->lastLocalization();
      ++check.localization.steps;
      check.localization.within += std::abs(loc.image - truth) <= options.localization_tolerance;
      check.localization.lost += loc.lost();
      check.localization.error_sum += loc.image - truth;
      check.localization.abs_error_sum += std::abs(loc.image - truth);
    }
    timed(extract_ms, [&] { return matcher->extract(obs, segs); });
    const cv::Mat depth = timed(depth_ms, [&] { return robot_depth->depth(obs); });
    const cv::Mat predicted = timed(trav_ms, [&] { return robot_trav->traversable(obs, segs, depth); });
    check.robot_traversability.add(scoreTraversability(predicted, truthTraversable(obs.instances, traversable_ids)));
    check.latency.segment_ms.push_back(seg_ms);
    check.latency.extract_ms.push_back(extract_ms);
    check.latency.traversability_ms.push_back(trav_ms);
    if (source) check.latency.step_ms.push_back(seg_ms + goal_ms + depth_ms + trav_ms);
  }
  return check;
}

PerceptionCheckReport checkPerception(const std::filesystem::path& dataset_dir, const EvalConfig& config,
                                      const PerceptionCheckOptions& options, const std::function<void()>& progress) {
  config.validate();
  options.validate();
  const sim::DatasetIndex index = sim::loadDatasetIndex(dataset_dir);
  require(!index.episodes.empty(), "dataset '{}' lists no episodes", dataset_dir.string());
  PerceptionCheckReport report;
  report.perception = enumName(config.perception_preset);
  report.matcher_feature = config.perception.matcher == perception::Backend::kClassical
                               ? enumName(config.perception.classical.matcher.feature)
                               : "";
  report.total.name = "all";
  const std::size_t count = options.episodes > 0 ? std::min<std::size_t>(options.episodes, index.episodes.size())
                                                 : index.episodes.size();
  std::shared_ptr<const World> world;
  std::string world_scene;
  const std::filesystem::path scenes_root = sim::datasetScenesRoot(dataset_dir, index, config.scenes_root);
  for (std::size_t e = 0; e < count; ++e) {
    const std::filesystem::path dir = dataset_dir / index.episodes[e];
    const sim::Episode episode = sim::loadDatasetEpisode(dataset_dir, index.episodes[e], scenes_root);
    if (!world || world_scene != episode.scene.describe()) {
      world = loadWorld(episode, config.render);
      world_scene = episode.scene.describe();
    }
    const std::vector<Observation> teach = sim::loadTeachImages(dir, episode);
    report.episodes.push_back(checkEpisodePerception(*world, episode, teach, config, options));
    report.total.add(report.episodes.back());
    if (progress) progress();
  }
  return report;
}

double medianOf(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  if (values.size() % 2 == 1) return *mid;
  return 0.5 * (*mid + *std::max_element(values.begin(), mid));
}

}  // namespace tango::eval
