#include "sim/episode.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "core/error.hpp"
#include "core/output_dir.hpp"

namespace tango::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

double horizontalLength(const Vec3d& v) { return std::hypot(v.x(), v.z()); }

// Signed turn (positive = left) from the direction a→b to the direction b→c, in xz.
double cornerTurn(const Vec3d& a, const Vec3d& b, const Vec3d& c) {
  return wrapAngle(yawTowards(b, c) - yawTowards(a, b));
}

}  // namespace

const EnumNames<Difficulty>& enumNames(Difficulty) {
  static const EnumNames<Difficulty> k("difficulty",
                                       {{Difficulty::kEasy, "easy"}, {Difficulty::kHard, "hard"}, {Difficulty::kFull, "full"}});
  return k;
}

void EpisodeConfig::validate(const ConfigKey& key) const {
  auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
  require(positive(step_min_m), "{} = {}: expected > 0", key("step_min_m"), step_min_m);
  require(positive(step_max_m) && step_max_m >= step_min_m, "{} = {}: expected >= {} ({})", key("step_max_m"),
          step_max_m, key("step_min_m"), step_min_m);
  require(positive(turn_min_deg) && turn_min_deg < 90.0, "{} = {}: expected in (0, 90)", key("turn_min_deg"),
          turn_min_deg);
  require(std::isfinite(turn_max_deg) && turn_max_deg >= turn_min_deg && turn_max_deg <= 180.0,
          "{} = {}: expected in [{} ({}), 180]", key("turn_max_deg"), turn_max_deg, key("turn_min_deg"), turn_min_deg);
  require(positive(min_start_distance_m), "{} = {}: expected > 0", key("min_start_distance_m"), min_start_distance_m);
  require(std::isfinite(max_start_distance_m) && max_start_distance_m >= min_start_distance_m,
          "{} = {}: expected >= {} ({})", key("max_start_distance_m"), max_start_distance_m,
          key("min_start_distance_m"), min_start_distance_m);
  require(min_poses >= 2, "{} = {}: expected >= 2", key("min_poses"), min_poses);
  require(max_poses >= min_poses && max_poses <= 100000, "{} = {}: expected in [{} ({}), 1e5]", key("max_poses"),
          max_poses, key("min_poses"), min_poses);
  require(positive(easy_distance_m), "{} = {}: expected > 0", key("easy_distance_m"), easy_distance_m);
  require(positive(hard_distance_m), "{} = {}: expected > 0", key("hard_distance_m"), hard_distance_m);
  require(positive(success_distance_m), "{} = {}: expected > 0", key("success_distance_m"), success_distance_m);
  require(max_steps >= 1, "{} = {}: expected >= 1", key("max_steps"), max_steps);
  require(std::isfinite(approach_min_m) && approach_min_m >= 0.0, "{} = {}: expected >= 0", key("approach_min_m"),
          approach_min_m);
  require(std::isfinite(approach_max_m) && approach_max_m >= approach_min_m, "{} = {}: expected >= {} ({})",
          key("approach_max_m"), approach_max_m, key("approach_min_m"), approach_min_m);
  require(std::isfinite(min_goal_fraction) && min_goal_fraction >= 0.0 && min_goal_fraction <= 1.0,
          "{} = {}: expected in [0, 1]", key("min_goal_fraction"), min_goal_fraction);
  require(std::isfinite(alt_goal_tail_fraction) && alt_goal_tail_fraction > 0.0 && alt_goal_tail_fraction <= 1.0,
          "{} = {}: expected in (0, 1]", key("alt_goal_tail_fraction"), alt_goal_tail_fraction);
  require(std::isfinite(alt_goal_min_fraction) && alt_goal_min_fraction >= 0.0 && alt_goal_min_fraction <= 1.0,
          "{} = {}: expected in [0, 1]", key("alt_goal_min_fraction"), alt_goal_min_fraction);
  require(max_goal_tries >= 1, "{} = {}: expected >= 1", key("max_goal_tries"), max_goal_tries);
  require(max_start_tries >= 1, "{} = {}: expected >= 1", key("max_start_tries"), max_start_tries);
  teach_camera.validate(key / "teach_camera");
  robot_camera.validate(key / "robot_camera");
}

