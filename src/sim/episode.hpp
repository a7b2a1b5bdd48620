#pragma once
// Episodes of the teach-and-repeat benchmark (docs/reference.md §2, §3.4, §3.5, §14.1): a teach run of
// discrete poses that ends in front of a goal object, the start pose per difficulty and the
// success rule. This header holds plain data and pure functions (discretising a path into
// teach poses, choosing start indices); generating episodes in a scene is in
// episode_generator.hpp, the on-disk format in dataset.hpp.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/camera.hpp"
#include "core/config_key.hpp"
#include "core/geometry.hpp"
#include "sim/difficulty.hpp"
#include "sim/house_generator.hpp"
#include "sim/mesh_import.hpp"
#include "sim/navmesh.hpp"

namespace tango::sim {

struct EpisodeConfig {
  double step_max_m = 0.25;             // longest forward move of a teach run
  double step_min_m = 0.2;              // shortest forward move (segments shorter than this excepted)
  double turn_max_deg = 25.0;           // largest in-place turn per teach pose
  double turn_min_deg = 7.0;            // smaller corner turns are cut when the shortcut is walkable
  double min_start_distance_m = 8.0;    // teach start: geodesic to the goal at least this
  double max_start_distance_m = 10.0;   // and at most this
  int min_poses = 26;                   // fewest teach poses (reference: 26)
  int max_poses = 140;                  // most teach poses (reference: 140)
  double easy_distance_m = 3.0;         // easy start: teach pose closest to this geodesic distance
  double hard_distance_m = 5.0;         // hard start
  double success_distance_m = 1.0;      // success: geodesic to the goal position <= this
  int max_steps = 500;                  // step budget of one evaluation episode
  double approach_min_m = 0.6;          // goal approach point: this far from the object's box
  double approach_max_m = 1.0;          // to this far
  double min_goal_fraction = 0.01;      // goal visible: fraction of the last teach image it covers
  double alt_goal_tail_fraction = 0.3;  // alt goal: seen in the last fraction of the teach images
  double alt_goal_min_fraction = 0.002; // alt goal: fraction of the image the instance covers
  int max_goal_tries = 24;              // goal instances tried per episode
  int max_start_tries = 200;            // random starts tried per goal
  CameraConfig teach_camera{.height_m = 1.31};  // teach images (reference maps: 1.31 m)
  CameraConfig robot_camera{};                  // the robot's camera at evaluation (0.4 m)
  void validate(const ConfigKey& key = {}) const;
  template <class V>
  void visit(V&& v) {
    v("step_max_m", step_max_m, "longest forward move of a teach run, metres");
    v("step_min_m", step_min_m, "shortest forward move of a teach run, metres");
    v("turn_max_deg", turn_max_deg, "largest in-place turn of a teach run, degrees");
    v("turn_min_deg", turn_min_deg, "smallest in-place turn of a teach run, degrees");
    v("min_start_distance_m", min_start_distance_m, "teach start to goal, geodesic minimum, metres");
    v("max_start_distance_m", max_start_distance_m, "teach start to goal, geodesic maximum, metres");
    v("min_poses", min_poses, "fewest teach poses");
    v("max_poses", max_poses, "most teach poses");
    v("easy_distance_m", easy_distance_m, "easy start: geodesic distance to the goal, metres");
    v("hard_distance_m", hard_distance_m, "hard start: geodesic distance to the goal, metres");
    v("success_distance_m", success_distance_m, "success radius (geodesic), metres");
    v("max_steps", max_steps, "steps per evaluation episode");
    v("approach_min_m", approach_min_m, "goal approach point: min distance from the object box, metres");
    v("approach_max_m", approach_max_m, "goal approach point: max distance from the object box, metres");
    v("min_goal_fraction", min_goal_fraction, "goal visible: min fraction of the last teach image");
    v("alt_goal_tail_fraction", alt_goal_tail_fraction, "alt goal: seen in this last fraction of the run");
    v("alt_goal_min_fraction", alt_goal_min_fraction, "alt goal: min fraction of the image it covers");
    v("max_goal_tries", max_goal_tries, "goal instances tried per episode");
    v("max_start_tries", max_start_tries, "random starts tried per goal instance");
    v("teach_camera", teach_camera, "camera of the teach images");
    v("robot_camera", robot_camera, "camera of the robot at evaluation");
  }
};

// Where an episode's scene comes from: a procedural house (seed + config, regenerated
// bit for bit), a mesh file, or an HM3D scene (render mesh + semantic mesh and table,
// hm3d_scene.hpp). Paths are relative to the dataset's scenes root (dataset.hpp) or absolute.
struct SceneRef {
  enum class Kind { kHouse, kMesh, kHm3d };
  Kind kind = Kind::kHouse;
  std::uint64_t house_seed = 0;     // kHouse
  HouseConfig house;                // kHouse
  std::string mesh_path;            // kMesh; kHm3d: the render mesh <id>.glb
  std::string semantic_mesh_path;   // kHm3d: <id>.semantic.glb
  std::string semantic_table_path;  // kHm3d: <id>.semantic.txt
  MeshImportOptions mesh_import;    // kMesh, kHm3d
  std::uint64_t fingerprint = 0;  // Scene::fingerprint() when the dataset was made; 0 = not checked
  std::string describe() const;   // "house seed 7" / "mesh 'x.glb'" / "HM3D scene 'x.glb'"
  // The same scene with its relative paths joined onto `root` (unchanged if root is empty).
  SceneRef resolvedAgainst(const std::filesystem::path& root) const;
};

// The scene a SceneRef names: generateHouse(house_seed, house), importMesh(mesh_path,
// mesh_import) or importHm3dScene(...); tango::Error from either (naming the file for
// meshes), or when a non-zero `fingerprint` differs from the loaded scene's: the generator
// or the mesh file changed since the dataset was made, so its images, ids and distances no
// longer describe it. Relative paths are relative to the working directory here: resolve
// them against the scenes root first (resolvedAgainst).
Scene loadScene(const SceneRef& ref);

// A seen-but-unvisited instance of the teach run (docs/reference.md §14.1) for the alt-goal task.
struct AltGoal {
  std::uint32_t instance_id = 0;
  std::string category;
  int image_index = 0;            // teach image that shows it
  Vec3d position = Vec3d::Zero(); // AABB centre at the mean teach height, snapped to the navmesh
  double score = 0.0;             // mean depth in that image + geodesic to the goal, metres
};

struct StartState {
  int index = 0;          // teach pose index
  double geodesic_m = 0;  // its geodesic distance to the goal position
};

struct Episode {
  std::string id;                         // "house0007_ep01_chair_23"
  SceneRef scene;
  NavMeshConfig navmesh;                  // the navmesh the distances were measured on
  std::uint64_t seed = 0;                 // generator seed of this episode
  std::uint32_t goal_instance_id = 0;     // goal object (scene instance id)
  std::string goal_category;
  Vec3d goal_object_center = Vec3d::Zero();  // AABB centre of the goal object
  Vec3d goal_position = Vec3d::Zero();    // = last teach pose position; success is measured to it
  std::vector<Pose> teach_poses;
  std::vector<double> teach_geodesic_m;   // per teach pose: geodesic to goal_position
  StartState start_easy, start_hard, start_full;
  CameraConfig teach_camera{.height_m = 1.31};
  CameraConfig robot_camera{};
  double success_distance_m = 1.0;
  int max_steps = 500;
  std::optional<AltGoal> alt_goal;

