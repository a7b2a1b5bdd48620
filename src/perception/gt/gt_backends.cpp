// Ground-truth back-ends: everything is read off the simulator's instance-id image.
#include "perception/gt/gt_backends.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

#include "core/error.hpp"

namespace tango::perception {

void GtConfig::validate(const ConfigKey& key) const {
  require(std::isfinite(min_area_fraction) && min_area_fraction >= 0.0 && min_area_fraction < 1.0,
          "{} = {}: expected a fraction in [0, 1)", key("min_area_fraction"), min_area_fraction);
}

namespace {

// Bounding box, pixel count and coordinate sums of one instance, gathered in one pass.
struct InstanceStats {
  int min_c = 1 << 30, min_r = 1 << 30, max_c = -1, max_r = -1;
  int area = 0;
  double sum_c = 0, sum_r = 0;
};

class GtSegmenter : public Segmenter {
 public:
  explicit GtSegmenter(const GtConfig& config) : config_(config) { config_.validate(); }

  Segments segment(const Observation& obs) const override {
    validateObservation(obs, "gt segmenter");
    require(!obs.instances.empty(), "gt segmenter: observation has no instance ids (simulator frames only)");
    const cv::Mat& ids = obs.instances;
    std::unordered_map<std::int32_t, InstanceStats> stats;
    for (int r = 0; r < ids.rows; ++r) {
      const auto* row = ids.ptr<std::int32_t>(r);
      for (int c = 0; c < ids.cols; ++c) {
        const std::int32_t id = row[c];
        if (id <= 0) continue;  // 0 = no instance; negative ids are not instances either
        InstanceStats& s = stats[id];
        s.min_c = std::min(s.min_c, c), s.max_c = std::max(s.max_c, c);
        s.min_r = std::min(s.min_r, r), s.max_r = std::max(s.max_r, r);
        ++s.area;
        s.sum_c += c, s.sum_r += r;
      }
    }
    // docs/reference.md §10.1: instances of <= ceil(fraction·H·W) pixels are too small to be segments.
    const int min_area = static_cast<int>(std::ceil(config_.min_area_fraction * ids.rows * ids.cols));
    std::vector<std::int32_t> kept;
    for (const auto& [id, s] : stats)
      if (s.area > min_area) kept.push_back(id);
    // Area-descending, ties by id, so the order never depends on hash-map iteration.
    std::sort(kept.begin(), kept.end(), [&](std::int32_t a, std::int32_t b) {
      const int aa = stats.at(a).area, ab = stats.at(b).area;
      return aa != ab ? aa > ab : a < b;
    });
    Segments out;
    out.width = ids.cols;
    out.height = ids.rows;
    out.items.reserve(kept.size());
    for (std::int32_t id : kept) {
      const InstanceStats& s = stats.at(id);
      Segment seg;
      seg.bbox = cv::Rect(s.min_c, s.min_r, s.max_c - s.min_c + 1, s.max_r - s.min_r + 1);
      seg.mask = (ids(seg.bbox) == id);
      seg.area = s.area;
      seg.centroid = Vec2f(static_cast<float>(s.sum_c / s.area), static_cast<float>(s.sum_r / s.area));
      seg.instance_id = static_cast<std::uint32_t>(id);
      out.items.push_back(std::move(seg));
    }
    return out;
  }

 private:
  GtConfig config_;
};

// The features of a frame are the instance ids of its segments.
class GtFeatures : public FrameFeatures {
 public:
  std::vector<std::uint32_t> ids;
};

class GtSegmentMatcher : public SegmentMatcher {
 public:
  std::shared_ptr<const FrameFeatures> extract(const Observation& /*obs*/, const Segments& segments) const override {
    auto f = std::make_shared<GtFeatures>();
    f->ids.reserve(segments.size());
    for (const auto& s : segments.items) f->ids.push_back(s.instance_id);
    return f;
  }

  std::vector<SegmentMatch> match(const FrameFeatures& source, const Segments& source_segments,
                                  const FrameFeatures& target, const Segments& target_segments,
                                  bool match_area) const override {
    const auto* src = dynamic_cast<const GtFeatures*>(&source);
    const auto* tgt = dynamic_cast<const GtFeatures*>(&target);
    require(src != nullptr && tgt != nullptr, "gt matcher: features were not extracted by the gt matcher");
    require(src->ids.size() == source_segments.size() && tgt->ids.size() == target_segments.size(),
            "gt matcher: features describe {} / {} segments, given {} / {}", src->ids.size(), tgt->ids.size(),
            source_segments.size(), target_segments.size());
    std::vector<SegmentMatch> out;
    for (std::size_t i = 0; i < src->ids.size(); ++i) {
      if (src->ids[i] == 0) continue;  // not an instance: no identity to match
      int best = -1;
      double best_score = -1.0;
      for (std::size_t j = 0; j < tgt->ids.size(); ++j) {
        if (tgt->ids[j] != src->ids[i]) continue;
        double score = 1.0;  // one "vote": same instance
        if (match_area) {
          const double ai = source_segments.items[i].area, aj = target_segments.items[j].area;
          score = std::min(ai / aj, aj / ai);
        }
        if (score > best_score) best_score = score, best = static_cast<int>(j);
      }
      if (best < 0) continue;
      if (match_area && !(best_score > 0.5)) continue;  // docs/reference.md §6.2 step 7
      out.push_back({static_cast<int>(i), best, best_score, 1});
    }
    return out;
  }
};

class GtTraversability : public Traversability {
 public:
  explicit GtTraversability(const InstanceCategories& categories) {
    for (auto id : categories.idsOf(traversableCategories())) ids_.insert(static_cast<int>(id));
  }

  cv::Mat traversable(const Observation& obs, const Segments& /*segments*/, const cv::Mat& /*depth*/) const override {
    validateObservation(obs, "gt traversability");
    require(!obs.instances.empty(), "gt traversability: observation has no instance ids (simulator frames only)");
    cv::Mat out(obs.instances.size(), CV_8UC1, cv::Scalar(0));
    for (int r = 0; r < out.rows; ++r) {
      const auto* in = obs.instances.ptr<std::int32_t>(r);
      auto* o = out.ptr<std::uint8_t>(r);
      int run_id = 0;
      std::uint8_t run_value = 0;
      for (int c = 0; c < out.cols; ++c) {
        if (c == 0 || in[c] != run_id) run_id = in[c], run_value = ids_.count(run_id) ? 1 : 0;  // once per run
        o[c] = run_value;
      }
    }
    return out;
  }

 private:
  std::unordered_set<int> ids_;
};

class SensorDepth : public DepthSource {
 public:
  cv::Mat depth(const Observation& obs) const override {
    validateObservation(obs, "sensor depth");
    require(!obs.depth.empty(), "sensor depth: observation has no depth image (use perception.depth = dnn)");
    return obs.depth;
  }
};

}  // namespace

std::unique_ptr<Segmenter> makeGtSegmenter(const GtConfig& config, const PerceptionContext& /*context*/) {
  return std::make_unique<GtSegmenter>(config);
}

std::unique_ptr<SegmentMatcher> makeGtSegmentMatcher() { return std::make_unique<GtSegmentMatcher>(); }

std::unique_ptr<Traversability> makeGtTraversability(const PerceptionContext& context) {
  require(context.categories != nullptr,
          "gt traversability needs the instance id -> category table (simulator frames only)");
  return std::make_unique<GtTraversability>(*context.categories);
}

std::unique_ptr<DepthSource> makeSensorDepth() { return std::make_unique<SensorDepth>(); }

}  // namespace tango::perception
