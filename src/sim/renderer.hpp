#pragma once
// CPU z-buffer rasterizer: RGB, planar metric depth and instance ids of a Scene from a
// pinhole camera, plus orthographic top-down views. Thread-safe for concurrent render
// calls on one Renderer (no mutable shared state; scratch buffers are per thread);
// output images can be reused through the `out` overload.
//
// Colours: procedural SurfaceTextures evaluated at the world point (tri-planar, see
// sim/texture.hpp), kVertexColor interpolates Scene::vertex_colors, kImage samples
// Scene::texture_images at the interpolated Scene::vertex_uvs (uv (0, 0) = top-left
// texel, v downwards, wrapping). Shading = ambient + diffuse * hemisphere light.
// Pixels that see nothing are black, depth 0, instance 0. Triangles are clipped at
// 1 cm in front of the camera.
//
// Cost: triangles are grouped into spatial clusters under a bounding volume hierarchy;
// a pinhole view visits it nearest first, skipping clusters outside the frustum, seen
// from behind (each cluster faces one way: a cone of its normals) or hidden behind what
// it has drawn (a coarse buffer of the farthest depth per 8x8 pixel tile), so a frame
// costs what the camera sees, not what the scene holds. The images do not
// depend on the culling: equal-depth pixels go to the same triangle either way.
#include <memory>

#include "core/camera.hpp"
#include "core/config_key.hpp"
#include "core/observation.hpp"
#include "sim/scene.hpp"

namespace tango::sim {

struct RenderConfig {
  double ambient = 0.35;        // ambient light fraction
  double diffuse = 0.65;        // Lambert fraction of a fixed sky light from above (view independent)
  bool cull_back_faces = true;  // skip triangles seen from behind (their winding is clockwise)
  bool cluster_culling = true;  // cull clusters of triangles (false: whole instances only; same images, slower)
  void validate(const ConfigKey& key = {}) const;  // tango::Error unless ambient, diffuse in [0, 1]
  template <class V>
  void visit(V&& v) {
    v("ambient", ambient, "ambient light fraction in [0, 1]");
    v("diffuse", diffuse, "Lambert light fraction in [0, 1]");
    v("cull_back_faces", cull_back_faces, "skip triangles seen from behind (off for meshes with mixed winding)");
    v("cluster_culling", cluster_culling,
      "cull clusters of triangles against the view (false: whole instances; same images, slower on large meshes)");
  }
};

class Renderer {
 public:
  // Keeps a reference: scene must outlive the renderer and must not change. tango::Error
  // if the scene or config is invalid.
  Renderer(const Scene& scene, RenderConfig config = {});
  ~Renderer();
  Renderer(Renderer&&) noexcept;

  // Renders the view of a camera `camera.height_m` above the agent base at `pose`.
  // depth: 0 where nothing is hit or beyond camera.max_depth_m; instances: 0 there.
  // tango::Error on an invalid camera or a non-finite pose.
  Observation render(const Pose& pose, const CameraConfig& camera) const;
  void render(const Pose& pose, const CameraConfig& camera, Observation& out) const;

  // Orthographic view from above of the world box [x_min, x_max] × [z_min, z_max]
  // (rows = +z downwards, cols = +x), `metres_per_pixel` per pixel, geometry with
  // y <= max_height_m only (cuts ceilings). rgb + instance ids; depth = height (m) of
  // the surface seen, 0 where nothing. tango::Error on an empty box, non-positive
  // resolution or an image over 8192 pixels per side.
  Observation renderTopDown(double x_min, double z_min, double x_max, double z_max, double metres_per_pixel,
                            double max_height_m) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tango::sim
