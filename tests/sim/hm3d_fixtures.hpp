#pragma once
// HM3D-layout scene folders made from a tango Scene, as HM3D ships them:
//   <dir>/<id>.glb            render mesh: the scene subdivided (a different triangulation),
//                             textured by two embedded JPEG noise images, planar uvs
//   <dir>/<id>.semantic.glb   semantic mesh: the scene's own triangles, COLOR_0 = object colour
//   <dir>/<id>.semantic.txt   "HM3D Semantic Annotations", then id,RRGGBB,"raw name",region
// Object ids are the scene's instance ids; raw names are HM3D's for some categories
// ("couch", "tv", "potted plant"), so the import must map them back.
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "sim/glb_writer.hpp"
#include "sim/scene_builder.hpp"
#include "sim/scene.hpp"
#include "sim/scene_subdivide.hpp"

namespace tango::test {

// The semantic colour of an object id: a bijection of 24-bit ids, so colours are unique.
inline std::uint32_t hm3dColorOf(std::uint32_t id) { return (id * 2654435761u) & 0xFFFFFFu; }

// HM3D's raw name of a tango category, where they differ.
inline std::string hm3dRawName(const std::string& category) {
  if (category == "sofa") return "couch";
  if (category == "tv_monitor") return "tv";
  if (category == "plant") return "potted plant";
  return category;
}

inline std::string noiseJpeg(int seed, int side = 128) {
  cv::Mat img(side, side, CV_8UC3);
  cv::RNG rng(static_cast<std::uint64_t>(seed) + 1);
  rng.fill(img, cv::RNG::UNIFORM, 40, 230);
  std::vector<unsigned char> bytes;
  cv::imencode(".jpg", img, bytes);
  return std::string(bytes.begin(), bytes.end());
}

// Writes the three files of scene `id` into `dir` (created); render triangles have edges of
// at most `render_max_edge_m`, or are `render_geometry`'s when given (the same surfaces
// triangulated otherwise). Returns the render mesh path.
inline std::filesystem::path writeSceneAsHm3d(const sim::Scene& scene, const std::filesystem::path& dir,
                                              const std::string& id, double render_max_edge_m = 1.0,
                                              const sim::Scene* render_geometry = nullptr) {
  std::filesystem::create_directories(dir);
  const sim::Scene dense = render_geometry ? *render_geometry : sim::subdivideScene(scene, render_max_edge_m);
  // Render mesh: two parts (alternate triangles), one texture each, no shared vertices.
  std::vector<GlbMesh> render(2);
  for (int k = 0; k < 2; ++k) render[k].name = fmt::format("render_{}", k), render[k].image = k;
  for (std::size_t t = 0; t < dense.triangles.size(); ++t) {
    GlbMesh& m = render[t % 2];
    const auto& tri = dense.triangles[t];
    const Vec3f n = (dense.vertices[tri[1]] - dense.vertices[tri[0]]).cross(dense.vertices[tri[2]] - dense.vertices[tri[0]]);
    int axis = 0;
    n.cwiseAbs().maxCoeff(&axis);
    for (auto v : tri) {
      const Vec3f& p = dense.vertices[v];
      m.indices.push_back(static_cast<std::uint32_t>(m.positions.size()));
      m.positions.push_back({p.x(), p.y(), p.z()});
      const float s = axis == 0 ? p.z() : p.x(), u = axis == 1 ? p.z() : p.y();
      m.uvs.push_back({0.25f * s, 0.25f * u});
    }
  }
  writeGlb(dir / (id + ".glb"), render, {{noiseJpeg(1), "image/jpeg"}, {noiseJpeg(2), "image/jpeg"}});
  // Semantic mesh: the original triangles, coloured per object.
  GlbMesh semantic;
  semantic.name = "semantic";
  for (std::size_t t = 0; t < scene.triangles.size(); ++t) {
    const std::uint32_t rgb = hm3dColorOf(scene.triangle_instance[t]);
    for (auto v : scene.triangles[t]) {
      const Vec3f& p = scene.vertices[v];
      semantic.indices.push_back(static_cast<std::uint32_t>(semantic.positions.size()));
      semantic.positions.push_back({p.x(), p.y(), p.z()});
      semantic.colors.push_back({((rgb >> 16) & 255) / 255.0f, ((rgb >> 8) & 255) / 255.0f, (rgb & 255) / 255.0f});
    }
  }
  writeGlb(dir / (id + ".semantic.glb"), {semantic});
  std::ofstream table(dir / (id + ".semantic.txt"));
  table << "HM3D Semantic Annotations\n";
  for (const auto& inst : scene.instances)
    table << fmt::format("{},{:06X},\"{}\",{}\n", inst.id, hm3dColorOf(inst.id), hm3dRawName(inst.category), 0);
  return dir / (id + ".glb");
}

// A stand-in for an HM3D scene an episode was recorded in: a floor slab (semantic id
// goal_id + 1) covering the teach poses with `margin_m` to spare, and the goal object (id
// goal_id, a 0.5 x 0.8 x 0.5 m box of `category`) 1 m in front of the last teach pose.
inline sim::Scene standInScene(const std::vector<Pose>& poses, std::uint32_t goal_id, const std::string& category,
                               double margin_m = 3.0) {
  Eigen::AlignedBox3d box;
  for (const Pose& p : poses) box.extend(p.position);
  const auto floor_y = static_cast<float>(box.min().y());
  const Pose& last = poses.back();
  const Vec3d ahead = last.position + Vec3d(-std::sin(last.yaw_rad), 0.0, -std::cos(last.yaw_rad));
  sim::SceneBuilder b("stand-in");
  const auto goal = b.addInstance(category), floor = b.addInstance("floor");
  const auto m = static_cast<float>(margin_m);
  b.addBox(floor, {static_cast<float>(box.min().x()) - m, floor_y - 0.1f, static_cast<float>(box.min().z()) - m},
           {static_cast<float>(box.max().x()) + m, floor_y, static_cast<float>(box.max().z()) + m});
  b.addBox(goal, Vec3f(static_cast<float>(ahead.x()) - 0.25f, floor_y, static_cast<float>(ahead.z()) - 0.25f),
           Vec3f(static_cast<float>(ahead.x()) + 0.25f, floor_y + 0.8f, static_cast<float>(ahead.z()) + 0.25f),
           sim::BoxFaces::kNoBottom);
  sim::Scene scene = b.build();
  // Builder ids are 1 (goal), 2 (floor): renumber to the episode's.
  for (auto& id : scene.triangle_instance) id = id == goal ? goal_id : goal_id + 1;
  scene.instances[0].id = goal_id;
  scene.instances[1].id = goal_id + 1;
  scene.updateBounds();
  return scene;
}

}  // namespace tango::test
