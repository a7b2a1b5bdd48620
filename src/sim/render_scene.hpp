#pragma once
// The renderer's copy of a Scene (internal to sim; tested through sim::Renderer): per
// triangle its plane, shading and appearance data, grouped per instance into small
// clusters of at most kClusterTriangles triangles that face one way (the dominant axis
// and sign of their normals) and lie close together, each with its own copy of its
// vertices and a cone bounding its normals, and a bounding volume hierarchy over all
// clusters. A view walks the hierarchy and rasterizes
// the clusters it can see, so its cost follows what is visible, not the scene's size.
//
// Ranks: triangle k of the scene's instance-by-instance order (instances by id, their
// triangles in scene order, degenerate ones skipped) has rank k. Rasterizing by rank
// (raster::fillConvexRanked) makes the image independent of the order clusters are
// drawn in; it equals drawing instance by instance, triangle by triangle.
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <vector>

#include "core/geometry.hpp"
#include "sim/scene.hpp"
#include "sim/texture.hpp"

namespace tango::sim::raster {

constexpr std::uint32_t kClusterTriangles = 128;  // most triangles per cluster

struct Tri {  // what rasterizing reads first, then what shading reads
  std::array<std::uint32_t, 3> v{};  // into RenderScene::verts
  Vec3f n;                           // world unit normal of the front face
  float d = 0;                       // n · p on the plane
  std::uint32_t rank = 0;            // position in the instance-by-instance order
  std::int32_t shade_class = -1;     // procedural triangles: equal for equal (inst, axis, shade_front); else -1
  std::uint32_t inst = 0;            // into RenderScene::insts
  std::uint32_t attr = kNoAttr;      // into RenderScene::attrs (vertex colours / uvs)
  float shade_front = 1, shade_back = 1;
  std::uint8_t axis = 1;             // dominant normal axis: texture plane
  static constexpr std::uint32_t kNoAttr = 0xffffffffU;
};

// Barycentric and attribute data of a triangle whose instance uses vertex attributes.
struct Attr {
  Vec3f a, d1, d2;  // barycentrics of p: b1 = d1·(p - a), b2 = d2·(p - a)
  std::array<Vec3f, 3> color;
  std::array<Vec2f, 3> uv;
  const cv::Mat* image = nullptr;  // texture sampled at the uvs; nullptr: vertex colours
};

struct Inst {
  // Its clusters, triangles and vertices are contiguous: [begin, end) of each array.
  std::uint32_t cluster_begin = 0, cluster_end = 0, tri_begin = 0, tri_end = 0, vert_begin = 0, vert_end = 0;
  std::uint32_t rank_begin = 0;  // ranks of its triangles: rank_begin + [0, tri_end - tri_begin)
  Eigen::AlignedBox3f box;
  std::int32_t id = 0;
  PreparedTexture tex;
};

struct Cluster {
  std::uint32_t tri_begin = 0, tri_end = 0, vert_begin = 0, vert_end = 0;  // into tris, verts
  std::uint32_t inst = 0;
  Eigen::AlignedBox3f box;
  // Normal cone: every triangle's front normal is within angle a of `cone_axis`,
  // cone_sin = sin(a) (>= 1: no cone, the normals spread over a hemisphere or more).
  Vec3f cone_axis = Vec3f::Zero();
  float cone_sin = 2.0f;
  // True when the viewer at `eye` sees the back of every triangle (conservatively).
  bool backFacing(const Vec3f& eye) const;
};

// What shading needs of a procedural triangle (front side), shared by the triangles of a
// class, so that shading a pixel needs no triangle lookup. A shading span may cross the
// classes of one group (equal inst and axis), shading pixel by pixel; a group's classes
// are the numbers [group_begin, group_end).
struct ShadeClass {
  std::uint32_t inst = 0;        // into RenderScene::insts
  std::int32_t group_begin = 0;  // its group's classes
  std::int32_t group_end = 0;
  float shade = 1;               // Tri::shade_front
  std::uint8_t axis = 1;         // Tri::axis
  bool sameGroup(std::int32_t shade_class) const { return shade_class >= group_begin && shade_class < group_end; }
};

struct BvhNode {
  Eigen::AlignedBox3f box;
  std::uint32_t left = 0, right = 0;  // children of an inner node
  std::int32_t cluster = -1;          // a leaf's cluster; -1 for inner nodes
};

struct RenderScene {
  std::vector<Vec3f> verts;
  std::vector<Tri> tris;  // cluster by cluster
  std::vector<Attr> attrs;
  std::vector<Inst> insts;
  std::vector<Cluster> clusters;
  std::vector<BvhNode> bvh;               // node 0 is the root; empty for an empty scene
  std::vector<std::uint32_t> tri_of_rank;  // rank → index into tris
  std::vector<ShadeClass> shade_classes;  // by Tri::shade_class
  std::uint32_t max_cluster_verts = 0;     // the most vertices of one cluster

  // Shading: ambient + diffuse * (0.6 + 0.4 n·light) of a fixed sky light.
  RenderScene(const Scene& scene, float ambient, float diffuse);

  const Tri& byRank(std::uint32_t rank) const { return tris[tri_of_rank[rank]]; }
  // Colour (RGB 0..255, shaded) of triangle t at world point p, seen from its front or back.
  std::array<float, 3> color(const Tri& t, const Vec3f& p, bool front) const;
};

// Reorders `items` (indices into `centroids`) into runs of at most `max_size` items that
// are close in space, by median splits along the longest axis of their centroids' box;
// returns the run boundaries (0, ..., items.size()). Deterministic.
std::vector<std::uint32_t> splitSpatially(std::vector<std::uint32_t>& items, const std::vector<Vec3f>& centroids,
                                          std::uint32_t max_size);

// Binary hierarchy over `boxes` (one leaf per box, leaf cluster = box index), by median
// splits of the box centres along the longest axis. Node 0 is the root.
std::vector<BvhNode> buildBvh(const std::vector<Eigen::AlignedBox3f>& boxes);

}  // namespace tango::sim::raster