std::string SceneRef::describe() const {
  switch (kind) {
    case Kind::kHouse: return fmt::format("house seed {}", house_seed);
    case Kind::kMesh: return fmt::format("mesh '{}'", mesh_path);
    case Kind::kHm3d: return fmt::format("HM3D scene '{}'", mesh_path);
  }
  return "?";
}

SceneRef SceneRef::resolvedAgainst(const std::filesystem::path& root) const {
  SceneRef out = *this;
  if (root.empty() || kind == Kind::kHouse) return out;
  for (std::string* path : {&out.mesh_path, &out.semantic_mesh_path, &out.semantic_table_path})
    if (!path->empty() && std::filesystem::path(*path).is_relative()) *path = (root / *path).lexically_normal().string();
  return out;
}

const StartState& Episode::start(Difficulty difficulty) const {
  switch (difficulty) {
    case Difficulty::kEasy: return start_easy;
    case Difficulty::kHard: return start_hard;
    case Difficulty::kFull: return start_full;
  }
  return start_full;
}

void Episode::validate() const {
  requirePlainName(id, "episode id");  // it names the episode's folder and its eval outputs
  const int n = static_cast<int>(teach_poses.size());
  require(n >= 1, "episode '{}': no teach poses", id);
  for (int i = 0; i < n; ++i)
    require(teach_poses[i].position.allFinite() && std::isfinite(teach_poses[i].yaw_rad),
            "episode '{}': teach pose {} is not finite", id, i);
  require(static_cast<int>(teach_geodesic_m.size()) == n, "episode '{}': {} geodesic distances for {} teach poses",
          id, teach_geodesic_m.size(), n);
  for (int i = 0; i < n; ++i)
    require(std::isfinite(teach_geodesic_m[i]) && teach_geodesic_m[i] >= 0.0,
            "episode '{}': geodesic distance of pose {} = {}: expected finite and >= 0", id, i, teach_geodesic_m[i]);
  for (Difficulty d : {Difficulty::kEasy, Difficulty::kHard, Difficulty::kFull}) {
    const StartState& s = start(d);
    require(s.index >= 0 && s.index < n, "episode '{}': {} start index {}: expected in [0, {}]", id, enumName(d),
            s.index, n - 1);
    require(std::isfinite(s.geodesic_m) && s.geodesic_m >= 0.0,
            "episode '{}': {} start distance {}: expected finite and >= 0", id, enumName(d), s.geodesic_m);
  }
  require(goal_position.allFinite() && goal_object_center.allFinite(), "episode '{}': goal is not finite", id);
  require((goal_position - teach_poses.back().position).norm() < 1e-9,
          "episode '{}': goal position is not the last teach pose", id);
  require(goal_instance_id != 0, "episode '{}': goal instance id 0 (reserved for 'none')", id);
  require(std::isfinite(success_distance_m) && success_distance_m > 0.0,
          "episode '{}': success distance {}: expected > 0", id, success_distance_m);
  require(max_steps >= 1, "episode '{}': max_steps = {}: expected >= 1", id, max_steps);
  teach_camera.validate();
  robot_camera.validate();
  if (alt_goal) {
    require(alt_goal->instance_id != 0 && alt_goal->image_index >= 0 && alt_goal->image_index < n,
            "episode '{}': alt goal instance {} image {}: expected id >= 1 and image in [0, {}]", id,
            alt_goal->instance_id, alt_goal->image_index, n - 1);
    require(alt_goal->position.allFinite() && std::isfinite(alt_goal->score), "episode '{}': alt goal is not finite",
            id);
  }
}

double yawTowards(const Vec3d& from, const Vec3d& to) {
  // forward(yaw) = (-sin yaw, 0, -cos yaw)
  return std::atan2(-(to.x() - from.x()), -(to.z() - from.z()));
}

std::vector<Vec3d> simplifyCorners(const std::vector<Vec3d>& corners, const EpisodeConfig& config,
                                   const WalkablePredicate& walkable) {
  if (corners.size() <= 2) return corners;
  const double turn_min = config.turn_min_deg * kDeg;
  std::vector<Vec3d> out{corners.front()};
  for (std::size_t i = 1; i + 1 < corners.size(); ++i) {
    const Vec3d& prev = out.back();
    const Vec3d& cur = corners[i];
    const Vec3d& next = corners[i + 1];
    const bool small_turn = std::abs(cornerTurn(prev, cur, next)) < turn_min;
    const bool short_segment = horizontalLength(cur - prev) < config.step_min_m;
    if ((small_turn || short_segment) && walkable(prev, next)) continue;
    out.push_back(cur);
  }
  out.push_back(corners.back());
  return out;
}

