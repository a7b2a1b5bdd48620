#include "sim/hm3d_scene.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "sim/hm3d_semantic.hpp"
#include "sim/mesh_loader.hpp"
#include "sim/surface_transfer.hpp"

namespace tango::sim {

Scene importHm3dScene(const std::filesystem::path& render_mesh, const std::filesystem::path& semantic_mesh,
                      const std::filesystem::path& semantic_txt, const MeshImportOptions& options) {
  const Scene semantic = importHm3dSemantic(semantic_mesh, semantic_txt, options);
  detail::LoadedMesh render = detail::loadMeshFile(render_mesh, options);

  Scene scene;
  scene.source = render_mesh.string();
  const std::vector<std::uint32_t> part_of_triangle = detail::appendMeshGeometry(scene, render);
  require(!scene.triangles.empty(), "HM3D render mesh '{}' contains no triangles", render_mesh.string());
  scene.texture_images = std::move(render.textures);
  scene.triangle_texture.reserve(part_of_triangle.size());
  for (std::uint32_t k : part_of_triangle) scene.triangle_texture.push_back(render.parts[k].texture);

  // As the semantic importer's catch-all (colours not in the table): the largest table id + 1.
  std::uint32_t unknown_id = 0;
  for (const auto& object : readHm3dSemanticTable(semantic_txt)) unknown_id = std::max(unknown_id, object.id + 1);
  std::vector<Vec3f> centroids(scene.triangles.size());
  for (std::size_t t = 0; t < scene.triangles.size(); ++t) {
    const auto& tri = scene.triangles[t];
    centroids[t] = (scene.vertices[tri[0]] + scene.vertices[tri[1]] + scene.vertices[tri[2]]) / 3.0f;
  }
  scene.triangle_instance =
      nearestSurfaceInstances(semantic, centroids, options.semantic_max_distance_m, unknown_id);

  const bool textured = !scene.texture_images.empty();
  std::vector<std::uint32_t> used(scene.triangle_instance);
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  for (std::uint32_t id : used) {
    Instance inst;
    if (const Instance* src = semantic.instance(id)) {
      inst = *src;
    } else {
      inst.id = id;
      inst.name = inst.category = "unknown";
    }
    // Appearance comes from the render mesh, per triangle.
    inst.texture = SurfaceTexture{};
    inst.texture.kind = textured ? SurfaceTexture::Kind::kImage : SurfaceTexture::Kind::kVertexColor;
    inst.texture.image = textured ? 0 : -1;
    scene.instances.push_back(std::move(inst));
  }
  scene.updateBounds();
  scene.validate();
  return scene;
}

}  // namespace tango::sim
