#pragma once
// Runs one episode of the benchmark (docs/reference.md §1 per-step loop): the simulator loop around a
// nav::Navigator plus the metrics. From the start pose of a difficulty, each step checks
// success (geodesic <= radius), renders the robot camera, hands the frame (with the
// simulator's instance ids and pose for the gt goal sources) to the Navigator and
// applies its per-step displacement through the navmesh. The maps of the topological
// goal sources (with their features) and the live-frame back-ends are built once per
// episode and shared by its runs.
#include <memory>
#include <optional>
#include <vector>

#include "control/control_types.hpp"
#include "eval/episode_result.hpp"
#include "eval/eval_config.hpp"
#include "eval/trajectory_csv.hpp"
#include "eval/world.hpp"
#include "nav/nav_map.hpp"

namespace tango::eval {

class EpisodeRecorder;

// What happened at each step of a run, for pictures and recordings.
struct RunTrace {
  std::vector<Vec3d> positions;                     // before each step, then the final one
  std::vector<Pose> poses;                          // the same with headings (to render the path again)
  std::vector<control::ActingController> acting;    // per step
  Vec3d goal_position = Vec3d::Zero();
  std::vector<TrajectoryStep> steps;                // per step (trajectory CSV)
  Pose final_pose;                                  // after the last step
  EpisodeRecorder* recorder = nullptr;              // per-step panels when set
};

// Where a run starts and what it must reach (teach or alt goal, docs/reference.md §3.5, §14.1).
struct RunGoal {
  Vec3d position = Vec3d::Zero();  // success is measured to this point
  std::uint32_t instance_id = 0;   // goal object
  int image = 0;                   // teach image that shows it (the map's goal image)
  int start_index = 0;             // teach pose the robot starts from
};

// tango::Error if the run asks for an alt goal the episode does not have.
RunGoal runGoal(const sim::Episode& episode, const sim::NavMesh& navmesh, sim::Difficulty difficulty, GoalKind goals);

class EpisodeRunner {
 public:
  // Keeps references to everything; `teach` are the episode's teach frames (needed by
  // gt-topological and no-gt).
  EpisodeRunner(const World& world, const sim::Episode& episode, const std::vector<Observation>& teach,
                const EvalConfig& config);
  ~EpisodeRunner();

  // Runs `key` to success or the step budget. Failures inside the run (e.g. no goal node
  // in the map) end it with Outcome::kError and the message, not an exception.
  EpisodeResult run(const RunKey& key, RunTrace* trace = nullptr);

 private:
  struct Maps;
  EpisodeResult runOrThrow(const RunKey& key, RunTrace* trace);
  // The map of the teach run with gt (gt-topological) or the configured (no-gt) back-ends.
  std::shared_ptr<const nav::NavMap> teachMap(bool gt);
  const World& world_;
  const sim::Episode& episode_;
  const std::vector<Observation>& teach_;
  const EvalConfig& config_;
  std::unique_ptr<Maps> maps_;
};

}  // namespace tango::eval
