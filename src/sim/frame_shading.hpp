#pragma once
// The renderer's shading pass for pinhole views (internal to sim; tested through
// sim::Renderer): each pixel is shaded once from the world point it sees, span by span.
// A span is a run of one row over one triangle, or, for procedural textures, over the
// triangles of one shade group (render_scene.hpp: equal instance and texture plane), whose
// pixels then differ only in their shade (dense meshes: a triangle every few pixels).
#include <cstdint>

#include "core/observation.hpp"
#include "sim/raster.hpp"
#include "sim/render_scene.hpp"

namespace tango::sim::raster {

// What rasterizing left per pixel, row-major over the view's image.
struct RasterBuffers {
  const float* key;          // PerspectiveView::kEmptyKey: nothing seen
  const std::int32_t* tri;   // triangle seen, as triOfValue reads it (where key is not empty)
  const std::int32_t* cls;   // its Tri::shade_class, or -1 (shaded on its own)
};

// The triangle a rasterized value names: a rank, offset by the triangle count for the
// instances a pinhole view draws after the occluders.
inline const Tri& triOfValue(const RenderScene& rs, std::int32_t value) {
  const auto n = static_cast<std::int32_t>(rs.tris.size());
  return rs.byRank(static_cast<std::uint32_t>(value >= n ? value - n : value));
}

// Shades the view's image into out.rgb, out.depth, out.instances (continuous, of the view's
// size, CV_8UC3 / CV_32FC1 / CV_32SC1). Depth beyond max_depth (and what sees nothing)
// reads 0, its instance 0. cull_back_faces: RenderConfig's (false: two-sided shading).
void shadeFrame(const RenderScene& rs, bool cull_back_faces, const PerspectiveView& view, const RasterBuffers& buffers,
                float max_depth, Observation& out);

}  // namespace tango::sim::raster
