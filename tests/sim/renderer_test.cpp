#include "sim/renderer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>
#include <numbers>
#include <thread>

#include "core/error.hpp"
#include "sim/house_generator.hpp"
#include "sim/scene_builder.hpp"
#include "sim/scene_subdivide.hpp"
#include <random>

namespace tango::sim {
namespace {

// Agent at the origin facing -z: camera at (0, 0.4, 0).
const Pose kOrigin{};

// A big wall whose front face is the plane z = -distance, facing the camera.
std::uint32_t addWallAhead(SceneBuilder& b, float distance) {
  const auto id = b.addInstance("wall", SurfaceTexture{.kind = SurfaceTexture::Kind::kNoise, .seed = 3});
  b.addBox(id, {-50, -50, -distance - 0.1f}, {50, 50, -distance});
  return id;
}

bool sameImage(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::countNonZero(cv::Mat(a != b).reshape(1)) == 0;
}

TEST(Renderer, WallAtKnownDistanceHasExactPlanarDepth) {
  SceneBuilder b;
  const auto wall = addWallAhead(b, 2.0f);
  const Scene scene = b.build();
  const Renderer renderer(scene);
  const Observation obs = renderer.render(kOrigin, CameraConfig{});
  ASSERT_EQ(obs.depth.size(), cv::Size(320, 240));
  for (int r = 0; r < obs.depth.rows; ++r)
    for (int c = 0; c < obs.depth.cols; ++c) {
      ASSERT_NEAR(obs.depth.at<float>(r, c), 2.0f, 1e-3f) << r << "," << c;
      ASSERT_EQ(obs.instances.at<std::int32_t>(r, c), static_cast<std::int32_t>(wall));
    }
}

TEST(Renderer, CentrePixelShowsTheBoxInFront) {
  SceneBuilder b;
  const auto wall = addWallAhead(b, 4.0f);
  const auto box = b.addInstance("cabinet", SurfaceTexture{.kind = SurfaceTexture::Kind::kWood, .seed = 9});
  // Box face at z = -1.5 around the optical axis (camera at y = 0.4).
  b.addBox(box, {-0.3f, 0.1f, -2.0f}, {0.3f, 0.7f, -1.5f});
  const Scene scene = b.build();
  const Observation obs = Renderer(scene).render(kOrigin, CameraConfig{});
  EXPECT_EQ(obs.instances.at<std::int32_t>(120, 160), static_cast<std::int32_t>(box));
  EXPECT_NEAR(obs.depth.at<float>(120, 160), 1.5f, 1e-4f);
  EXPECT_EQ(obs.instances.at<std::int32_t>(5, 5), static_cast<std::int32_t>(wall));
  EXPECT_NEAR(obs.depth.at<float>(5, 5), 4.0f, 1e-3f);
  // The box spans |x| <= 0.3 at 1.5 m: columns 159.5 +- 0.3 / 1.5 * fx (92.376) = +- 18.5.
  EXPECT_EQ(obs.instances.at<std::int32_t>(120, 159 + 17), static_cast<std::int32_t>(box));
  EXPECT_EQ(obs.instances.at<std::int32_t>(120, 160 + 19), static_cast<std::int32_t>(wall));
}

TEST(Renderer, VertexColouredTriangleShowsItsColour) {
  SceneBuilder b;
  const auto tri = b.addInstance("thing", SurfaceTexture{.kind = SurfaceTexture::Kind::kVertexColor});
  const std::array<std::uint8_t, 3> red{200, 30, 10};
  // Facing +z (towards the camera), 1 m ahead, around the optical axis.
  b.addTriangle(tri, {-1, -0.6f, -1}, {1, -0.6f, -1}, {0, 1.4f, -1}, std::array{red, red, red});
  const Scene scene = b.build();
  RenderConfig flat;
  flat.ambient = 1.0;  // unshaded: the pixel is the vertex colour
  flat.diffuse = 0.0;
  const Observation obs = Renderer(scene, flat).render(kOrigin, CameraConfig{});
  const auto px = obs.rgb.at<cv::Vec3b>(120, 160);
  EXPECT_EQ(px[0], 200);
  EXPECT_EQ(px[1], 30);
  EXPECT_EQ(px[2], 10);
  EXPECT_EQ(obs.instances.at<std::int32_t>(120, 160), static_cast<std::int32_t>(tri));
  EXPECT_EQ(obs.instances.at<std::int32_t>(2, 2), 0);  // nothing there
  EXPECT_EQ(obs.depth.at<float>(2, 2), 0.0f);
  EXPECT_EQ(obs.rgb.at<cv::Vec3b>(2, 2), cv::Vec3b(0, 0, 0));
}

TEST(Renderer, VertexColoursInterpolateAcrossTheTriangle) {
  SceneBuilder b;
  const auto tri = b.addInstance("thing", SurfaceTexture{.kind = SurfaceTexture::Kind::kVertexColor});
  b.addTriangle(tri, {-1, -0.6f, -1}, {1, -0.6f, -1}, {0, 1.4f, -1},
                std::array<std::array<std::uint8_t, 3>, 3>{{{255, 0, 0}, {0, 255, 0}, {0, 0, 255}}});
  const Scene scene = b.build();
  const Observation obs = Renderer(scene, RenderConfig{.ambient = 1.0, .diffuse = 0.0}).render(kOrigin, CameraConfig{});
  // Near the top vertex (0, 1.4, -1): camera-relative y = 1.0 up, row 119.5 - 92.376 = 27.1.
  const auto top = obs.rgb.at<cv::Vec3b>(30, 160);
  EXPECT_GT(top[2], 230);
  EXPECT_LT(top[0], 20);
}

TEST(Renderer, ImageTexturesFollowTheUvs) {
  SceneBuilder b;
  const auto quad = b.addInstance("picture");
  // 2 x 2 m facing the camera 1 m ahead: bottom-left, bottom-right, top-right, top-left.
  b.addQuad(quad, {-1, -0.6f, -1}, {1, -0.6f, -1}, {1, 1.4f, -1}, {-1, 1.4f, -1});
  b.addBox(b.addInstance("wall"), {-50, -50, -3}, {50, 50, -2.9f});
  Scene scene = b.build();  // image and uvs are added below: build() validates without them
  scene.instances[0].texture.kind = SurfaceTexture::Kind::kImage;
  scene.instances[0].texture.image = 0;
  scene.vertex_uvs.assign(scene.vertices.size(), Vec2f::Zero());
  const Vec2f uv[4] = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};  // v down: top of the image is the top of the quad
  for (int i = 0; i < 4; ++i) scene.vertex_uvs[i] = uv[i];
  cv::Mat image(2, 2, CV_8UC3);
  image.at<cv::Vec3b>(0, 0) = {255, 0, 0};      // top-left red
  image.at<cv::Vec3b>(0, 1) = {0, 255, 0};      // top-right green
  image.at<cv::Vec3b>(1, 0) = {0, 0, 255};      // bottom-left blue
  image.at<cv::Vec3b>(1, 1) = {255, 255, 255};  // bottom-right white
  scene.texture_images = {image};
  const Observation obs = Renderer(scene, RenderConfig{.ambient = 1.0, .diffuse = 0.0}).render(kOrigin, CameraConfig{});
  EXPECT_EQ(obs.rgb.at<cv::Vec3b>(90, 130), cv::Vec3b(255, 0, 0));
  EXPECT_EQ(obs.rgb.at<cv::Vec3b>(90, 190), cv::Vec3b(0, 255, 0));
  EXPECT_EQ(obs.rgb.at<cv::Vec3b>(150, 130), cv::Vec3b(0, 0, 255));
  EXPECT_EQ(obs.rgb.at<cv::Vec3b>(150, 190), cv::Vec3b(255, 255, 255));
  EXPECT_EQ(obs.instances.at<std::int32_t>(150, 190), static_cast<std::int32_t>(quad));
}

TEST(Renderer, BeyondMaxDepthReadsZero) {
  SceneBuilder b;
  addWallAhead(b, 2.0f);
  const Scene scene = b.build();
  CameraConfig camera;
  camera.max_depth_m = 1.5;
  const Observation obs = Renderer(scene).render(kOrigin, camera);
  EXPECT_EQ(cv::countNonZero(obs.depth), 0);
  EXPECT_EQ(cv::countNonZero(obs.instances), 0);
  EXPECT_GT(cv::countNonZero(obs.rgb.reshape(1)), 0);  // the wall is still seen
}

TEST(Renderer, ClipsTrianglesCrossingTheCameraPlane) {
  // A floor reaching far behind the camera and a wall 5 cm to the right of it, running
  // past the camera: both cross the camera plane (two big quads, four triangles).
  SceneBuilder b;
  const auto floor = b.addInstance("floor");
  b.addHorizontalQuad(floor, -20, -20, 20, 20, 0.0f, true);
  const auto side = b.addInstance("wall");
  b.addQuad(side, {0.05f, 0, -20}, {0.05f, 0, 20}, {0.05f, 3, 20}, {0.05f, 3, -20});  // faces -x
  const Scene scene = b.build();
  const CameraConfig camera;
  const Intrinsics k = Intrinsics::fromConfig(camera);
  const Observation obs = Renderer(scene).render(kOrigin, camera);
  // Left half, below the horizon: the floor at planar depth h fy / (v - cy).
  for (int r : {150, 180, 239})
    for (int c : {10, 80, 150}) {
      const float expected = static_cast<float>(0.4 * k.fy / (r - k.cy));
      EXPECT_EQ(obs.instances.at<std::int32_t>(r, c), static_cast<std::int32_t>(floor)) << r << "," << c;
      EXPECT_NEAR(obs.depth.at<float>(r, c), expected, 1e-4f * expected) << r << "," << c;
    }
  // Right half: the wall at x = 0.05, planar depth 0.05 fx / (u - cx).
  for (int r : {20, 120, 200})
    for (int c : {200, 280, 319}) {
      const float expected = static_cast<float>(0.05 * k.fx / (c - k.cx));
      EXPECT_EQ(obs.instances.at<std::int32_t>(r, c), static_cast<std::int32_t>(side)) << r << "," << c;
      EXPECT_NEAR(obs.depth.at<float>(r, c), expected, 1e-4f * expected) << r << "," << c;
    }
}

TEST(Renderer, BackFacesAreCulledUnlessDisabled) {
  SceneBuilder b;
  const auto q = b.addInstance("picture");
  b.addQuad(q, {-1, -1, -1}, {-1, 2, -1}, {1, 2, -1}, {1, -1, -1});  // faces -z: away from the camera
  const Scene scene = b.build();
  EXPECT_EQ(Renderer(scene).render(kOrigin, CameraConfig{}).instances.at<std::int32_t>(120, 160), 0);
  RenderConfig two_sided;
  two_sided.cull_back_faces = false;
  EXPECT_EQ(Renderer(scene, two_sided).render(kOrigin, CameraConfig{}).instances.at<std::int32_t>(120, 160),
            static_cast<std::int32_t>(q));
}

TEST(Renderer, ReferenceIntrinsicsStretchTheVerticalProjection) {
  // Wall 2 m ahead whose top edge is 1 m above the camera: the edge is at row
  // cy - fy / 2: 119.5 - 46.19 = 73.3 (square pixels), 120 - 34.64 = 85.4 (reference fy).
  SceneBuilder b;
  const auto wall = b.addInstance("wall");
  b.addBox(wall, {-50, -1, -2.1f}, {50, 1.4f, -2.0f});
  const Scene scene = b.build();
  const Renderer renderer(scene);
  auto firstWallRow = [&](bool reference) {
    CameraConfig camera;
    camera.reference_intrinsics = reference;
    const Observation obs = renderer.render(kOrigin, camera);
    for (int r = 0; r < obs.instances.rows; ++r)
      if (obs.instances.at<std::int32_t>(r, 160) == static_cast<std::int32_t>(wall)) return r;
    return -1;
  };
  EXPECT_EQ(firstWallRow(false), 74);
  EXPECT_EQ(firstWallRow(true), 86);
}

TEST(Renderer, YawTurnsTheView) {
  // A box to the left (-x) is in the centre after turning left by 90 degrees.
  SceneBuilder b;
  const auto box = b.addInstance("cabinet");
  b.addBox(box, {-3.0f, 0.0f, -0.5f}, {-2.0f, 1.0f, 0.5f});
  const Scene scene = b.build();
  Pose left;
  left.yaw_rad = std::numbers::pi / 2;
  const Renderer renderer(scene);
  EXPECT_EQ(renderer.render(left, CameraConfig{}).instances.at<std::int32_t>(120, 160), static_cast<std::int32_t>(box));
  EXPECT_EQ(renderer.render(kOrigin, CameraConfig{}).instances.at<std::int32_t>(120, 160), 0);
}

TEST(Renderer, RendersAreDeterministicAndThreadSafe) {
  SceneBuilder b;
  addWallAhead(b, 3.0f);
  const auto box = b.addInstance("table", SurfaceTexture{.kind = SurfaceTexture::Kind::kChecker});
  b.addBox(box, {-0.5f, 0.0f, -2.0f}, {0.4f, 0.8f, -1.0f});
  const Scene scene = b.build();
  const Renderer renderer(scene);
  const Pose pose{Vec3d(0.1, 0, 0.2), 0.3};
  const Observation ref = renderer.render(pose, CameraConfig{});
  Observation other[2];
  std::thread t0([&] { for (int i = 0; i < 20; ++i) other[0] = renderer.render(pose, CameraConfig{}); });
  std::thread t1([&] { for (int i = 0; i < 20; ++i) other[1] = renderer.render(pose, CameraConfig{}); });
  t0.join();
  t1.join();
  for (const auto& o : other) {
    EXPECT_TRUE(sameImage(o.rgb, ref.rgb));
    EXPECT_TRUE(sameImage(o.depth, ref.depth));
    EXPECT_TRUE(sameImage(o.instances, ref.instances));
  }
}

TEST(Renderer, ReusesOutputBuffers) {
  SceneBuilder b;
  addWallAhead(b, 2.0f);
  const Scene scene = b.build();
  const Renderer renderer(scene);
  Observation out;
  renderer.render(kOrigin, CameraConfig{}, out);
  const auto* data = out.depth.data;
  renderer.render(kOrigin, CameraConfig{}, out);
  EXPECT_EQ(out.depth.data, data);
}

TEST(Renderer, TopDownShowsHeightsAndCutsAboveMaxHeight) {
  SceneBuilder b;
  const auto floor = b.addInstance("floor");
  b.addHorizontalQuad(floor, 0, 0, 4, 4, 0.0f, true);
  const auto table = b.addInstance("table");
  b.addBox(table, {1, 0, 1}, {2, 0.75f, 2});
  const auto shelf = b.addInstance("shelf");  // reaches above the cut
  b.addBox(shelf, {3, 0, 3}, {3.5f, 2.6f, 3.5f});
  const Scene scene = b.build();
  const Observation top = Renderer(scene).renderTopDown(0, 0, 4, 4, 0.05, 2.0);
  ASSERT_EQ(top.rgb.size(), cv::Size(80, 80));
  EXPECT_EQ(top.instances.at<std::int32_t>(30, 30), static_cast<std::int32_t>(table));  // (1.525, 1.525)
  EXPECT_NEAR(top.depth.at<float>(30, 30), 0.75f, 1e-5f);
  EXPECT_EQ(top.instances.at<std::int32_t>(10, 70), static_cast<std::int32_t>(floor));  // row = z, col = x
  EXPECT_EQ(top.instances.at<std::int32_t>(65, 65), static_cast<std::int32_t>(floor));  // shelf top is cut
}

TEST(Renderer, RejectsBadInput) {
  SceneBuilder b;
  addWallAhead(b, 2.0f);
  const Scene scene = b.build();
  const Renderer renderer(scene);
  for (auto edit : {+[](CameraConfig& c) { c.hfov_deg = 0; }, +[](CameraConfig& c) { c.width = 0; },
                    +[](CameraConfig& c) { c.height_m = NAN; }, +[](CameraConfig& c) { c.max_depth_m = -1; }}) {
    CameraConfig camera;
    edit(camera);
    EXPECT_THROW(renderer.render(kOrigin, camera), Error);
  }
  EXPECT_THROW(renderer.render(Pose{Vec3d(NAN, 0, 0), 0}, CameraConfig{}), Error);
  EXPECT_THROW(renderer.renderTopDown(0, 0, 0, 1, 0.1, 2), Error);      // empty box
  EXPECT_THROW(renderer.renderTopDown(0, 0, 1, 1, 0.0, 2), Error);      // zero resolution
  EXPECT_THROW(renderer.renderTopDown(0, 0, 1000, 1, 0.01, 2), Error);  // 100000 columns
  EXPECT_THROW(Renderer(scene, RenderConfig{.ambient = 1.5}), Error);
  EXPECT_THROW(Renderer(Scene{}), Error);  // empty scene
}

}  // namespace
}  // namespace tango::sim

