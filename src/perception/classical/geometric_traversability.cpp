#include "perception/classical/geometric_traversability.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>
#include <random>

#include "core/error.hpp"

namespace tango::perception {
namespace {

constexpr int kSampleStride = 2;    // refinement uses every 2nd row and column: plenty for 3 parameters
constexpr int kMinPlanePoints = 50;  // fewer near-floor points: keep the prior

// Pixel-ray directions (depth 1) per column / row, so unprojection is two multiplies.
struct Rays {
  std::vector<double> x, y;
  explicit Rays(const Intrinsics& k) : x(k.width), y(k.height) {
    for (int c = 0; c < k.width; ++c) x[c] = (c - k.cx) / k.fx;
    for (int r = 0; r < k.height; ++r) y[r] = (r - k.cy) / k.fy;
  }
};

double tiltDeg(const Vec3d& a, const Vec3d& b) {
  return std::acos(std::clamp(a.dot(b), -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

// Least-squares plane through points (smallest-eigenvalue direction of the scatter).
std::optional<GroundPlane> fitPlane(const std::vector<Vec3d>& pts, const Vec3d& towards) {
  if (pts.size() < 3) return std::nullopt;
  Vec3d mean = Vec3d::Zero();
  for (const auto& p : pts) mean += p;
  mean /= static_cast<double>(pts.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const auto& p : pts) scatter += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter);
  if (eig.info() != Eigen::Success) return std::nullopt;
  Vec3d n = eig.eigenvectors().col(0);
  if (n.dot(towards) < 0) n = -n;
  return GroundPlane{n, n.dot(mean)};
}

bool withinLimits(const GroundPlane& p, const GroundPlane& prior, const GeometricTraversabilityConfig& config) {
  return tiltDeg(p.normal, prior.normal) <= config.refine_max_tilt_deg &&
         std::abs(p.offset_m - prior.offset_m) <= config.refine_max_shift_m;
}

void checkDepth(const cv::Mat& depth, const char* what) {
  require(!depth.empty() && depth.type() == CV_32FC1, "{}: depth type {} size {}x{}: expected non-empty CV_32FC1",
          what, depth.type(), depth.cols, depth.rows);
  for (int r = 0; r < depth.rows; ++r) {
    const float* row = depth.ptr<float>(r);
    for (int c = 0; c < depth.cols; ++c)
      require(std::isfinite(row[c]) && row[c] >= 0.f, "{}: depth {} at row {}, col {}: expected finite and >= 0",
              what, row[c], r, c);
  }
}

class GeometricTraversability final : public Traversability {
 public:
  GeometricTraversability(const GeometricTraversabilityConfig& config, const CameraConfig& camera,
                          const std::optional<Intrinsics>& intrinsics)
      : config_(config), camera_(camera), intrinsics_(intrinsics) {}
  cv::Mat traversable(const Observation& obs, const Segments& segments, const cv::Mat& depth) const override {
    validateObservation(obs, "geometric traversability");
    require(depth.size() == obs.rgb.size(), "geometric traversability: depth is {}x{}, rgb {}x{}: expected the same",
            depth.cols, depth.rows, obs.rgb.cols, obs.rgb.rows);
    if (intrinsics_) return geometricTraversable(depth, segments, *intrinsics_, camera_.height_m, config_);
    return geometricTraversable(depth, segments, camera_, config_);
  }

 private:
  GeometricTraversabilityConfig config_;
  CameraConfig camera_;
  std::optional<Intrinsics> intrinsics_;
};

}  // namespace

GroundPlane priorGroundPlane(double height_m, double pitch_deg) {
  const double t = pitch_deg * std::numbers::pi / 180.0;
  // World "down" in camera coordinates (x right, y down, z forward) after pitching down by t.
  return GroundPlane{Vec3d(0.0, std::cos(t), std::sin(t)), height_m};
}

cv::Mat floorMask(const cv::Mat& depth, const Intrinsics& intrinsics, const GroundPlane& plane, double tolerance_m,
                  double max_range_m) {
  require(depth.type() == CV_32FC1 && depth.cols == intrinsics.width && depth.rows == intrinsics.height,
          "floorMask: depth {}x{} type {}: expected CV_32FC1 {}x{}", depth.cols, depth.rows, depth.type(),
          intrinsics.width, intrinsics.height);
  const Rays rays(intrinsics);
  const Vec3d& n = plane.normal;
  cv::Mat out(depth.size(), CV_8UC1, cv::Scalar(0));
  for (int r = 0; r < depth.rows; ++r) {
    const float* d = depth.ptr<float>(r);
    auto* o = out.ptr<std::uint8_t>(r);
    const double ny = n.y() * rays.y[r] + n.z();
    for (int c = 0; c < depth.cols; ++c) {
      const double z = d[c];
      if (!(z > 0.0) || z > max_range_m) continue;
      const double height = z * (n.x() * rays.x[c] + ny);  // n · P
      o[c] = std::abs(height - plane.offset_m) <= tolerance_m ? 1 : 0;
    }
  }
  return out;
}

std::optional<GroundPlane> refineGroundPlane(const cv::Mat& depth, const Intrinsics& intrinsics,
                                             const GroundPlane& prior, const GeometricTraversabilityConfig& config) {
  const Rays rays(intrinsics);
  const double band = std::max(3.0 * config.tolerance_m, config.refine_max_shift_m + config.tolerance_m);
  std::vector<Vec3d> pts;
  for (int r = 0; r < depth.rows; r += kSampleStride) {
    const float* d = depth.ptr<float>(r);
    for (int c = 0; c < depth.cols; c += kSampleStride) {
      const double z = d[c];
      if (!(z > 0.0) || z > config.max_range_m) continue;
      const Vec3d p(z * rays.x[c], z * rays.y[r], z);
      if (std::abs(prior.normal.dot(p) - prior.offset_m) <= band) pts.push_back(p);
    }
  }
  if (static_cast<int>(pts.size()) < kMinPlanePoints) return std::nullopt;
  std::mt19937_64 rng(config.seed);
  std::uniform_int_distribution<std::size_t> pick(0, pts.size() - 1);
  std::optional<GroundPlane> best;
  std::size_t best_count = 0;
  // The prior itself is the first hypothesis, so refinement never does worse than it on inliers.
  for (int it = -1; it < config.ransac_iterations; ++it) {
    GroundPlane h = prior;
    if (it >= 0) {
      const Vec3d &a = pts[pick(rng)], &b = pts[pick(rng)], &c = pts[pick(rng)];
      Vec3d n = (b - a).cross(c - a);
      if (n.norm() < 1e-9) continue;
      n.normalize();
      if (n.dot(prior.normal) < 0) n = -n;
      h = GroundPlane{n, n.dot(a)};
      if (!withinLimits(h, prior, config)) continue;
    }
    std::size_t count = 0;
    for (const auto& p : pts) count += std::abs(h.normal.dot(p) - h.offset_m) <= config.tolerance_m;
    if (count > best_count) {
      best_count = count;
      best = h;
    }
  }
  if (!best || static_cast<int>(best_count) < kMinPlanePoints) return std::nullopt;
  std::vector<Vec3d> inliers;
  for (const auto& p : pts)
    if (std::abs(best->normal.dot(p) - best->offset_m) <= config.tolerance_m) inliers.push_back(p);
  const auto fitted = fitPlane(inliers, prior.normal);
  if (fitted && withinLimits(*fitted, prior, config)) return fitted;
  return best;
}

cv::Mat segmentMajority(const cv::Mat& mask, const cv::Mat& depth, const Segments& segments, double majority,
                        double mixed_band) {
  require(mask.type() == CV_8UC1 && depth.type() == CV_32FC1 && mask.size() == depth.size(),
          "segmentMajority: mask and depth must be CV_8UC1 / CV_32FC1 of one size");
  if (segments.empty()) return mask.clone();
  require(segments.width == mask.cols && segments.height == mask.rows,
          "segmentMajority: segments are {}x{}, depth {}x{}: expected the same size", segments.width,
          segments.height, mask.cols, mask.rows);
  const cv::Mat labels = segments.labelImage();
  const std::size_t n = segments.size();
  std::vector<int> valid(n, 0), floor(n, 0);
  for (int r = 0; r < mask.rows; ++r) {
    const int* l = labels.ptr<int>(r);
    const auto* m = mask.ptr<std::uint8_t>(r);
    const float* d = depth.ptr<float>(r);
    for (int c = 0; c < mask.cols; ++c) {
      if (l[c] < 0 || !(d[c] > 0.f)) continue;
      ++valid[l[c]];
      floor[l[c]] += m[c] != 0;
    }
  }
  cv::Mat out = mask.clone();
  for (int r = 0; r < mask.rows; ++r) {
    const int* l = labels.ptr<int>(r);
    auto* o = out.ptr<std::uint8_t>(r);
    for (int c = 0; c < mask.cols; ++c) {
      if (l[c] < 0 || valid[l[c]] == 0) continue;
      const double fraction = static_cast<double>(floor[l[c]]) / valid[l[c]];
      if (std::abs(fraction - majority) < mixed_band) continue;  // mixed segment: keep the per-pixel mask
      o[c] = fraction > majority ? 1 : 0;
    }
  }
  return out;
}

cv::Mat geometricTraversable(const cv::Mat& depth, const Segments& segments, const CameraConfig& camera,
                             const GeometricTraversabilityConfig& config) {
  CameraConfig physical = camera;
  physical.reference_intrinsics = false;
  return geometricTraversable(depth, segments, Intrinsics::fromConfig(physical), camera.height_m, config);
}

cv::Mat geometricTraversable(const cv::Mat& depth, const Segments& segments, const Intrinsics& k,
                             double camera_height_m, const GeometricTraversabilityConfig& config) {
  checkDepth(depth, "geometric traversability");
  require(depth.cols == k.width && depth.rows == k.height,
          "geometric traversability: depth is {}x{}, camera {}x{}: expected the camera's size", depth.cols,
          depth.rows, k.width, k.height);
  GroundPlane plane = priorGroundPlane(camera_height_m, config.camera_pitch_deg);
  if (config.refine_plane)
    if (const auto refined = refineGroundPlane(depth, k, plane, config)) plane = *refined;
  const cv::Mat mask = floorMask(depth, k, plane, config.tolerance_m, config.max_range_m);
  if (config.segment_majority <= 0.0 || segments.empty()) return mask;
  return segmentMajority(mask, depth, segments, config.segment_majority, config.segment_mixed_band);
}

std::unique_ptr<Traversability> makeGeometricTraversability(const GeometricTraversabilityConfig& config,
                                                            const CameraConfig& camera,
                                                            const std::optional<Intrinsics>& intrinsics) {
  config.validate();
  camera.validate();
  if (intrinsics)
    require(intrinsics->width == camera.width && intrinsics->height == camera.height,
            "geometric traversability: intrinsics are for {}x{}, the camera is {}x{}", intrinsics->width,
            intrinsics->height, camera.width, camera.height);
  return std::make_unique<GeometricTraversability>(config, camera, intrinsics);
}

}  // namespace tango::perception
