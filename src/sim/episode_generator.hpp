#pragma once
// Generating episodes in a scene (docs/reference.md §2.1, §3.4, §3.5, §14.1). For each episode:
//  1. a goal instance of a goal category (goalCategories()), not used by an earlier episode
//     of the scene, in a seeded random order weighted towards the reference set's category
//     frequencies (chair 47 %, plant 20 %, bed, sofa, tv_monitor, toilet; table rare);
//  2. an approach point 0.6-1.0 m from the goal's bounding box (16 directions × 3 distances,
//     seeded order) that snaps onto the navmesh, from which the goal covers at least
//     min_goal_fraction of the teach image when faced;
//  3. a start: seeded random navigable points of the approach point's island until one is
//     8-10 m geodesic away and its Detour shortest path, with small-turn corners cut where
//     the shortcut is walkable (simplifyCorners), discretises into min..max poses whose
//     moves the navmesh allows (tryStep) and whose last image still shows the goal;
//  4. start indices per difficulty from the per-pose geodesic distances.
// Every choice derives from the seed, so the same inputs give the same episodes on any
// thread count.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/observation.hpp"
#include "sim/episode.hpp"
#include "sim/navmesh.hpp"
#include "sim/renderer.hpp"
#include "sim/scene.hpp"

namespace tango::sim {

// A well-mixed 64-bit seed from a parent seed and an index (splitmix64 of both).
std::uint64_t deriveSeed(std::uint64_t seed, std::uint64_t index);

struct EpisodeSceneContext {
  const Scene& scene;
  const NavMesh& navmesh;
  const Renderer& renderer;
  SceneRef ref;       // stored in each episode
  std::string label;  // episode id prefix, e.g. "house0007"
};

// `count` episodes with distinct goal instances; ids "<label>_ep<jj>_<category>_<instance>".
// tango::Error naming the scene if fewer than `count` can be made (no goal instance of a goal
// category, or none with a reachable, visible approach point and a start 8-10 m away).
std::vector<Episode> generateEpisodes(const EpisodeSceneContext& context, int count, std::uint64_t seed,
                                      const EpisodeConfig& config);

// True when the step filter reaches b from a without sliding and every point of the
// segment (every 5 cm) is on the navmesh (Detour's moveAlongSurface alone lets a segment
// clip a corner): the WalkablePredicate of simplifyCorners.
bool straightWalkable(const NavMesh& navmesh, const Vec3d& a, const Vec3d& b);

// Puts each pose on the navmesh surface (y of its snap, at most 2 cm away in xz) and checks
// every move with the agent's step filter; false if a pose is off the mesh or a move slides.
bool settleOnNavMesh(const NavMesh& navmesh, std::vector<Pose>& poses);

// Renders the teach images (teach camera), depth quantised to millimetres as stored on disk.
std::vector<Observation> renderTeachRun(const Renderer& renderer, const Episode& episode);

// The seen-but-unvisited alt goal (docs/reference.md §14.1): over the instances covering at least
// alt_goal_min_fraction of a teach image in the last alt_goal_tail_fraction of the run (not
// the goal, walls, ceilings or traversable categories) whose AABB centre at the mean teach
// height snaps to a navmesh point reachable from the goal, the (instance, image) maximising
// mean depth in the image + geodesic to the goal; first image, then lowest id, on ties.
// nullopt when no instance qualifies.
std::optional<AltGoal> selectAltGoal(const Scene& scene, const NavMesh& navmesh, const Episode& episode,
                                     const std::vector<Observation>& frames, const EpisodeConfig& config);

// tango::Error naming the pose unless every teach pose (and the alt goal) lies on `navmesh`
// and reaches the goal position: catches an episode used with the wrong scene or edited by hand.
void checkEpisodeInScene(const Episode& episode, const NavMesh& navmesh);

// Success rule (docs/reference.md §3.4): geodesic from `position` to the goal position (the last teach
// pose) <= episode.success_distance_m. Evaluation checks it before every step, for at most
// episode.max_steps steps.
double geodesicToGoal(const NavMesh& navmesh, const Vec3d& position, const Episode& episode);
bool reachedGoal(const NavMesh& navmesh, const Vec3d& position, const Episode& episode);

}  // namespace tango::sim
