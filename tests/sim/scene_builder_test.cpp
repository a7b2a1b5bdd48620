#include "sim/scene_builder.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace tango::sim {
namespace {

Vec3f triangleNormal(const Scene& s, std::size_t t) {
  const auto& tri = s.triangles[t];
  return (s.vertices[tri[1]] - s.vertices[tri[0]]).cross(s.vertices[tri[2]] - s.vertices[tri[0]]);
}

Vec3f triangleCentre(const Scene& s, std::size_t t) {
  const auto& tri = s.triangles[t];
  return (s.vertices[tri[0]] + s.vertices[tri[1]] + s.vertices[tri[2]]) / 3.0f;
}

TEST(SceneBuilder, BoxFacesPointOutwards) {
  SceneBuilder b("box");
  const auto id = b.addInstance("cabinet");
  b.addBox(id, {0, 0, 0}, {1, 2, 3});
  const Scene s = b.build();
  ASSERT_EQ(s.triangles.size(), 12u);  // 6 faces x 2 triangles
  const Vec3f centre(0.5f, 1.0f, 1.5f);
  for (std::size_t t = 0; t < s.triangles.size(); ++t)
    EXPECT_GT(triangleNormal(s, t).dot(triangleCentre(s, t) - centre), 0.0f) << "triangle " << t;
  EXPECT_EQ(s.instances[0].id, 1u);
  EXPECT_TRUE(s.instances[0].bounds.isApprox(Eigen::AlignedBox3f(Vec3f(0, 0, 0), Vec3f(1, 2, 3))));
}

TEST(SceneBuilder, NoBottomBoxHasTenTriangles) {
  SceneBuilder b;
  const auto id = b.addInstance("table");
  b.addBox(id, {0, 0, 0}, {1, 1, 1}, BoxFaces::kNoBottom);
  EXPECT_EQ(b.build().triangles.size(), 10u);
}

TEST(SceneBuilder, HorizontalQuadsFaceAsAsked) {
  SceneBuilder b;
  const auto floor = b.addInstance("floor");
  const auto ceiling = b.addInstance("ceiling");
  b.addHorizontalQuad(floor, 0, 0, 2, 2, 0.0f, true);
  b.addHorizontalQuad(ceiling, 0, 0, 2, 2, 2.5f, false);
  const Scene s = b.build();
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    const float ny = triangleNormal(s, t).y();
    EXPECT_EQ(ny > 0, s.triangle_instance[t] == floor) << "triangle " << t;
  }
}

TEST(SceneBuilder, WallWithDoorLeavesTheOpeningFree) {
  SceneBuilder b;
  const auto wall = b.addInstance("wall");
  // 4 m wall along +x at z = 1 with a 1 m door at [1.5, 2.5], 2 m high, in a 2.5 m wall.
  b.addWall(wall, {0.0f, 1.0f}, {4.0f, 1.0f}, 0.1, 2.5, {{1.5, 2.5, 0.0, 2.0}});
  const Scene s = b.build();
  // Pieces: left, right (10 triangles each, no bottom) and the lintel (12: it has a bottom).
  EXPECT_EQ(s.triangles.size(), 32u);
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    const Vec3f c = triangleCentre(s, t);
    const bool in_door = c.x() > 1.5f && c.x() < 2.5f && c.y() < 2.0f;
    EXPECT_FALSE(in_door) << "triangle " << t << " at " << c.transpose();
  }
  EXPECT_NEAR(s.instances[0].bounds.min().z(), 0.95f, 1e-6f);
  EXPECT_NEAR(s.instances[0].bounds.max().z(), 1.05f, 1e-6f);
}

TEST(SceneBuilder, VertexColoursArePerVertex) {
  SceneBuilder b;
  const auto id = b.addInstance("thing", SurfaceTexture{.kind = SurfaceTexture::Kind::kVertexColor});
  b.addTriangle(id, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, std::array<std::array<std::uint8_t, 3>, 3>{{{255, 0, 0}, {0, 255, 0}, {0, 0, 255}}});
  const Scene s = b.build();
  ASSERT_EQ(s.vertex_colors.size(), 3u);
  EXPECT_EQ(s.vertex_colors[1][1], 255);
}

TEST(SceneBuilder, RejectsBadInput) {
  SceneBuilder b;
  EXPECT_THROW(b.addInstance(""), Error);
  const auto id = b.addInstance("wall");
  EXPECT_THROW(b.addBox(id + 1, {0, 0, 0}, {1, 1, 1}), Error);        // unknown instance
  EXPECT_THROW(b.addBox(id, {0, 0, 0}, {1, 0, 1}), Error);            // flat box
  EXPECT_THROW(b.addBox(id, {0, 0, 0}, {NAN, 1, 1}), Error);          // not finite
  EXPECT_THROW(b.addWall(id, {0, 0}, {1, 1}, 0.1, 2.5), Error);       // diagonal
  EXPECT_THROW(b.addWall(id, {0, 0}, {0, 0}, 0.1, 2.5), Error);       // empty
  EXPECT_THROW(b.addWall(id, {0, 0}, {2, 0}, 0.1, 2.5, {{1.5, 2.5, 0, 2}}), Error);  // opening past the end
  EXPECT_THROW(b.addWall(id, {0, 0}, {4, 0}, 0.1, 2.5, {{1, 2, 0, 2}, {1.5, 3, 0, 2}}), Error);  // overlap
  EXPECT_THROW(b.build(), Error);  // no triangles yet
}

}  // namespace
}  // namespace tango::sim
