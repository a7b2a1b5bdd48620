// The renderer's images pinned bit for bit: digests of rgb, depth and instance ids over
// about a thousand views of generated scenes, recorded with the renderer as it was before
// its speed work (commit 44cde18). Speed changes must leave every byte as it was; a failure
// names the scene, and the per-view digests it prints locate the first view that changed.
#include <gtest/gtest.h>

#include <cstdio>
#include <numbers>
#include <opencv2/core.hpp>
#include <random>
#include <string>
#include <vector>

#include "sim/house_generator.hpp"
#include "sim/renderer.hpp"
#include "sim/scene_subdivide.hpp"

namespace tango::sim {
namespace {

// FNV-1a, 64 bit: order-sensitive, so a moved pixel changes it as a changed one does.
struct Digest {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  void add(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 0x100000001b3ULL;
  }
  void add(const cv::Mat& m) {
    ASSERT_TRUE(m.isContinuous());
    const int header[3] = {m.rows, m.cols, m.type()};
    add(header, sizeof header);
    add(m.data, m.total() * m.elemSize());
  }
  void add(const Observation& o) {
    add(o.rgb);
    add(o.depth);
    add(o.instances);
  }
};

std::string hex(std::uint64_t v) {
  char s[19];
  std::snprintf(s, sizeof s, "0x%016llx", static_cast<unsigned long long>(v));
  return s;
}

// Views anywhere in the scene's box (inside rooms, in walls, outside), both camera heights,
// with the fields of view the simulator uses, then a top-down view of the whole box: one
// digest per view.
std::vector<std::uint64_t> viewDigests(const Scene& scene, const RenderConfig& config, int poses, std::uint64_t seed) {
  const Renderer renderer(scene, config);
  const Eigen::AlignedBox3f box = scene.bounds();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(box.min().x(), box.max().x()), uz(box.min().z(), box.max().z()),
      yaw(-std::numbers::pi, std::numbers::pi);
  std::vector<std::uint64_t> digests;
  Observation obs;
  for (int i = 0; i < poses; ++i) {
    CameraConfig camera;
    camera.height_m = i % 2 ? 0.4 : 1.31;
    camera.hfov_deg = i % 3 == 2 ? 90.0 : 120.0;
    camera.reference_intrinsics = i % 5 == 4;
    const Pose pose{Vec3d(ux(rng), 0.0, uz(rng)), yaw(rng)};
    renderer.render(pose, camera, obs);
    Digest one;
    one.add(obs);
    digests.push_back(one.h);
  }
  Digest top;
  top.add(renderer.renderTopDown(box.min().x(), box.min().z(), box.max().x(), box.max().z(), 0.05, 2.0));
  digests.push_back(top.h);
  return digests;
}

// The digest of all views, as hex; on a mismatch, each view's digest to compare with a run
// of the old renderer.
void expectDigest(const std::vector<std::uint64_t>& views, std::uint64_t expected, const std::string& what) {
#if defined(__clang__)
  // The digests pin GCC's build (the one `make test` and users run); clang evaluates and
  // contracts float expressions differently, so its images differ in the last bits. In clang
  // builds (the sanitizer build) the views above are still rendered, for ASan and UBSan.
  GTEST_SKIP() << what << ": digests are of GCC's build; " << views.size() << " views rendered";
#endif
  Digest all;
  all.add(views.data(), views.size() * sizeof(std::uint64_t));
  std::string listing;
  for (std::size_t i = 0; i < views.size(); ++i) listing += "\n  view " + std::to_string(i) + ": " + hex(views[i]);
  EXPECT_EQ(hex(all.h), hex(expected)) << what << listing;
}

// House 3 with vertex-coloured and image-textured instances (uvs and colours from the
// position), so the per-pixel attribute path is pinned too.
Scene attributeHouse() {
  Scene s = generateHouse(3);
  s.vertex_uvs.resize(s.vertices.size());
  s.vertex_colors.resize(s.vertices.size());
  for (std::size_t v = 0; v < s.vertices.size(); ++v) {
    const Vec3f& p = s.vertices[v];
    s.vertex_uvs[v] = Vec2f(0.7f * p.x() + 0.2f * p.y(), 0.5f * p.z() - 0.3f * p.y());
    for (int ch = 0; ch < 3; ++ch)
      s.vertex_colors[v][static_cast<std::size_t>(ch)] =
          static_cast<std::uint8_t>(static_cast<int>(40.0f * std::abs(p[ch]) + 60.0f * static_cast<float>(ch)) % 256);
  }
  cv::Mat image(16, 24, CV_8UC3);
  for (int r = 0; r < image.rows; ++r)
    for (int c = 0; c < image.cols; ++c) image.at<cv::Vec3b>(r, c) = cv::Vec3b(10 * r, 10 * c, (r * c) % 256);
  s.texture_images = {image};
  for (std::size_t i = 0; i < s.instances.size(); ++i) {
    if (i % 3 == 1) s.instances[i].texture.kind = SurfaceTexture::Kind::kVertexColor;
    if (i % 3 == 2) {
      s.instances[i].texture.kind = SurfaceTexture::Kind::kImage;
      s.instances[i].texture.image = 0;
    }
  }
  s.validate();
  return s;
}

// Each expected digest: what viewDigests gave with the renderer of commit 44cde18.
TEST(RendererGolden, HousesRenderAsBefore) {
  const std::uint64_t expected[3] = {0xbba38bfceb5f5632ULL, 0x7918cac7aea07b0fULL, 0xb97031bcc5a649f0ULL};
  for (std::uint64_t seed = 1; seed <= 3; ++seed)
    expectDigest(viewDigests(generateHouse(seed), RenderConfig{}, 200, seed), expected[seed - 1],
                 "house " + std::to_string(seed));
}

TEST(RendererGolden, DenseHouseRendersAsBefore) {
  // House 1 at the density of the 150k-triangle benchmark scene (equal-depth ties abound).
  const Scene dense = subdivideToTriangles(generateHouse(1), 150000);
  expectDigest(viewDigests(dense, RenderConfig{}, 120, 5), 0x9bd5aabe0d80816dULL, "dense house 1");
}

TEST(RendererGolden, MillionTriangleHouseRendersAsBefore) {
  // House 1 subdivided to 1M triangles (the 1M-triangle dense benchmark scene: most
  // triangles under a pixel).
  const Scene dense = subdivideToTriangles(generateHouse(1), 1000000);
  expectDigest(viewDigests(dense, RenderConfig{}, 24, 6), 0xa4a883396db32e54ULL, "1M-triangle house 1");
}

TEST(RendererGolden, InstanceCullingRendersAsBefore) {
  RenderConfig instances;
  instances.cluster_culling = false;
  expectDigest(viewDigests(generateHouse(2), instances, 80, 8), 0xb509252cdf21785fULL, "house 2, instance culling");
}

TEST(RendererGolden, AttributesAndTwoSidedShadingRenderAsBefore) {
  const Scene s = attributeHouse();
  expectDigest(viewDigests(s, RenderConfig{}, 100, 13), 0x3a5f927e944265f5ULL, "attribute house");
  RenderConfig two_sided;
  two_sided.cull_back_faces = false;
  expectDigest(viewDigests(subdivideScene(s, 0.3), two_sided, 60, 21), 0x967012378dc57211ULL,
               "dense attribute house, two-sided");
}

}  // namespace
}  // namespace tango::sim
