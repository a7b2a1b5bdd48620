#pragma once
// CPU z-buffer rasterizer: RGB, planar metric depth and instance ids of a Scene from a
// pinhole camera, plus orthographic top-down views. Thread-safe for concurrent render
// calls on one Renderer (no mutable shared state); per-call buffers can be reused
// through the `out` overload.
#include <memory>

#include "core/camera.hpp"
#include "core/observation.hpp"
#include "sim/scene.hpp"

namespace tango::sim {

struct RenderConfig {
  double ambient = 0.35;        // ambient light fraction
  double diffuse = 0.65;        // Lambert fraction (headlight along the view ray + sky)
  void validate() const;
  template <class V>
  void visit(V&& v) {
    v("ambient", ambient, "ambient light fraction in [0, 1]");
    v("diffuse", diffuse, "Lambert light fraction in [0, 1]");
  }
};

class Renderer {
 public:
  Renderer(const Scene& scene, RenderConfig config = {});  // keeps a reference: scene must outlive it
  ~Renderer();
  Renderer(Renderer&&) noexcept;

  // Renders the view of a camera `camera.height_m` above the agent base at `pose`.
  // depth: 0 where nothing is hit or beyond camera.max_depth_m; instances: 0 there.
  Observation render(const Pose& pose, const CameraConfig& camera) const;
  void render(const Pose& pose, const CameraConfig& camera, Observation& out) const;

  // Orthographic view from above of the world box [x_min, x_max] × [z_min, z_max]
  // (rows = +z downwards, cols = +x), `metres_per_pixel` per pixel, geometry with
  // y <= max_height_m only (cuts ceilings). rgb + instance ids; depth = height (m).
  Observation renderTopDown(double x_min, double z_min, double x_max, double z_max, double metres_per_pixel,
                            double max_height_m) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tango::sim