namespace tango::sim {
namespace {

TEST(Renderer, HouseRendersAreDeterministicPerSeed) {
  const Scene a = generateHouse(11), a2 = generateHouse(11), b = generateHouse(12);
  const Pose pa{roomCentres(a).front(), 0.4}, pb{roomCentres(b).front(), 0.4};
  const Observation oa = Renderer(a).render(pa, CameraConfig{}), oa2 = Renderer(a2).render(pa, CameraConfig{});
  const Observation ob = Renderer(b).render(pb, CameraConfig{});
  EXPECT_TRUE(sameImage(oa.rgb, oa2.rgb));
  EXPECT_TRUE(sameImage(oa.depth, oa2.depth));
  EXPECT_TRUE(sameImage(oa.instances, oa2.instances));
  EXPECT_FALSE(sameImage(oa.rgb, ob.rgb));
  // Indoors: every pixel sees something (floor, walls, ceiling) within the depth range.
  EXPECT_EQ(cv::countNonZero(oa.instances), 320 * 240);
}

TEST(Renderer, HouseTexturesGiveFeaturesThatMatchAcrossNearbyViews) {
  const Scene house = generateHouse(5);
  const Renderer renderer(house);
  CameraConfig camera;
  camera.height_m = 1.31;  // map camera
  const Vec3d c = roomCentres(house).front();
  const Observation a = renderer.render(Pose{c, 0.2}, camera);
  const Observation b = renderer.render(Pose{c + Vec3d(0.05, 0, -0.1), 0.25}, camera);
  auto orb = cv::ORB::create(500);
  std::vector<cv::KeyPoint> ka, kb;
  cv::Mat da, db, ga, gb;
  cv::cvtColor(a.rgb, ga, cv::COLOR_RGB2GRAY);
  cv::cvtColor(b.rgb, gb, cv::COLOR_RGB2GRAY);
  orb->detectAndCompute(ga, cv::noArray(), ka, da);
  orb->detectAndCompute(gb, cv::noArray(), kb, db);
  EXPECT_GE(ka.size(), 200u);
  std::vector<cv::DMatch> matches;
  cv::BFMatcher(cv::NORM_HAMMING, true).match(da, db, matches);
  // A match is right if both keypoints see the same instance.
  int good = 0;
  for (const auto& m : matches) {
    const cv::Point pa = ka[m.queryIdx].pt, pb = kb[m.trainIdx].pt;
    if (m.distance < 50 && a.instances.at<std::int32_t>(pa) == b.instances.at<std::int32_t>(pb)) ++good;
  }
  // Measured: 57 of 99 cross-checked matches (house 5, 11 cm and 3 degrees apart); the
  // bounds leave room for texture tuning but fail for flat or aliasing textures.
  EXPECT_GE(good, 40) << matches.size() << " cross-checked matches";
  EXPECT_GE(2 * good, static_cast<int>(matches.size()));
}

// Cluster culling must not change a single byte: renders at random poses (both camera
// heights, anywhere in the house box: inside rooms, in walls, outside) and top-down views
// with cluster_culling on and off (the whole-instance culling the renderer had before).
void expectCullingInvariant(const Scene& scene, int poses, std::uint64_t seed) {
  RenderConfig clusters, instances;
  instances.cluster_culling = false;
  const Renderer a(scene, clusters), b(scene, instances);
  const Eigen::AlignedBox3f box = scene.bounds();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(box.min().x(), box.max().x()), uz(box.min().z(), box.max().z()),
      yaw(-std::numbers::pi, std::numbers::pi);
  int differing = 0, seeing = 0;
  for (int i = 0; i < poses; ++i) {
    CameraConfig camera;
    camera.height_m = i % 2 ? 0.4 : 1.31;
    const Pose pose{Vec3d(ux(rng), 0.0, uz(rng)), yaw(rng)};
    const Observation oa = a.render(pose, camera), ob = b.render(pose, camera);
    differing += !(sameImage(oa.rgb, ob.rgb) && sameImage(oa.depth, ob.depth) && sameImage(oa.instances, ob.instances));
    seeing += cv::countNonZero(oa.instances) > 0;
  }
  EXPECT_EQ(differing, 0) << "of " << poses << " poses";
  EXPECT_GT(seeing, poses / 2);  // the poses look at geometry, not into the void
  const Observation ta = a.renderTopDown(box.min().x(), box.min().z(), box.max().x(), box.max().z(), 0.05, 2.0);
  const Observation tb = b.renderTopDown(box.min().x(), box.min().z(), box.max().x(), box.max().z(), 0.05, 2.0);
  EXPECT_TRUE(sameImage(ta.rgb, tb.rgb) && sameImage(ta.depth, tb.depth) && sameImage(ta.instances, tb.instances));
}

TEST(Renderer, ClusterCullingGivesTheImagesOfInstanceCullingOnHouses) {
  for (std::uint64_t seed : {1, 4, 9}) expectCullingInvariant(generateHouse(seed), 150, seed);
}

TEST(Renderer, ClusterCullingGivesTheImagesOfInstanceCullingOnDenseMeshes) {
  // 20 cm edges: ~100k triangles, many clusters per wall and floor; equal-depth ties abound.
  const Scene dense = subdivideScene(generateHouse(2), 0.2);
  ASSERT_GT(dense.triangles.size(), 50000u);
  expectCullingInvariant(dense, 60, 77);
}

}  // namespace
}  // namespace tango::sim
