#include "sim/episode_generator.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <opencv2/core.hpp>
#include <random>

#include "core/error.hpp"
#include "sim/dataset.hpp"

namespace tango::sim {
namespace {

constexpr double kOnMeshTolerance_m = 0.02;  // a teach pose may sit this far (xz) from its navmesh snap

double horizontal(const Vec3d& v) { return std::hypot(v.x(), v.z()); }

Vec3d boxCenter(const Instance& inst) { return inst.bounds.center().cast<double>(); }

// Candidate approach points around an object's box: 16 directions × 3 clearances, seeded order.
std::vector<Vec3d> approachCandidates(const Instance& inst, const EpisodeConfig& config, std::mt19937_64& rng) {
  const Vec3d c = boxCenter(inst);
  const Vec3d half = (inst.bounds.max() - inst.bounds.min()).cast<double>() / 2.0;
  std::vector<Vec3d> out;
  for (int k = 0; k < 16; ++k) {
    const double a = 2.0 * std::numbers::pi * k / 16.0;
    const double ux = std::cos(a), uz = std::sin(a);
    // Distance from the centre to the box boundary along (ux, uz).
    const double t = std::min(std::abs(ux) > 1e-9 ? half.x() / std::abs(ux) : 1e9,
                              std::abs(uz) > 1e-9 ? half.z() / std::abs(uz) : 1e9);
    for (double f : {0.0, 0.5, 1.0}) {
      const double d = config.approach_min_m + f * (config.approach_max_m - config.approach_min_m);
      out.emplace_back(c.x() + ux * (t + d), static_cast<double>(inst.bounds.min().y()), c.z() + uz * (t + d));
    }
  }
  std::shuffle(out.begin(), out.end(), rng);
  return out;
}

double instanceFraction(const cv::Mat& instances, std::uint32_t id) {
  const int n = cv::countNonZero(instances == static_cast<int>(id));
  return static_cast<double>(n) / static_cast<double>(instances.total());
}

bool goalVisible(const EpisodeSceneContext& ctx, const Pose& pose, std::uint32_t id, const EpisodeConfig& config) {
  const Observation obs = ctx.renderer.render(pose, config.teach_camera);
  return instanceFraction(obs.instances, id) >= config.min_goal_fraction;
}

// One teach run from a random start to `approach`, or nullopt if this start does not work.
std::optional<Episode> tryStart(const EpisodeSceneContext& ctx, const Vec3d& approach, const Instance& goal,
                                std::uint64_t start_seed, int island, const EpisodeConfig& config) {
  const Vec3d start = ctx.navmesh.randomPoint(start_seed, island);
  const double d = ctx.navmesh.geodesicDistance(start, approach);
  if (!std::isfinite(d) || d < config.min_start_distance_m || d > config.max_start_distance_m) return std::nullopt;
  const auto corners = ctx.navmesh.shortestPath(start, approach);
  if (corners.size() < 2) return std::nullopt;
  const WalkablePredicate walkable = [&](const Vec3d& a, const Vec3d& b) {
    return straightWalkable(ctx.navmesh, a, b);
  };
  std::vector<Pose> poses = discretiseTeachPath(simplifyCorners(corners, config, walkable), boxCenter(goal), config);
  if (static_cast<int>(poses.size()) < config.min_poses || static_cast<int>(poses.size()) > config.max_poses)
    return std::nullopt;
  if (!settleOnNavMesh(ctx.navmesh, poses)) return std::nullopt;

  Episode e;
  e.teach_poses = std::move(poses);
  e.goal_position = e.teach_poses.back().position;
  for (const auto& p : e.teach_poses) e.teach_geodesic_m.push_back(ctx.navmesh.geodesicDistance(p.position, e.goal_position));
  const double d0 = e.teach_geodesic_m.front();
  if (!std::isfinite(d0) || d0 < config.min_start_distance_m || d0 > config.max_start_distance_m) return std::nullopt;
  for (double g : e.teach_geodesic_m)
    if (!std::isfinite(g)) return std::nullopt;
  if (!goalVisible(ctx, e.teach_poses.back(), goal.id, config)) return std::nullopt;
  return e;
}

// Goal categories of the reference episode set (docs/reference.md §2.1: chair 47, plant 20, bed 13, sofa 11,
// tv_monitor 10, toilet 7 of 108; table is ours and rare).
double categoryWeight(const std::string& category) {
  static const std::map<std::string, double> k{{"chair", 47}, {"plant", 20},     {"bed", 13}, {"sofa", 11},
                                               {"tv_monitor", 10}, {"toilet", 7}, {"table", 5}};
  const auto it = k.find(category);
  return it == k.end() ? 5.0 : it->second;
}

// Seeded weighted random order (Efraimidis-Spirakis keys u^(1/w)): each instance weighs its
// category's reference frequency divided by the number of instances of that category in the
// scene, so a house full of plants still yields mostly chairs, like the reference set.
std::vector<std::uint32_t> weightedGoalOrder(const Scene& scene, const std::vector<std::uint32_t>& ids,
                                             std::mt19937_64& rng) {
  std::map<std::string, int> per_category;
  for (auto id : ids) ++per_category[scene.instance(id)->category];
  std::uniform_real_distribution<double> uniform(1e-12, 1.0);
  std::vector<std::pair<double, std::uint32_t>> keyed;
  for (auto id : ids) {
    const std::string& category = scene.instance(id)->category;
    const double w = categoryWeight(category) / per_category[category];
    keyed.emplace_back(std::log(uniform(rng)) / w, id);
  }
  std::sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first > b.first : a.second < b.second;
  });
  std::vector<std::uint32_t> out;
  for (const auto& k : keyed) out.push_back(k.second);
  return out;
}

}  // namespace

