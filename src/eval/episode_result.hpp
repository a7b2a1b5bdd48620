#pragma once
// One evaluated run (episode × controller × goal source × difficulty × goal kind) and
// its JSON line in results.jsonl (docs/results_format.md lists every field). Lines carry
// "format": kResultFormat; lines of older tango versions (no "format") are refused with
// a message asking for a rerun: they lack the provenance merge and report check.
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <string_view>

#include "eval/eval_modes.hpp"
#include "eval/metrics.hpp"
#include "eval/provenance.hpp"
#include "nav/nav_modes.hpp"
#include "perception/perception_config.hpp"
#include "sim/difficulty.hpp"

namespace tango::eval {

inline constexpr int kResultFormat = 2;  // 2: habitat's names, soft_spl, provenance

// Identifies a run; results.jsonl holds at most one line per key.
struct RunKey {
  std::string episode_id;
  nav::ControllerKind controller = nav::ControllerKind::kTango;
  nav::GoalSourceKind goal_source = nav::GoalSourceKind::kGtMetric;
  sim::Difficulty difficulty = sim::Difficulty::kEasy;
  GoalKind goals = GoalKind::kTeach;
  int max_steps = 500;

  std::string str() const;  // "episode|controller|goal_source|difficulty|goals|max_steps"
  // "controller<sep>goal_source<sep>difficulty<sep>goals", by the modes' names.
  std::string modes(std::string_view separator) const;
  bool operator==(const RunKey&) const = default;
};

struct EpisodeResult {
  RunKey key;
  perception::Backend perception = perception::Backend::kGt;  // the preset of no-gt runs; gt for the others
  StartImage start_image = StartImage::kKnown;  // whether the localiser was given the start (no-gt)
  Outcome outcome = Outcome::kError;
  std::string error;           // message when outcome == kError
  int steps = 0;               // actions taken (habitat's num_steps)
  double start_geodesic_m = 0;
  double final_geodesic_m = 0;  // habitat's distance_to_goal
  double path_length_m = 0;
  double spl = 0;
  int collisions = 0;
  double fallback_fraction = 0;  // steps on the RoboHop fallback / steps (TANGO only)
  double lost_fraction = 0;      // steps the localiser reported lost (no-gt)
  double tracked_fraction = 0;   // steps it tracked from the previous view, no map match (no-gt)
  // Steps whose teach-image estimate is within kLocalizationToleranceImages of the teach
  // pose nearest the robot (nearestTeachPose; no-gt, else 0).
  double localized_fraction = 0;
  double wall_time_s = 0;
  Provenance provenance;

  bool success() const { return outcome == Outcome::kSuccess; }
  // habitat's soft_spl (habitat_metrics.hpp); 0 for runs that ended with an error.
  double softSpl() const;
};

nlohmann::json toJson(const EpisodeResult& result);
// tango::Error naming the missing/ill-typed field.
EpisodeResult episodeResultFromJson(const nlohmann::json& json);

}  // namespace tango::eval
