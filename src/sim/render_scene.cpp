#include "sim/render_scene.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <tuple>

namespace tango::sim::raster {
namespace {

int longestAxis(const Eigen::AlignedBox3f& box) {
  int axis = 0;
  box.sizes().maxCoeff(&axis);
  return axis;
}

// Median split of items[lo, hi) by `key` along the longest axis of their keys' box, ties by
// item value so the result never depends on the sort implementation.
template <class KeyOf, class Leaf>
void splitRange(std::vector<std::uint32_t>& items, std::size_t lo, std::size_t hi, std::uint32_t max_size,
                const KeyOf& key_of, const Leaf& leaf) {
  if (hi - lo <= max_size) {
    leaf(lo, hi);
    return;
  }
  Eigen::AlignedBox3f box;
  for (std::size_t i = lo; i < hi; ++i) box.extend(key_of(items[i]));
  const int axis = longestAxis(box);
  const std::size_t mid = lo + (hi - lo) / 2;
  std::nth_element(items.begin() + static_cast<std::ptrdiff_t>(lo), items.begin() + static_cast<std::ptrdiff_t>(mid),
                   items.begin() + static_cast<std::ptrdiff_t>(hi), [&](std::uint32_t a, std::uint32_t b) {
                     const float ka = key_of(a)[axis], kb = key_of(b)[axis];
                     return ka != kb ? ka < kb : a < b;
                   });
  splitRange(items, lo, mid, max_size, key_of, leaf);
  splitRange(items, mid, hi, max_size, key_of, leaf);
}

// The narrowest cone around the mean normal that holds every triangle's normal.
void setNormalCone(Cluster& cluster, const std::vector<Tri>& tris) {
  Vec3f sum = Vec3f::Zero();
  for (auto t = cluster.tri_begin; t < cluster.tri_end; ++t) sum += tris[t].n;
  if (!(sum.norm() > 1e-6f)) return;
  cluster.cone_axis = sum.normalized();
  float cos_min = 1.0f;
  for (auto t = cluster.tri_begin; t < cluster.tri_end; ++t) cos_min = std::min(cos_min, tris[t].n.dot(cluster.cone_axis));
  if (cos_min <= 0.0f) return;  // a hemisphere or wider: never wholly back-facing
  cluster.cone_sin = std::sqrt(std::max(0.0f, 1.0f - cos_min * cos_min)) + 1e-4f;  // slack for rounding
}

}  // namespace

bool Cluster::backFacing(const Vec3f& eye) const {
  // For p in the box (centre c, radius r) and n in the cone: n·(eye - p) < 0 when
  // axis·(eye - c) + r < -(|eye - c| + r) sin(a), with a few millimetres to spare.
  if (cone_sin >= 1.0f) return false;
  const Vec3f c = box.center();
  const float r = 0.5f * box.sizes().norm() + 1e-3f;
  const Vec3f v = eye - c;
  return cone_axis.dot(v) + r < -(v.norm() + r) * cone_sin;
}

std::vector<std::uint32_t> splitSpatially(std::vector<std::uint32_t>& items, const std::vector<Vec3f>& centroids,
                                          std::uint32_t max_size) {
  std::vector<std::uint32_t> bounds{0};
  if (items.empty()) return bounds;
  splitRange(items, 0, items.size(), std::max<std::uint32_t>(1, max_size),
             [&](std::uint32_t i) -> const Vec3f& { return centroids[i]; },
             [&](std::size_t, std::size_t hi) { bounds.push_back(static_cast<std::uint32_t>(hi)); });
  return bounds;
}

std::vector<BvhNode> buildBvh(const std::vector<Eigen::AlignedBox3f>& boxes) {
  std::vector<BvhNode> nodes;
  if (boxes.empty()) return nodes;
  std::vector<Vec3f> centres(boxes.size());
  for (std::size_t i = 0; i < boxes.size(); ++i) centres[i] = boxes[i].center();
  std::vector<std::uint32_t> items(boxes.size());
  std::iota(items.begin(), items.end(), 0u);
  // Leaves in spatial order; then inner nodes bottom-up over consecutive leaf ranges, so
  // each inner node's children are the two halves of its range.
  const std::vector<std::uint32_t> leaf_bounds = splitSpatially(items, centres, 1);
  nodes.reserve(2 * boxes.size());
  struct Build {
    const std::vector<Eigen::AlignedBox3f>& boxes;
    const std::vector<std::uint32_t>& items;
    std::vector<BvhNode>& nodes;
    std::uint32_t node(std::size_t lo, std::size_t hi) {
      const auto index = static_cast<std::uint32_t>(nodes.size());
      nodes.emplace_back();
      if (hi - lo == 1) {
        nodes[index].box = boxes[items[lo]];
        nodes[index].cluster = static_cast<std::int32_t>(items[lo]);
        return index;
      }
      const std::size_t mid = lo + (hi - lo) / 2;  // the same halves splitSpatially made
      const std::uint32_t left = node(lo, mid), right = node(mid, hi);
      nodes[index].left = left;
      nodes[index].right = right;
      nodes[index].box = nodes[left].box.merged(nodes[right].box);
      return index;
    }
  };
  Build{boxes, items, nodes}.node(0, items.size());
  return nodes;
}

RenderScene::RenderScene(const Scene& s, float ambient, float diffuse) {
  const Vec3f light = Vec3f(0.35f, 0.85f, 0.4f).normalized();
  // Hemisphere light: surfaces facing the sky are brightest, walls differ by orientation.
  auto shade = [&](const Vec3f& n) { return ambient + diffuse * (0.6f + 0.4f * n.dot(light)); };
  std::vector<std::vector<std::uint32_t>> by_inst(s.instances.size());
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    const auto* inst = s.instance(s.triangle_instance[t]);
    by_inst[static_cast<std::size_t>(inst - s.instances.data())].push_back(static_cast<std::uint32_t>(t));
  }
  std::vector<std::uint32_t> local(s.vertices.size(), 0);
  std::vector<std::uint32_t> stamp(s.vertices.size(), 0xffffffffU);
  std::vector<Vec3f> centroids(s.triangles.size());
  std::uint32_t next_rank = 0;
  for (std::size_t i = 0; i < s.instances.size(); ++i) {
    const Instance& src = s.instances[i];
    Inst inst;
    inst.id = static_cast<std::int32_t>(src.id);
    inst.tex = prepareTexture(src.texture);
    inst.cluster_begin = static_cast<std::uint32_t>(clusters.size());
    inst.tri_begin = static_cast<std::uint32_t>(tris.size());
    inst.vert_begin = static_cast<std::uint32_t>(verts.size());
    inst.rank_begin = next_rank;
    const bool needs_attr = src.texture.kind == SurfaceTexture::Kind::kVertexColor ||
                            src.texture.kind == SurfaceTexture::Kind::kImage;
    // Ranks in scene order over the instance's non-degenerate triangles.
    std::vector<std::uint32_t> kept;
    std::vector<std::uint32_t> rank_of;  // per kept triangle
    for (std::uint32_t t : by_inst[i]) {
      const auto& idx = s.triangles[t];
      const Vec3f a = s.vertices[idx[0]], b = s.vertices[idx[1]], c = s.vertices[idx[2]];
      if (!((b - a).cross(c - a).norm() > 1e-12f)) continue;  // degenerate: never visible
      centroids[t] = (a + b + c) / 3.0f;
      kept.push_back(t);
      rank_of.push_back(next_rank++);
    }
    // Clusters face one way (six groups by the normal's dominant axis and sign), so that a
    // cluster seen from behind is culled whole; within a group, spatial runs.
    std::vector<Vec3f> kept_centroids(kept.size());
    std::array<std::vector<std::uint32_t>, 6> facing;
    for (std::size_t k = 0; k < kept.size(); ++k) {
      kept_centroids[k] = centroids[kept[k]];
      const auto& idx = s.triangles[kept[k]];
      const Vec3f n = (s.vertices[idx[1]] - s.vertices[idx[0]]).cross(s.vertices[idx[2]] - s.vertices[idx[0]]);
      int axis = 0;
      n.cwiseAbs().maxCoeff(&axis);
      facing[static_cast<std::size_t>(2 * axis + (n[axis] < 0.0f ? 1 : 0))].push_back(static_cast<std::uint32_t>(k));
    }
    std::vector<std::uint32_t> order, runs{0};
    for (auto& group : facing) {
      const std::vector<std::uint32_t> group_runs = splitSpatially(group, kept_centroids, kClusterTriangles);
      for (std::size_t r = 1; r < group_runs.size(); ++r) runs.push_back(static_cast<std::uint32_t>(order.size()) + group_runs[r]);
      order.insert(order.end(), group.begin(), group.end());
    }
    for (std::size_t run = 0; run + 1 < runs.size(); ++run) {
      Cluster cluster;
      cluster.inst = static_cast<std::uint32_t>(insts.size());
      cluster.tri_begin = static_cast<std::uint32_t>(tris.size());
      cluster.vert_begin = static_cast<std::uint32_t>(verts.size());
      const auto stamp_id = static_cast<std::uint32_t>(clusters.size());
      for (std::uint32_t k = runs[run]; k < runs[run + 1]; ++k) {
        const std::uint32_t t = kept[order[k]];
        const auto& idx = s.triangles[t];
        const Vec3f a = s.vertices[idx[0]], b = s.vertices[idx[1]], cc = s.vertices[idx[2]];
        const Vec3f cross = (b - a).cross(cc - a);
        Tri tri;
        for (int j = 0; j < 3; ++j) {
          if (stamp[idx[j]] != stamp_id) {
            stamp[idx[j]] = stamp_id;
            local[idx[j]] = static_cast<std::uint32_t>(verts.size());
            verts.push_back(s.vertices[idx[j]]);
            cluster.box.extend(s.vertices[idx[j]]);
          }
          tri.v[j] = local[idx[j]];
        }
        tri.n = cross.normalized();
        tri.d = tri.n.dot(a);
        tri.inst = cluster.inst;
        tri.rank = rank_of[order[k]];
        tri.shade_front = shade(tri.n);
        tri.shade_back = shade(-tri.n);
        tri.n.cwiseAbs().maxCoeff(&tri.axis);
        if (needs_attr) {
          Attr at;
          const Vec3f e1 = b - a, e2 = cc - a;
          const float e11 = e1.dot(e1), e12 = e1.dot(e2), e22 = e2.dot(e2), det = e11 * e22 - e12 * e12;
          at.a = a;
          at.d1 = (e22 * e1 - e12 * e2) / det;
          at.d2 = (e11 * e2 - e12 * e1) / det;
          for (int j = 0; j < 3; ++j) {
            if (!s.vertex_colors.empty())
              for (int ch = 0; ch < 3; ++ch) at.color[j][ch] = s.vertex_colors[idx[j]][ch];
            else
              at.color[j] = Vec3f(src.texture.base[0], src.texture.base[1], src.texture.base[2]);
            at.uv[j] = s.vertex_uvs.empty() ? Vec2f::Zero() : s.vertex_uvs[idx[j]];
          }
          const int image = !s.triangle_texture.empty()                    ? s.triangle_texture[t]
                            : src.texture.kind == SurfaceTexture::Kind::kImage ? src.texture.image
                                                                               : -1;
          at.image = image >= 0 ? &s.texture_images[static_cast<std::size_t>(image)] : nullptr;
          tri.attr = static_cast<std::uint32_t>(attrs.size());
          attrs.push_back(at);
        }
        tris.push_back(tri);
      }
      cluster.tri_end = static_cast<std::uint32_t>(tris.size());
      cluster.vert_end = static_cast<std::uint32_t>(verts.size());
      setNormalCone(cluster, tris);
      max_cluster_verts = std::max(max_cluster_verts, cluster.vert_end - cluster.vert_begin);
      inst.box.extend(cluster.box);
      clusters.push_back(cluster);
    }
    inst.cluster_end = static_cast<std::uint32_t>(clusters.size());
    inst.tri_end = static_cast<std::uint32_t>(tris.size());
    inst.vert_end = static_cast<std::uint32_t>(verts.size());
    insts.push_back(std::move(inst));
  }
  // Procedural triangles that shade alike share a class. Classes are numbered in (inst,
  // axis, shade) order, so those of a group (inst, axis) are one range of numbers.
  using ClassMap = std::map<std::tuple<std::uint32_t, std::uint8_t, float>, std::int32_t>;
  ClassMap classes;
  std::vector<ClassMap::iterator> class_of(tris.size(), classes.end());  // per procedural triangle
  for (std::size_t t = 0; t < tris.size(); ++t)
    if (tris[t].attr == Tri::kNoAttr)
      class_of[t] = classes.emplace(std::make_tuple(tris[t].inst, tris[t].axis, tris[t].shade_front), 0).first;
  for (auto& [k, number] : classes) {
    const auto [inst_index, axis, shade] = k;
    number = static_cast<std::int32_t>(shade_classes.size());
    const bool same_group = !shade_classes.empty() && shade_classes.back().inst == inst_index &&
                            shade_classes.back().axis == axis;
    shade_classes.push_back(ShadeClass{inst_index, same_group ? shade_classes.back().group_begin : number, 0, shade, axis});
  }
  for (std::size_t c = shade_classes.size(); c-- > 0;) {  // group ends, from each group's last class
    const bool last = c + 1 == shade_classes.size() || shade_classes[c + 1].group_begin != shade_classes[c].group_begin;
    shade_classes[c].group_end = last ? static_cast<std::int32_t>(c + 1) : shade_classes[c + 1].group_end;
  }
  for (std::size_t t = 0; t < tris.size(); ++t)
    if (class_of[t] != classes.end()) tris[t].shade_class = class_of[t]->second;
  tri_of_rank.resize(tris.size());
  for (std::size_t t = 0; t < tris.size(); ++t) tri_of_rank[tris[t].rank] = static_cast<std::uint32_t>(t);
  std::vector<Eigen::AlignedBox3f> boxes(clusters.size());
  for (std::size_t c = 0; c < clusters.size(); ++c) boxes[c] = clusters[c].box;
  bvh = buildBvh(boxes);
}