int forwardStepCount(double length_m, const EpisodeConfig& config) {
  if (length_m <= config.step_max_m) return 1;
  const int n = static_cast<int>(std::ceil(length_m / config.step_max_m - 1e-9));
  if (length_m / n >= config.step_min_m) return n;
  // No count fits the band: take the one that misses it by less (ties: fewer, longer moves).
  const double short_miss = config.step_min_m - length_m / n;
  const double long_miss = length_m / (n - 1) - config.step_max_m;
  return long_miss <= short_miss ? n - 1 : n;
}

std::vector<Pose> discretiseTeachPath(const std::vector<Vec3d>& corners, const Vec3d& face_point,
                                      const EpisodeConfig& config) {
  require(!corners.empty(), "teach path has no corner points");
  for (const auto& c : corners) require(c.allFinite(), "teach path corner ({}, {}, {}) is not finite", c.x(), c.y(), c.z());
  require(face_point.allFinite(), "teach path face point is not finite");
  constexpr double kSame = 1e-6;  // metres: coincident corners
  const double turn_max = config.turn_max_deg * kDeg;
  const double turn_min = config.turn_min_deg * kDeg;

  std::vector<Pose> poses;
  Pose pose{corners.front(), 0.0};
  pose.yaw_rad = yawTowards(pose.position, face_point);
  for (const auto& c : corners)
    if (horizontalLength(c - pose.position) > kSame) {
      pose.yaw_rad = yawTowards(pose.position, c);
      break;
    }
  poses.push_back(pose);

  // In-place turns to `target_yaw` in equal parts of at most turn_max.
  auto turnTo = [&](double target_yaw, bool final_turn) {
    const double delta = wrapAngle(target_yaw - pose.yaw_rad);
    if (std::abs(delta) < 1e-9 || (final_turn && std::abs(delta) < turn_min)) return;
    const int n = std::max(1, static_cast<int>(std::ceil(std::abs(delta) / turn_max - 1e-9)));
    const double start_yaw = pose.yaw_rad;
    for (int i = 1; i <= n; ++i) {
      pose.yaw_rad = wrapAngle(start_yaw + delta * i / n);
      poses.push_back(pose);
    }
  };

  for (std::size_t k = 1; k < corners.size(); ++k) {
    const Vec3d from = pose.position;
    const Vec3d to = corners[k];
    const double length = horizontalLength(to - from);
    if (length <= kSame) continue;
    turnTo(yawTowards(from, to), false);
    pose.yaw_rad = yawTowards(from, to);  // exact heading = motion direction
    const int n = forwardStepCount(length, config);
    for (int i = 1; i <= n; ++i) {
      pose.position = from + (to - from) * (static_cast<double>(i) / n);
      poses.push_back(pose);
    }
  }
  turnTo(yawTowards(pose.position, face_point), true);
  return poses;
}

int closestStartIndex(const std::vector<double>& geodesic_m, double target_m) {
  int best = -1;
  double best_cost = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < geodesic_m.size(); ++i) {
    if (!std::isfinite(geodesic_m[i])) continue;
    const double cost = (geodesic_m[i] - target_m) * (geodesic_m[i] - target_m);
    if (best < 0 || cost < best_cost) {
      best = static_cast<int>(i);
      best_cost = cost;
    }
  }
  require(best >= 0, "start selection: none of {} teach poses has a finite geodesic distance", geodesic_m.size());
  return best;
}

void assignStarts(Episode& episode, const EpisodeConfig& config) {
  require(episode.teach_geodesic_m.size() == episode.teach_poses.size() && !episode.teach_poses.empty(),
          "episode '{}': {} distances for {} teach poses", episode.id, episode.teach_geodesic_m.size(),
          episode.teach_poses.size());
  auto state = [&](int index) { return StartState{index, episode.teach_geodesic_m[index]}; };
  episode.start_easy = state(closestStartIndex(episode.teach_geodesic_m, config.easy_distance_m));
  episode.start_hard = state(closestStartIndex(episode.teach_geodesic_m, config.hard_distance_m));
  episode.start_full = state(0);
}

}  // namespace tango::sim