std::uint64_t deriveSeed(std::uint64_t seed, std::uint64_t index) {
  auto mix = [](std::uint64_t z) {
    z += 0x9E3779B97F4A7C15ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  };
  return mix(mix(seed) ^ index);
}

// The step filter reaches b from a without sliding and every point of the segment (sampled
// every 5 cm) is on the navmesh: Detour's moveAlongSurface alone lets a segment clip a corner.
bool straightWalkable(const NavMesh& navmesh, const Vec3d& a, const Vec3d& b) {
  if (horizontal(navmesh.tryStep(a, b).position - b) > 1e-3) return false;
  const int n = std::max(1, static_cast<int>(std::ceil(horizontal(b - a) / 0.05)));
  for (int i = 1; i < n; ++i)
    if (!navmesh.isNavigable(a + (b - a) * (static_cast<double>(i) / n))) return false;
  return true;
}

// Puts each pose on the navmesh surface and checks every move with the agent's step filter;
// false if a pose is off the mesh or a move would slide.
bool settleOnNavMesh(const NavMesh& navmesh, std::vector<Pose>& poses) {
  for (auto& p : poses) {
    const auto snapped = navmesh.snap(p.position);
    if (!snapped || horizontal(*snapped - p.position) > kOnMeshTolerance_m) return false;
    p.position.y() = snapped->y();
    if (!navmesh.isNavigable(p.position)) return false;
  }
  for (std::size_t i = 1; i < poses.size(); ++i) {
    if (horizontal(poses[i].position - poses[i - 1].position) < 1e-9) continue;
    const StepResult r = navmesh.tryStep(poses[i - 1].position, poses[i].position);
    if (horizontal(r.position - poses[i].position) > kOnMeshTolerance_m) return false;
  }
  return true;
}

std::vector<Episode> generateEpisodes(const EpisodeSceneContext& ctx, int count, std::uint64_t seed,
                                      const EpisodeConfig& config) {
  config.validate();
  require(count >= 1, "episodes per scene = {}: expected >= 1", count);
  const std::string where = ctx.ref.describe();
  std::vector<std::uint32_t> goals = ctx.scene.instancesOfCategories(goalCategories());
  require(!goals.empty(), "{}: no instance of a goal category ({}): expected at least one", where,
          fmt::join(goalCategories(), ", "));
  std::mt19937_64 rng(deriveSeed(seed, 0));
  goals = weightedGoalOrder(ctx.scene, goals, rng);

  std::vector<Episode> episodes;
  std::size_t next_goal = 0;
  int tried = 0;
  for (int j = 0; j < count; ++j) {
    std::optional<Episode> found;
    for (int goal_try = 0; !found && goal_try < config.max_goal_tries && next_goal < goals.size(); ++goal_try) {
      const Instance& goal = *ctx.scene.instance(goals[next_goal++]);
      ++tried;
      const std::uint64_t goal_seed = deriveSeed(seed, 1 + next_goal);
      std::mt19937_64 goal_rng(goal_seed);
      int approaches = 0;
      for (const Vec3d& candidate : approachCandidates(goal, config, goal_rng)) {
        const auto approach = ctx.navmesh.snap(candidate);
        if (!approach || horizontal(*approach - candidate) > 0.05) continue;
        const int island = ctx.navmesh.island(*approach);
        if (island < 0) continue;
        const Pose facing{*approach, yawTowards(*approach, boxCenter(goal))};
        if (!goalVisible(ctx, facing, goal.id, config)) continue;
        for (int s = 0; !found && s < config.max_start_tries; ++s)
          found = tryStart(ctx, *approach, goal, deriveSeed(goal_seed, 1000 + s), island, config);
        // Two visible approach points per goal; a goal without a good start from them is dropped.
        if (found || ++approaches >= 2) break;
      }
      if (!found) continue;
      Episode& e = *found;
      e.id = fmt::format("{}_ep{:02d}_{}_{}", ctx.label, j, goal.category, goal.id);
      e.scene = ctx.ref;
      e.navmesh = ctx.navmesh.config();
      e.seed = goal_seed;
      e.goal_instance_id = goal.id;
      e.goal_category = goal.category;
      e.goal_object_center = boxCenter(goal);
      e.teach_camera = config.teach_camera;
      e.robot_camera = config.robot_camera;
      e.success_distance_m = config.success_distance_m;
      e.max_steps = config.max_steps;
      assignStarts(e, config);
      e.validate();
    }
    require(found.has_value(), "{}: made {} of {} episodes; {} goal instances tried, none with a visible approach "
            "point and a start {}-{} m away ({}-{} teach poses)", where, j, count, tried,
            config.min_start_distance_m, config.max_start_distance_m, config.min_poses, config.max_poses);
    episodes.push_back(std::move(*found));
  }
  return episodes;
}

