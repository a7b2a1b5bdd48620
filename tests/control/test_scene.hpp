#pragma once
// Synthetic camera frames for the controller tests: a floor plane and axis-aligned boxes,
// ray-cast exactly, so every depth, traversable and goal-mask pixel is known.
#include <cmath>
#include <limits>
#include <opencv2/core.hpp>
#include <vector>

#include "control/control_types.hpp"
#include "core/camera.hpp"

namespace tango::control::test {

// A box standing on the floor: X in [x0, x1], Z in [z0, z1] (camera frame, metres),
// `height` above the floor. `cost` is its goal-mask value.
struct Box {
  double x0, x1, z0, z1, height;
  float cost = 100.f;
  bool traversable = false;
};

struct Scene {
  double camera_height_m = 0.4;
  bool floor = true;
  bool floor_traversable = true;
  float floor_cost = 100.f;
  double max_range_m = 30.0;  // farther hits read 0
  std::vector<Box> boxes;
};

struct Frame {
  cv::Mat depth;        // CV_32FC1
  cv::Mat traversable;  // CV_8UC1
  cv::Mat goal_mask;    // CV_32FC1, 100 where nothing is hit
  cv::Mat instances;    // CV_32SC1: 0 none, 1 floor, 2 + i box i

  ControlInput input() const {
    ControlInput in;
    in.depth = depth;
    in.traversable = traversable;
    in.goal_mask = goal_mask;
    return in;
  }
};

// Entry distance along z of the ray (a, b, 1) into the slab lo <= s * t <= hi, as [t0, t1].
inline bool slab(double s, double lo, double hi, double& t0, double& t1) {
  if (s == 0.0) return lo <= 0.0 && 0.0 <= hi;
  double a = lo / s, b = hi / s;
  if (a > b) std::swap(a, b);
  t0 = std::max(t0, a);
  t1 = std::min(t1, b);
  return t0 <= t1;
}

inline Frame render(const Scene& scene, const Intrinsics& k) {
  Frame f;
  f.depth = cv::Mat(k.height, k.width, CV_32FC1, cv::Scalar(0));
  f.traversable = cv::Mat(k.height, k.width, CV_8UC1, cv::Scalar(0));
  f.goal_mask = cv::Mat(k.height, k.width, CV_32FC1, cv::Scalar(100));
  f.instances = cv::Mat(k.height, k.width, CV_32SC1, cv::Scalar(0));
  const double h = scene.camera_height_m;
  for (int r = 0; r < k.height; ++r) {
    for (int c = 0; c < k.width; ++c) {
      const double a = (c - k.cx) / k.fx, b = (r - k.cy) / k.fy;  // ray (a, b, 1): z = t
      double best = std::numeric_limits<double>::infinity();
      int id = 0;
      if (scene.floor && b > 0) {
        best = h / b;
        id = 1;
      }
      for (std::size_t i = 0; i < scene.boxes.size(); ++i) {
        const Box& bx = scene.boxes[i];
        double t0 = 1e-9, t1 = 1e9;
        if (!slab(a, bx.x0, bx.x1, t0, t1) || !slab(1.0, bx.z0, bx.z1, t0, t1) ||
            !slab(b, h - bx.height, h, t0, t1))
          continue;
        if (t0 < best) {
          best = t0;
          id = static_cast<int>(i) + 2;
        }
      }
      if (id == 0 || best > scene.max_range_m) continue;
      f.depth.at<float>(r, c) = static_cast<float>(best);
      f.instances.at<int>(r, c) = id;
      if (id == 1) {
        f.traversable.at<std::uint8_t>(r, c) = scene.floor_traversable;
        f.goal_mask.at<float>(r, c) = scene.floor_cost;
      } else {
        const Box& bx = scene.boxes[id - 2];
        f.traversable.at<std::uint8_t>(r, c) = bx.traversable;
        f.goal_mask.at<float>(r, c) = bx.cost;
      }
    }
  }
  return f;
}

// Multiplies every depth > 0 by (1 + u), u uniform in (-amplitude, amplitude), seeded:
// breaks the exact depth ties of flat faces (as real predicted depth would).
inline void jitterDepth(Frame& f, double amplitude, std::uint64_t seed) {
  cv::RNG rng(seed);
  for (int r = 0; r < f.depth.rows; ++r)
    for (int c = 0; c < f.depth.cols; ++c) {
      float& d = f.depth.at<float>(r, c);
      if (d > 0.f) d = static_cast<float>(d * (1.0 + rng.uniform(-amplitude, amplitude)));
    }
}

}  // namespace tango::control::test
