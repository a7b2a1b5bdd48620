#pragma once
// Pinhole camera model shared by the renderer, perception and controllers.
// Pixel (row r, col c) has image coordinates u = c, v = r (its centre), so a ray is
// K^-1 [c, r, 1]^T and a planar depth d gives the camera point d * K^-1 [c, r, 1]^T.
#include "core/config.hpp"
#include "core/config_key.hpp"
#include "core/geometry.hpp"

namespace tango {

struct CameraConfig {
  double hfov_deg = 120.0;         // horizontal field of view
  int width = 320;                 // pixels
  int height = 240;                // pixels
  double height_m = 0.4;           // optical centre above the agent base (robot camera)
  double max_depth_m = 10.0;       // depth beyond this reads 0 (no hit)
  bool reference_intrinsics = false;  // reference quirk (docs/reference.md §0): fy from hfov, cx = W/2, cy = H/2

  void validate(const ConfigKey& key = {}) const;  // throws tango::Error naming the bad field
  template <class V>
  void visit(V&& v) {
    v("hfov_deg", hfov_deg, "horizontal field of view, degrees");
    v("width", width, "image width, pixels");
    v("height", height, "image height, pixels");
    v("height_m", height_m, "camera height above the agent base, metres");
    v("max_depth_m", max_depth_m, "depth range; farther surfaces read 0");
    v("reference_intrinsics", reference_intrinsics,
      "reproduce the reference's intrinsics (fy from hfov, cx = W/2)");
  }
};

struct Intrinsics {
  double fx = 0, fy = 0, cx = 0, cy = 0;
  int width = 0, height = 0;

  // Square pixels (fy = fx), principal point at the image centre ((W-1)/2, (H-1)/2),
  // unless config.reference_intrinsics (docs/reference.md §0).
  static Intrinsics fromConfig(const CameraConfig& config);

  // Camera-frame point of pixel (col u, row v) at planar depth d (metres).
  Vec3d unproject(double u, double v, double depth_m) const {
    return {depth_m * (u - cx) / fx, depth_m * (v - cy) / fy, depth_m};
  }
  // Image coordinates (u, v) of a camera-frame point with z > 0.
  Vec2d project(const Vec3d& p) const { return {fx * p.x() / p.z() + cx, fy * p.y() / p.z() + cy}; }
};

}  // namespace tango
