#include "eval/episode_result.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "eval/habitat_metrics.hpp"

namespace tango::eval {

std::string RunKey::modes(std::string_view separator) const {
  return fmt::format("{1}{0}{2}{0}{3}{0}{4}", separator, enumName(controller), enumName(goal_source),
                     enumName(difficulty), enumName(goals));
}

std::string RunKey::str() const { return fmt::format("{}|{}|{}", episode_id, modes("|"), max_steps); }

double EpisodeResult::softSpl() const {
  return outcome == Outcome::kError ? 0.0 : eval::softSpl(start_geodesic_m, final_geodesic_m, path_length_m);
}

nlohmann::json toJson(const EpisodeResult& r) {
  const Provenance& p = r.provenance;
  const Backends& b = p.backends;
  return {{"format", kResultFormat},
          {"episode", r.key.episode_id},
          {"controller", enumName(r.key.controller)},
          {"goal_source", enumName(r.key.goal_source)},
          {"difficulty", enumName(r.key.difficulty)},
          {"goals", enumName(r.key.goals)},
          {"max_steps", r.key.max_steps},
          {"perception", enumName(r.perception)},
          {"start_image", enumName(r.start_image)},
          {"outcome", outcomeName(r.outcome)},
          {"success", r.success()},
          {"error", r.error},
          {"num_steps", r.steps},
          {"start_distance_to_goal", r.start_geodesic_m},
          {"distance_to_goal", r.final_geodesic_m},
          {"path_length", r.path_length_m},
          {"spl", r.spl},
          {"soft_spl", r.softSpl()},
          {"collisions", r.collisions},
          {"fallback_fraction", r.fallback_fraction},
          {"lost_fraction", r.lost_fraction},
          {"tracked_fraction", r.tracked_fraction},
          {"localized_fraction", r.localized_fraction},
          {"wall_time_s", r.wall_time_s},
          {"tango_version", p.tango_version},
          {"git_commit", p.git_commit},
          {"config_hash", p.config_hash},
          {"dataset_hash", p.dataset_hash},
          {"backends",
           {{"segmenter", b.segmenter}, {"matcher", b.matcher}, {"depth", b.depth}, {"traversability", b.traversability}}}};
}

namespace {
template <class T>
T field(const nlohmann::json& j, const char* key) {
  require(j.is_object() && j.contains(key), "result line lacks '{}'", key);
  try {
    return j.at(key).get<T>();
  } catch (const nlohmann::json::exception&) {
    fail("result line: '{}' = {} has the wrong type", key, j.at(key).dump());
  }
}

// A name field through its enum's table: "result line: 'controller' = 'x': expected one of ...".
template <class E>
E named(const nlohmann::json& j, const char* key) {
  const std::string name = field<std::string>(j, key);
  const auto value = enumNames(E{}).tryParse(name);
  require(value.has_value(), "result line: '{}' = '{}': expected one of {}", key, name, enumNames(E{}).list(", ", true));
  return *value;
}
}  // namespace

EpisodeResult episodeResultFromJson(const nlohmann::json& j) {
  require(j.is_object() && j.contains("format"),
          "result line without 'format': written by a tango before result format {} (no provenance, other "
          "column names); rerun the evaluation into a new --out folder",
          kResultFormat);
  const int format = field<int>(j, "format");
  require(format == kResultFormat, "result line format {}: this tango reads format {}; rerun the evaluation", format,
          kResultFormat);
  EpisodeResult r;
  r.key.episode_id = field<std::string>(j, "episode");
  r.key.controller = named<nav::ControllerKind>(j, "controller");
  r.key.goal_source = named<nav::GoalSourceKind>(j, "goal_source");
  r.key.difficulty = named<sim::Difficulty>(j, "difficulty");
  r.key.goals = named<GoalKind>(j, "goals");
  r.key.max_steps = field<int>(j, "max_steps");
  r.perception = named<perception::Backend>(j, "perception");
  // Results written before the field existed all had a known start.
  r.start_image = j.contains("start_image") ? named<StartImage>(j, "start_image") : StartImage::kKnown;
  r.outcome = outcomeFromName(field<std::string>(j, "outcome"));
  r.error = field<std::string>(j, "error");
  r.steps = field<int>(j, "num_steps");
  r.start_geodesic_m = field<double>(j, "start_distance_to_goal");
  r.final_geodesic_m = field<double>(j, "distance_to_goal");
  r.path_length_m = field<double>(j, "path_length");
  r.spl = field<double>(j, "spl");
  r.collisions = field<int>(j, "collisions");
  r.fallback_fraction = field<double>(j, "fallback_fraction");
  r.lost_fraction = field<double>(j, "lost_fraction");
  // Results written before tracking existed had no tracked steps.
  r.tracked_fraction = j.contains("tracked_fraction") ? field<double>(j, "tracked_fraction") : 0.0;
  r.localized_fraction = j.contains("localized_fraction") ? field<double>(j, "localized_fraction") : 0.0;
  r.wall_time_s = field<double>(j, "wall_time_s");
  Provenance& p = r.provenance;
  p.tango_version = field<std::string>(j, "tango_version");
  p.git_commit = field<std::string>(j, "git_commit");
  p.config_hash = field<std::string>(j, "config_hash");
  p.dataset_hash = field<std::string>(j, "dataset_hash");
  const nlohmann::json backends = field<nlohmann::json>(j, "backends");
  p.backends = {field<std::string>(backends, "segmenter"), field<std::string>(backends, "matcher"),
                field<std::string>(backends, "depth"), field<std::string>(backends, "traversability")};
  return r;
}

}  // namespace tango::eval
