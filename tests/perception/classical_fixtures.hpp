#pragma once
// Synthetic images for the classical back-end tests and benchmark: textured rectangles of
// distinct colours on a textured background, a second view through a known homography,
// and the analytic depth of a flat floor (with a box) seen from a camera above it.
#include <cstdint>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/camera.hpp"

namespace tango::test {

struct SyntheticScene {
  cv::Mat rgb;     // CV_8UC3, RGB
  cv::Mat labels;  // CV_32SC1: 0 = background, i + 1 = rectangle i
  std::vector<cv::Rect> rects;
};

// Random descriptors: integer-valued floats in [0, max_value) like SIFT's (CV_32FC1), or
// random bytes like ORB's (CV_8UC1).
inline cv::Mat randomDescriptors(int rows, int cols, int type, std::uint64_t seed, int max_value = 256) {
  cv::RNG rng(seed);
  cv::Mat m(rows, cols, type);
  if (type == CV_32FC1) {
    cv::Mat ints(rows, cols, CV_32SC1);
    rng.fill(ints, cv::RNG::UNIFORM, 0, max_value);
    ints.convertTo(m, CV_32F);
  } else {
    rng.fill(m, cv::RNG::UNIFORM, 0, 256);
  }
  return m;
}

// Noise of standard deviation `sigma` (grey levels), smoothed over ~`blur_px` pixels, on `base`.
inline cv::Mat texturedFill(cv::Size size, cv::Scalar base, double sigma, double blur_px, std::uint64_t seed) {
  cv::RNG rng(seed);
  cv::Mat noise(size, CV_32FC3);
  rng.fill(noise, cv::RNG::NORMAL, cv::Scalar::all(0), cv::Scalar::all(sigma * 3.0));
  cv::GaussianBlur(noise, noise, cv::Size(0, 0), blur_px);
  cv::Mat out;
  cv::Mat(size, CV_32FC3, base).copyTo(out);
  out += noise;
  out.convertTo(out, CV_8UC3);
  return out;
}

// Four rectangles of distinct colours (and their own texture) on a grey textured background.
inline SyntheticScene rectangleScene(std::uint64_t seed, cv::Size size = {320, 240}) {
  SyntheticScene s;
  s.rgb = texturedFill(size, cv::Scalar(128, 128, 128), 12.0, 1.2, seed);
  s.labels = cv::Mat(size, CV_32SC1, cv::Scalar(0));
  const double sx = size.width / 320.0, sy = size.height / 240.0;
  const std::vector<cv::Rect> base = {{20, 25, 110, 80}, {175, 20, 120, 95}, {30, 140, 90, 75}, {160, 135, 140, 85}};
  const std::vector<cv::Scalar> colours = {{200, 40, 40}, {40, 170, 60}, {50, 70, 210}, {220, 200, 50}};
  cv::RNG rng(seed ^ 0x9e3779b97f4a7c15ULL);
  for (std::size_t i = 0; i < base.size(); ++i) {
    const int jx = rng.uniform(-8, 9), jy = rng.uniform(-8, 9);
    const cv::Rect r(static_cast<int>((base[i].x + jx) * sx), static_cast<int>((base[i].y + jy) * sy),
                     static_cast<int>(base[i].width * sx), static_cast<int>(base[i].height * sy));
    texturedFill(r.size(), colours[i], 12.0, 1.2, seed * 31 + i).copyTo(s.rgb(r));
    s.labels(r).setTo(static_cast<int>(i + 1));
    s.rects.push_back(r);
  }
  return s;
}

// The scene seen through homography `h` (target = h · source); pixels from outside the
// source image are reflected in rgb and labelled -1 (no rectangle, no background).
inline SyntheticScene warpScene(const SyntheticScene& s, const cv::Matx33d& h) {
  SyntheticScene out;
  cv::warpPerspective(s.rgb, out.rgb, cv::Mat(h), s.rgb.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
  cv::warpPerspective(s.labels, out.labels, cv::Mat(h), s.labels.size(), cv::INTER_NEAREST, cv::BORDER_CONSTANT,
                      cv::Scalar(-1));
  return out;
}

// A slight zoom, shift and perspective change: a nearby second view of a planar scene.
inline cv::Matx33d nearbyView() { return {1.08, 0.02, -6.0, -0.01, 1.06, 4.0, 2e-5, -1e-5, 1.0}; }

inline double iou(const cv::Mat& a, const cv::Mat& b) {
  const double inter = cv::countNonZero(a & b), uni = cv::countNonZero(a | b);
  return uni > 0 ? inter / uni : 0.0;
}

// Planar depth of a flat floor `camera.height_m` below a level camera, and of the front face
// (height `box_height_m`) of a box whose near face spans x in [box_x0, box_x1] at z = box_z;
// 0 above the horizon and beyond camera.max_depth_m. `floor` gets 1 where the floor is seen.
inline cv::Mat floorDepth(const CameraConfig& camera, cv::Mat* floor, double box_z = 1.5, double box_x0 = -0.3,
                          double box_x1 = 0.4, double box_height_m = 0.35) {
  const Intrinsics k = Intrinsics::fromConfig(camera);
  cv::Mat depth(camera.height, camera.width, CV_32FC1, cv::Scalar(0));
  if (floor) *floor = cv::Mat(depth.size(), CV_8UC1, cv::Scalar(0));
  for (int r = 0; r < camera.height; ++r)
    for (int c = 0; c < camera.width; ++c) {
      const double rx = (c - k.cx) / k.fx, ry = (r - k.cy) / k.fy;
      // Box face: the ray at z = box_z lies inside the face (camera y down, floor at +height_m).
      const double bx = rx * box_z, by = ry * box_z;
      if (bx >= box_x0 && bx <= box_x1 && by >= camera.height_m - box_height_m && by <= camera.height_m) {
        depth.at<float>(r, c) = static_cast<float>(box_z);
        continue;
      }
      if (ry <= 0) continue;
      const double z = camera.height_m / ry;
      if (z > camera.max_depth_m) continue;
      depth.at<float>(r, c) = static_cast<float>(z);
      if (floor) floor->at<std::uint8_t>(r, c) = 1;
    }
  return depth;
}

}  // namespace tango::test