  const StartState& start(Difficulty difficulty) const;
  const Pose& startPose(Difficulty difficulty) const { return teach_poses[start(difficulty).index]; }
  // tango::Error naming the field unless the episode is consistent: poses non-empty and
  // finite, one distance per pose, start indices in range, goal = last pose, cameras valid.
  void validate() const;
};

// Yaw (docs/reference.md §0 frame: 0 faces -z, positive turns left) that faces from `from` to `to` in xz.
double yawTowards(const Vec3d& from, const Vec3d& to);

// True when the agent can walk straight from a to b (no boundary in between).
using WalkablePredicate = std::function<bool(const Vec3d& a, const Vec3d& b)>;

// Drops interior corners of a straight path whose turn is below config.turn_min_deg or whose
// incoming segment is shorter than config.step_min_m, whenever `walkable` allows the shortcut
// from the previous kept corner to the next one. First and last corners are kept.
std::vector<Vec3d> simplifyCorners(const std::vector<Vec3d>& corners, const EpisodeConfig& config,
                                   const WalkablePredicate& walkable);

// Number of equal forward moves for a segment of horizontal length `length_m`: within
// [step_min_m, step_max_m] when possible, otherwise the count whose step is closest to that band.
int forwardStepCount(double length_m, const EpisodeConfig& config);

// Teach poses along a path of corner points (start first): the first pose faces the first
// segment; at each corner in-place turns of at most turn_max_deg (equal parts) face the next
// segment; each segment is walked in forwardStepCount equal moves (heading = motion direction,
// y interpolated); at the end in-place turns face `face_point` unless it is already within
// turn_min_deg. tango::Error if corners is empty or not finite.
std::vector<Pose> discretiseTeachPath(const std::vector<Vec3d>& corners, const Vec3d& face_point,
                                      const EpisodeConfig& config);

// argmin_i (d_i - target_m)^2, first index on ties; non-finite distances are skipped
// (docs/reference.md §3.5). tango::Error if no distance is finite.
int closestStartIndex(const std::vector<double>& geodesic_m, double target_m);

// Start states for all difficulties from per-pose distances (full = index 0).
void assignStarts(Episode& episode, const EpisodeConfig& config);

}  // namespace tango::sim