std::vector<Observation> renderTeachRun(const Renderer& renderer, const Episode& episode) {
  std::vector<Observation> frames(episode.teach_poses.size());
  tbb::parallel_for(std::size_t{0}, frames.size(), [&](std::size_t i) {
    renderer.render(episode.teach_poses[i], episode.teach_camera, frames[i]);
    frames[i].depth = quantizeDepth(frames[i].depth);
  });
  return frames;
}

std::optional<AltGoal> selectAltGoal(const Scene& scene, const NavMesh& navmesh, const Episode& episode,
                                     const std::vector<Observation>& frames, const EpisodeConfig& config) {
  require(frames.size() == episode.teach_poses.size(), "alt goal of '{}': {} images for {} teach poses", episode.id,
          frames.size(), episode.teach_poses.size());
  const int n = static_cast<int>(frames.size());
  const int first = n - static_cast<int>(std::ceil(config.alt_goal_tail_fraction * n));
  double mean_y = 0.0;
  for (const auto& p : episode.teach_poses) mean_y += p.position.y() / n;

  auto excluded = [&](const std::string& category) {
    if (category == "wall") return true;
    for (const auto* list : {&badGoalCategories(), &traversableCategories()})
      if (std::find(list->begin(), list->end(), category) != list->end()) return true;
    return false;
  };
  std::map<std::uint32_t, std::optional<std::pair<Vec3d, double>>> reach;  // id → (snapped point, geodesic)
  auto reachable = [&](const Instance& inst) {
    auto it = reach.find(inst.id);
    if (it != reach.end()) return it->second;
    std::optional<std::pair<Vec3d, double>> r;
    Vec3d c = boxCenter(inst);
    c.y() = mean_y;
    if (const auto p = navmesh.snap(c)) {
      const double g = navmesh.geodesicDistance(*p, episode.goal_position);
      if (std::isfinite(g)) r = std::make_pair(*p, g);
    }
    return reach[inst.id] = r;
  };

  std::optional<AltGoal> best;
  for (int i = std::max(first, 0); i < n; ++i) {
    const cv::Mat& ids = frames[i].instances;
    const cv::Mat& depth = frames[i].depth;
    std::map<std::uint32_t, std::pair<int, double>> stats;  // id → (pixels, depth sum over hits)
    std::map<std::uint32_t, int> hits;
    for (int r = 0; r < ids.rows; ++r)
      for (int c = 0; c < ids.cols; ++c) {
        const int id = ids.at<int>(r, c);
        if (id <= 0) continue;
        auto& s = stats[static_cast<std::uint32_t>(id)];
        ++s.first;
        const float d = depth.at<float>(r, c);
        if (d > 0.0f) {
          s.second += d;
          ++hits[static_cast<std::uint32_t>(id)];
        }
      }
    for (const auto& [id, s] : stats) {
      if (id == episode.goal_instance_id || s.first < config.alt_goal_min_fraction * static_cast<double>(ids.total()) ||
          hits[id] == 0)
        continue;
      const Instance* inst = scene.instance(id);
      if (!inst || excluded(inst->category)) continue;
      const auto r = reachable(*inst);
      if (!r) continue;
      const double score = s.second / hits[id] + r->second;
      if (!best || score > best->score) best = AltGoal{id, inst->category, i, r->first, score};
    }
  }
  return best;
}

void checkEpisodeInScene(const Episode& episode, const NavMesh& navmesh) {
  for (std::size_t i = 0; i < episode.teach_poses.size(); ++i) {
    const Vec3d& p = episode.teach_poses[i].position;
    require(navmesh.isNavigable(p) && std::isfinite(navmesh.geodesicDistance(p, episode.goal_position)),
            "episode '{}': teach pose {} at ({:.3f}, {:.3f}, {:.3f}) is not on the navmesh of {} or cannot reach the "
            "goal: expected a navigable position connected to the goal",
            episode.id, i, p.x(), p.y(), p.z(), episode.scene.describe());
  }
  if (episode.alt_goal) {
    const Vec3d& p = episode.alt_goal->position;
    require(std::isfinite(navmesh.geodesicDistance(p, episode.goal_position)),
            "episode '{}': alt goal at ({:.3f}, {:.3f}, {:.3f}) cannot reach the goal on the navmesh of {}", episode.id,
            p.x(), p.y(), p.z(), episode.scene.describe());
  }
}

double geodesicToGoal(const NavMesh& navmesh, const Vec3d& position, const Episode& episode) {
  return navmesh.geodesicDistance(position, episode.goal_position);
}

bool reachedGoal(const NavMesh& navmesh, const Vec3d& position, const Episode& episode) {
  return geodesicToGoal(navmesh, position, episode) <= episode.success_distance_m;
}

}  // namespace tango::sim
