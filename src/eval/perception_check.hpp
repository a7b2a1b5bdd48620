#pragma once
// Measures a perception back-end set (EvalConfig::perception, e.g. the "classical"
// preset) against the simulator's ground truth on a dataset's teach runs:
//   association   segment matches of teach image pairs (i, i+1..i+map.window, with
//                 map.match_area, as the mapper makes them) scored by the majority
//                 simulator instance of each predicted segment's pixels;
//   traversability IoU of the predicted traversable mask with the pixels of instances
//                 of sim::traversableCategories(), on teach images and on robot-camera
//                 views rendered at the teach poses (episode.robot_camera);
//   localisation  the no-gt flow (map built with the back-ends, TopologicalGoalSource)
//                 driven along robot views interpolated between the teach poses: estimate
//                 within ±tolerance images of the nearest teach pose, and lost steps; the
//                 localiser is given the start (image 0) unless config.start_image = unknown;
//   latency       per component, milliseconds per call, at the episode's image sizes.
// Latencies are wall-clock times of single calls on the calling thread; run with one
// OpenCV thread (cv::setNumThreads(1)) for one-core numbers.
#include <filesystem>
#include <functional>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "core/observation.hpp"
#include "eval/eval_config.hpp"
#include "eval/metrics.hpp"
#include "eval/world.hpp"
#include "perception/segments.hpp"
#include "sim/episode.hpp"

namespace tango::eval {

struct PerceptionCheckOptions {
  int episodes = 0;              // first N episodes of the dataset (0 = all)
  int robot_stride = 1;          // robot views every n-th teach pose (with views_per_pose in between)
  int views_per_pose = 4;        // robot views per teach pose, interpolated along the teach path: the
                                 // robot moves 0.05 m a step, teach poses are 0.2-0.25 m apart, and the
                                 // localiser's history vote (docs/reference.md §8) assumes several steps per image
  int localization_tolerance = kLocalizationToleranceImages;  // an estimate this near the truth is correct
  void validate() const;         // tango::Error naming the field
};

struct AssociationCounts {
  long predicted = 0;  // segment matches the matcher returned
  long correct = 0;    // ... whose two segments have the same non-zero majority instance
  long matchable = 0;  // source segments whose majority instance is the majority of a target segment
                       // (passing the area-ratio test when match_area, docs/reference.md §6.2)
  long recalled = 0;   // matchable source segments matched correctly
  double precision() const { return predicted > 0 ? static_cast<double>(correct) / predicted : 0.0; }
  double recall() const { return matchable > 0 ? static_cast<double>(recalled) / matchable : 0.0; }
  void add(const AssociationCounts& o);
};

struct IouCounts {
  long intersection_px = 0;  // predicted and true traversable
  long union_px = 0;         // predicted or true traversable
  int images = 0;
  // Pooled over all pixels; 1 when neither mask has a pixel.
  double iou() const { return union_px > 0 ? static_cast<double>(intersection_px) / union_px : 1.0; }
  void add(const IouCounts& o);
};

struct LocalizationCounts {
  int steps = 0;
  int within = 0;  // estimate within ±tolerance images of the pose index
  int lost = 0;    // LocalizeResult::lost()
  long error_sum = 0;      // sum of (estimate - truth), images
  long abs_error_sum = 0;  // sum of |estimate - truth|, images
  double accuracy() const { return steps > 0 ? static_cast<double>(within) / steps : 0.0; }
  double lostFraction() const { return steps > 0 ? static_cast<double>(lost) / steps : 0.0; }
  double meanError() const { return steps > 0 ? static_cast<double>(error_sum) / steps : 0.0; }  // < 0: lags
  double meanAbsError() const { return steps > 0 ? static_cast<double>(abs_error_sum) / steps : 0.0; }
  void add(const LocalizationCounts& o);
};

// Milliseconds per call.
struct LatencySamples {
  std::vector<double> segment_ms;         // segmenter, robot view
  std::vector<double> extract_ms;         // matcher features, robot view
  std::vector<double> match_ms;           // one segment match of two teach images
  std::vector<double> traversability_ms;  // traversable mask, robot view
  std::vector<double> step_ms;            // no-gt step: segment + localise + goal mask + traversability
  void add(const LatencySamples& o);
};

struct PerceptionCheck {
  std::string name;  // episode id, or "all"
  AssociationCounts association;
  IouCounts teach_traversability, robot_traversability;
  LocalizationCounts localization;
  LatencySamples latency;
  std::string error;  // set when the no-gt map had no goal node (localisation then not measured)
  void add(const PerceptionCheck& o);
};

// The pose at fractional teach index t in [0, poses.size() - 1]: position linear, yaw
// along the shorter turn between poses floor(t) and floor(t) + 1. tango::Error outside.
Pose interpolateTeachPose(const std::vector<Pose>& poses, double t);

// Majority instance id of each segment's pixels in `instances` (CV_32SC1, the segments'
// image size); 0 where the majority sees no instance. tango::Error on a size mismatch.
std::vector<std::uint32_t> majorityInstances(const perception::Segments& segments, const cv::Mat& instances);

// Scores `matches` of source → target segments given their majority instances (above).
// `match_area` adds the docs/reference.md §6.2 area-ratio test (> 0.5) to what counts as matchable.
AssociationCounts scoreAssociation(const std::vector<perception::SegmentMatch>& matches,
                                   const perception::Segments& source, const std::vector<std::uint32_t>& source_ids,
                                   const perception::Segments& target, const std::vector<std::uint32_t>& target_ids,
                                   bool match_area);

// IoU counts of a predicted CV_8UC1 mask (nonzero = traversable) against `truth` (same).
IouCounts scoreTraversability(const cv::Mat& predicted, const cv::Mat& truth);

// One episode (teach = its teach frames, with instance ids). tango::Error on bad input.
PerceptionCheck checkEpisodePerception(const World& world, const sim::Episode& episode,
                                       const std::vector<Observation>& teach, const EvalConfig& config,
                                       const PerceptionCheckOptions& options);

struct PerceptionCheckReport {
  std::string perception;  // preset name (config.perception_preset)
  std::string matcher_feature;
  std::vector<PerceptionCheck> episodes;
  PerceptionCheck total;  // sums and concatenated latencies
};

// Every (or the first options.episodes) episode of a dataset; `progress` is called after each.
PerceptionCheckReport checkPerception(const std::filesystem::path& dataset_dir, const EvalConfig& config,
                                      const PerceptionCheckOptions& options,
                                      const std::function<void()>& progress = {});

// Median of `values` (0 when empty).
double medianOf(std::vector<double> values);
// Markdown table: one row per episode and the total, then the median latencies.
std::string perceptionCheckTable(const PerceptionCheckReport& report);
nlohmann::json perceptionCheckJson(const PerceptionCheckReport& report);

}  // namespace tango::eval
