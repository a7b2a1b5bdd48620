#include "sim/hm3d_semantic.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"
#include "sim/mesh_fixtures.hpp"
#include "test_util.hpp"

namespace tango::sim {
namespace {

using test::Box;

// Colours as in the table below; the third box's colour is not in the table.
std::vector<Box> semanticBoxes() {
  return {{"", {0, 0, 0}, {4, 0.25f, 4}, {0xD5, 0xC4, 0xB6}},
          {"", {1, 0.25f, 1}, {1.5f, 1, 1.5f}, {0x12, 0x34, 0x56}},
          {"", {3, 0.25f, 3}, {3.5f, 0.5f, 3.5f}, {1, 2, 3}}};
}

const char* kTable =
    "HM3D Semantic Annotations\r\n"
    "1,D5C4B6,\"floor\",0\r\n"
    "\r\n"
    "7,123456,\"armchair, leather\",2\r\n"
    "9,ABCDEF,\"tv\",2\r\n";

std::string errorOf(const std::filesystem::path& txt) {
  try {
    readHm3dSemanticTable(txt);
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected tango::Error for " << txt;
  return "";
}

TEST(Hm3dSemanticTable, ParsesIdsColoursQuotedCategoriesAndRegions) {
  const auto dir = test::tempDir("table");
  test::writeText(dir / "s.semantic.txt", kTable);
  const auto objects = readHm3dSemanticTable(dir / "s.semantic.txt");
  ASSERT_EQ(objects.size(), 3u);
  EXPECT_EQ(objects[0].id, 1u);
  EXPECT_EQ(objects[0].color, (std::array<std::uint8_t, 3>{0xD5, 0xC4, 0xB6}));
  EXPECT_EQ(objects[0].category, "floor");
  EXPECT_EQ(objects[0].region_id, 0);
  EXPECT_EQ(objects[1].category, "armchair, leather");  // comma inside quotes
  EXPECT_EQ(objects[1].line, 4);                         // the empty line 3 is skipped
  EXPECT_EQ(objects[2].color, (std::array<std::uint8_t, 3>{0xAB, 0xCD, 0xEF}));
}

TEST(Hm3dSemanticTable, MalformedLinesNameTheLine) {
  const auto dir = test::tempDir("bad");
  const auto txt = dir / "s.semantic.txt";
  EXPECT_NE(errorOf(dir / "absent.txt").find("does not exist"), std::string::npos);
  EXPECT_NE(errorOf("/dev/zero").find("not a regular file"), std::string::npos);  // before: read without end
  EXPECT_NE(errorOf(dir).find("it is a folder"), std::string::npos);
  test::writeText(txt, "HM3D Annotations\n1,D5C4B6,\"wall\",0\n");
  EXPECT_NE(errorOf(txt).find("line 1"), std::string::npos);
  test::writeText(txt, "HM3D Semantic Annotations\n1,D5C4B6,\"wall\",0\n2,D5C4B7,\"wall\"\n");
  EXPECT_NE(errorOf(txt).find("line 3 has 3 fields"), std::string::npos);
  test::writeText(txt, "HM3D Semantic Annotations\n1,D5C4B,\"wall\",0\n");
  EXPECT_NE(errorOf(txt).find("line 2: colour 'D5C4B'"), std::string::npos);
  test::writeText(txt, "HM3D Semantic Annotations\nx1,D5C4B6,\"wall\",0\n");
  EXPECT_NE(errorOf(txt).find("line 2: id 'x1'"), std::string::npos);
  test::writeText(txt, "HM3D Semantic Annotations\n0,D5C4B6,\"wall\",0\n");
  EXPECT_NE(errorOf(txt).find("line 2: id '0'"), std::string::npos);
  test::writeText(txt, "HM3D Semantic Annotations\n1,D5C4B6,\"wall\",room\n");
  EXPECT_NE(errorOf(txt).find("line 2: region 'room'"), std::string::npos);
  test::writeText(txt, "HM3D Semantic Annotations\n1,D5C4B6,\"wall\",0\n1,000000,\"door\",0\n");
  EXPECT_NE(errorOf(txt).find("line 3: id 1 already used on line 2"), std::string::npos);
  test::writeText(txt, "HM3D Semantic Annotations\n1,D5C4B6,\"wall\",0\n2,d5c4b6,\"door\",0\n");
  EXPECT_NE(errorOf(txt).find("line 3: colour d5c4b6 already used"), std::string::npos);
  test::writeText(txt, "HM3D Semantic Annotations\n");
  EXPECT_NE(errorOf(txt).find("no objects"), std::string::npos);
}

TEST(Hm3dSemantic, TrianglesGoToTheInstanceOfTheirColour) {
  const auto dir = test::tempDir("pair");
  // One extra triangle with two floor corners (0, 1) and one armchair corner (8): floor wins.
  test::writePly(dir / "s.semantic.ply", semanticBoxes(), {{0, 1, 8}});
  test::writeText(dir / "s.semantic.txt", kTable);
  const Scene scene = importHm3dSemantic(dir / "s.semantic.ply", dir / "s.semantic.txt");
  // floor (1), armchair (7), unknown catch-all (10 = largest id 9 + 1); tv (9) has no triangles.
  ASSERT_EQ(scene.instances.size(), 3u);
  EXPECT_EQ(scene.instances[0].id, 1u);
  EXPECT_EQ(scene.instances[0].category, "floor");
  EXPECT_EQ(scene.instances[1].id, 7u);
  EXPECT_EQ(scene.instances[1].category, "armchair, leather");
  EXPECT_EQ(scene.instances[1].name, "armchair, leather");
  EXPECT_EQ(scene.instances[2].id, 10u);
  EXPECT_EQ(scene.instances[2].category, "unknown");
  ASSERT_EQ(scene.triangles.size(), 37u);  // 3 boxes × 12 + the mixed triangle
  EXPECT_EQ(scene.triangle_instance[36], 1u);
  int per_id[11] = {};
  for (auto id : scene.triangle_instance) ++per_id[id];
  EXPECT_EQ(per_id[1], 13);
  EXPECT_EQ(per_id[7], 12);
  EXPECT_EQ(per_id[10], 12);
  EXPECT_NEAR(scene.instances[1].bounds.min().x(), 1.0f, 1e-6);  // the armchair box
  EXPECT_NEAR(scene.instances[1].bounds.max().y(), 1.0f, 1e-6);
  EXPECT_EQ(scene.instances[1].texture.base, (std::array<std::uint8_t, 3>{0x12, 0x34, 0x56}));
  EXPECT_EQ(scene.vertex_colors.size(), scene.vertices.size());
  EXPECT_NO_THROW(scene.validate());
}

TEST(Hm3dSemantic, PaintedTextureColoursAssignTriangles) {
  const auto dir = test::tempDir("painted");
  // Left half of the texture is the floor's colour, right half the armchair's (RGB).
  cv::Mat rgb(4, 8, CV_8UC3, cv::Scalar(0xD5, 0xC4, 0xB6));
  rgb(cv::Rect(4, 0, 4, 4)).setTo(cv::Scalar(0x12, 0x34, 0x56));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  ASSERT_TRUE(cv::imwrite((dir / "sem.png").string(), bgr));  // lossless: colours exact
  test::writeText(dir / "s.mtl", "newmtl sem\nKd 1 1 1\nmap_Kd sem.png\n");
  // Two quads (2 triangles each): the first maps into the left half, the second into the right.
  test::writeText(dir / "s.obj",
                  "mtllib s.mtl\nusemtl sem\n"
                  "v 0 0 0\nv 1 0 0\nv 1 0 1\nv 0 0 1\nv 2 0 0\nv 3 0 0\nv 3 0 1\nv 2 0 1\n"
                  "vt 0.05 0.1\nvt 0.45 0.1\nvt 0.45 0.9\nvt 0.05 0.9\n"
                  "vt 0.55 0.1\nvt 0.95 0.1\nvt 0.95 0.9\nvt 0.55 0.9\n"
                  "f 1/1 2/2 3/3\nf 1/1 3/3 4/4\nf 5/5 6/6 7/7\nf 5/5 7/7 8/8\n");
  test::writeText(dir / "s.semantic.txt", kTable);
  const Scene scene = importHm3dSemantic(dir / "s.obj", dir / "s.semantic.txt");
  ASSERT_EQ(scene.instances.size(), 2u);
  EXPECT_EQ(scene.instances[0].id, 1u);
  EXPECT_EQ(scene.instances[1].id, 7u);
  EXPECT_EQ(scene.triangle_instance, (std::vector<std::uint32_t>{1, 1, 7, 7}));
  EXPECT_NEAR(scene.instances[1].bounds.min().x(), 2.0f, 1e-6);
  ASSERT_EQ(scene.vertex_colors.size(), scene.vertices.size());
  EXPECT_NO_THROW(scene.validate());
}

TEST(Hm3dSemantic, TvCategoryMapsToTvMonitor) {
  const auto dir = test::tempDir("tv");
  test::writePly(dir / "s.ply", {{"", {0, 0, 0}, {1, 1, 1}, {0xAB, 0xCD, 0xEF}}});
  test::writeText(dir / "s.semantic.txt", kTable);
  const Scene scene = importHm3dSemantic(dir / "s.ply", dir / "s.semantic.txt");
  ASSERT_EQ(scene.instances.size(), 1u);
  EXPECT_EQ(scene.instances[0].id, 9u);
  EXPECT_EQ(scene.instances[0].category, "tv_monitor");
  EXPECT_EQ(scene.instances[0].name, "tv");
}

TEST(Hm3dSemantic, MeshWithoutVertexColoursIsError) {
  const auto dir = test::tempDir("nocolor");
  test::writeObj(dir / "s.obj", {{"wall", {0, 0, 0}, {1, 1, 1}, {1, 2, 3}}});
  test::writeText(dir / "s.semantic.txt", kTable);
  try {
    importHm3dSemantic(dir / "s.obj", dir / "s.semantic.txt");
    FAIL() << "expected tango::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no vertex colours"), std::string::npos) << e.what();
  }
  EXPECT_THROW(importHm3dSemantic(dir / "absent.ply", dir / "s.semantic.txt"), Error);
  EXPECT_THROW(importHm3dSemantic(dir / "s.obj", dir / "absent.txt"), Error);
}

}  // namespace
}  // namespace tango::sim