std::array<float, 3> RenderScene::color(const Tri& t, const Vec3f& p, bool front) const {
  std::array<float, 3> rgb;
  if (t.attr != Tri::kNoAttr) {
    const Attr& at = attrs[t.attr];
    const Vec3f w = p - at.a;
    const float b1 = at.d1.dot(w), b2 = at.d2.dot(w), b0 = 1.0f - b1 - b2;
    if (at.image) {
      const Vec2f uv = b0 * at.uv[0] + b1 * at.uv[1] + b2 * at.uv[2];
      const cv::Mat& img = *at.image;
      const float fu = uv.x() - std::floor(uv.x()), fv = uv.y() - std::floor(uv.y());
      const int c = std::min(img.cols - 1, static_cast<int>(fu * static_cast<float>(img.cols)));
      const int r = std::min(img.rows - 1, static_cast<int>(fv * static_cast<float>(img.rows)));
      const auto* px = img.ptr<std::uint8_t>(r) + 3 * c;
      rgb = {static_cast<float>(px[0]), static_cast<float>(px[1]), static_cast<float>(px[2])};
    } else {
      const Vec3f c = b0 * at.color[0] + b1 * at.color[1] + b2 * at.color[2];
      rgb = {c.x(), c.y(), c.z()};
    }
  } else {
    float s, u;
    if (t.axis == 0) {
      s = p.z(), u = p.y();
    } else if (t.axis == 1) {
      s = p.x(), u = p.z();
    } else {
      s = p.x(), u = p.y();
    }
    rgb = textureColor(insts[t.inst].tex, s, u);
  }
  const float k = front ? t.shade_front : t.shade_back;
  return {rgb[0] * k, rgb[1] * k, rgb[2] * k};
}

}  // namespace tango::sim::raster
