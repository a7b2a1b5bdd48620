#include "sim/mesh_import.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/config.hpp"
#include "core/error.hpp"
#include "sim/mesh_fixtures.hpp"
#include "test_util.hpp"

namespace tango::sim {
namespace {

using test::Box;

// Three objects whose names exercise the category rules.
std::vector<Box> threeBoxes() {
  return {{"Chair_1", {0, 0, 0}, {0.5f, 1, 0.5f}, {200, 30, 30}},
          {"tv.001", {2, 0.5f, -1}, {3, 1.25f, -0.75f}, {30, 200, 30}},
          {"Floor", {-1, -0.125f, -2}, {4, 0, 2}, {30, 30, 200}}};
}

void expectBounds(const Instance& inst, const Box& box, float scale = 1.0f) {
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(inst.bounds.min()[k], box.min[k] * scale, 1e-5) << inst.name << " axis " << k;
    EXPECT_NEAR(inst.bounds.max()[k], box.max[k] * scale, 1e-5) << inst.name << " axis " << k;
  }
}

// Every vertex of an instance carries `color`.
void expectInstanceColor(const Scene& scene, std::uint32_t id, const std::array<std::uint8_t, 3>& color) {
  ASSERT_EQ(scene.vertex_colors.size(), scene.vertices.size());
  int checked = 0;
  for (std::size_t t = 0; t < scene.triangles.size(); ++t)
    if (scene.triangle_instance[t] == id)
      for (auto v : scene.triangles[t]) {
        EXPECT_EQ(scene.vertex_colors[v], color) << "instance " << id;
        ++checked;
      }
  EXPECT_EQ(checked, 36) << "instance " << id;  // 12 triangles × 3 corners
}

void expectThreeBoxes(const Scene& scene) {
  const auto boxes = threeBoxes();
  ASSERT_EQ(scene.instances.size(), 3u);
  EXPECT_EQ(scene.triangles.size(), 36u);  // 3 boxes × 12 triangles
  const std::vector<std::string> categories{"chair", "tv_monitor", "floor"};
  for (std::size_t i = 0; i < 3; ++i) {
    const Instance& inst = scene.instances[i];
    EXPECT_EQ(inst.id, i + 1);  // file order, from 1
    EXPECT_EQ(inst.name, boxes[i].name);
    EXPECT_EQ(inst.category, categories[i]);
    expectBounds(inst, boxes[i]);
  }
  EXPECT_NO_THROW(scene.validate());
}

using test::errorOf;

TEST(CategoryFromName, StripsSuffixesAndMapsSynonyms) {
  EXPECT_EQ(categoryFromName("chair_3"), "chair");
  EXPECT_EQ(categoryFromName("chair.001"), "chair");
  EXPECT_EQ(categoryFromName("Chair 2"), "chair");
  EXPECT_EQ(categoryFromName("chair_3.001"), "chair");
  EXPECT_EQ(categoryFromName("TV"), "tv_monitor");
  EXPECT_EQ(categoryFromName("television_02"), "tv_monitor");
  EXPECT_EQ(categoryFromName("tv_monitor"), "tv_monitor");
  EXPECT_EQ(categoryFromName("Couch"), "sofa");
  EXPECT_EQ(categoryFromName("Potted_Plant.004"), "plant");
  EXPECT_EQ(categoryFromName("Floor_Mat-2"), "floor mat");
  EXPECT_EQ(categoryFromName("kitchen  cabinet"), "kitchen cabinet");
  EXPECT_EQ(categoryFromName("123"), "unknown");
  EXPECT_EQ(categoryFromName(""), "unknown");
}

TEST(MeshImport, ObjObjectsBecomeInstancesWithMaterialColours) {
  const auto dir = test::tempDir("obj");
  test::writeObj(dir / "room.obj", threeBoxes());
  const Scene scene = importMesh(dir / "room.obj");
  expectThreeBoxes(scene);
  EXPECT_EQ(scene.vertices.size(), 24u);  // joined: 8 corners per box
  for (const auto& inst : scene.instances) {
    EXPECT_EQ(inst.texture.kind, SurfaceTexture::Kind::kVertexColor);
    expectInstanceColor(scene, inst.id, threeBoxes()[inst.id - 1].color);
    EXPECT_EQ(inst.texture.base, threeBoxes()[inst.id - 1].color);
  }
  EXPECT_TRUE(scene.vertex_uvs.empty());
  EXPECT_EQ(scene.source, (dir / "room.obj").string());
}

TEST(MeshImport, JoinIdenticalVerticesOffKeepsFaceCorners) {
  const auto dir = test::tempDir("obj");
  test::writeObj(dir / "room.obj", threeBoxes());
  MeshImportOptions options;
  options.join_identical_vertices = false;
  const Scene scene = importMesh(dir / "room.obj", options);
  EXPECT_EQ(scene.vertices.size(), 108u);  // 36 triangles × 3 unshared corners
  expectThreeBoxes(scene);
}

TEST(MeshImport, GltfAndGlbNodesApplyTransformsAndVertexColours) {
  for (bool binary : {false, true}) {
    const auto dir = test::tempDir(binary ? "glb" : "gltf");
    const auto file = dir / (binary ? "room.glb" : "room.gltf");
    test::writeGltf(file, threeBoxes(), binary);
    const Scene scene = importMesh(file);
    SCOPED_TRACE(file.string());
    expectThreeBoxes(scene);  // bounds need the node translations
    for (const auto& inst : scene.instances) {
      EXPECT_EQ(inst.texture.kind, SurfaceTexture::Kind::kVertexColor);
      expectInstanceColor(scene, inst.id, threeBoxes()[inst.id - 1].color);
      EXPECT_EQ(inst.texture.base, (std::array<std::uint8_t, 3>{255, 255, 255}));  // the white material
    }
  }
}

TEST(MeshImport, ColladaNodesApplyTransforms) {
  const auto dir = test::tempDir("dae");
  test::writeDae(dir / "room.dae", threeBoxes());
  expectThreeBoxes(importMesh(dir / "room.dae"));
}

TEST(MeshImport, ColladaDeclaredZUpIsConvertedWithoutTheOption) {
  const auto dir = test::tempDir("daezup");
  test::writeDae(dir / "room.dae", {{"Chair_1", {0, 0, 0}, {0.5f, 1, 0.5f}, {1, 1, 1}}}, "Z_UP");
  const Scene scene = importMesh(dir / "room.dae");  // up_axis stays "y": the file says Z_UP itself
  ASSERT_EQ(scene.instances.size(), 1u);
  expectBounds(scene.instances[0], {"", {0, 0, -1}, {0.5f, 0.5f, 0}, {}});  // (x, y, z) → (x, z, -y)
}

TEST(MeshImport, PlyVertexColoursAreKept) {
  const auto dir = test::tempDir("ply");
  test::writePly(dir / "scan.ply", threeBoxes());
  const Scene scene = importMesh(dir / "scan.ply");
  ASSERT_EQ(scene.instances.size(), 1u);  // PLY has no object names: one generated instance
  EXPECT_EQ(scene.instances[0].name, "object_1");
  EXPECT_EQ(scene.instances[0].category, "unknown");
  EXPECT_EQ(scene.instances[0].texture.kind, SurfaceTexture::Kind::kVertexColor);
  EXPECT_EQ(scene.triangles.size(), 36u);
  ASSERT_EQ(scene.vertex_colors.size(), scene.vertices.size());
  const auto boxes = threeBoxes();
  for (std::size_t t = 0; t < scene.triangles.size(); ++t)
    for (auto v : scene.triangles[t]) EXPECT_EQ(scene.vertex_colors[v], boxes[t / 12].color) << "triangle " << t;
  EXPECT_NEAR(scene.instances[0].bounds.min().x(), -1.0f, 1e-6);  // the floor box spans x in [-1, 4]
  EXPECT_NEAR(scene.instances[0].bounds.max().x(), 4.0f, 1e-6);
}

TEST(MeshImport, ZUpAndUnitScaleConvertToYUpMetres) {
  const auto dir = test::tempDir("zup");
  // One box in a z-up file, in centimetres: x [0, 100], y [0, 200], z [0, 300].
  test::writeObj(dir / "box.obj", {{"table", {0, 0, 0}, {100, 200, 300}, {9, 9, 9}}});
  MeshImportOptions options;
  options.up_axis = UpAxis::kZ;
  options.unit_scale = 0.01;
  const Scene scene = importMesh(dir / "box.obj", options);
  ASSERT_EQ(scene.instances.size(), 1u);
  // (x, y, z) z-up → (x, z, -y) y-up: x [0, 1], height y [0, 3], z [-2, 0].
  expectBounds(scene.instances[0], {"", {0, 0, -2}, {1, 3, 0}, {}});
}

TEST(MeshImport, SideFileOverridesCategories) {
  const auto dir = test::tempDir("side");
  test::writeObj(dir / "room.obj", threeBoxes());
  // Default side file next to the mesh: exact name, and a suffix-free lowercase name.
  test::writeText(dir / "room.obj.categories.json", R"({"Chair_1": "stool", "tv": "picture", "unused": "x"})");
  Scene scene = importMesh(dir / "room.obj");
  EXPECT_EQ(scene.instances[0].category, "stool");
  EXPECT_EQ(scene.instances[1].category, "picture");  // "tv.001" → key "tv"
  EXPECT_EQ(scene.instances[2].category, "floor");    // not listed: from the name
  // An explicit side file wins over the default one.
  test::writeText(dir / "other.json", R"({"Floor": "rug"})");
  MeshImportOptions options;
  options.category_file = (dir / "other.json").string();
  scene = importMesh(dir / "room.obj", options);
  EXPECT_EQ(scene.instances[0].category, "chair");
  EXPECT_EQ(scene.instances[2].category, "rug");
}

TEST(MeshImport, DiffuseTextureFileGivesImageAndUvs) {
  const auto dir = test::tempDir("tex");
  cv::Mat bgr(4, 8, CV_8UC3, cv::Scalar(10, 20, 250));  // BGR on disk: red in RGB
  ASSERT_TRUE(cv::imwrite((dir / "wood.png").string(), bgr));
  test::writeText(dir / "quad.mtl", "newmtl wood\nKd 1 1 1\nmap_Kd wood.png\n");
  test::writeText(dir / "quad.obj",
                  "mtllib quad.mtl\no table_top\nusemtl wood\nv 0 0 0\nv 1 0 0\nv 1 0 1\nv 0 0 1\n"
                  "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1 2/2 3/3\nf 1/1 3/3 4/4\n");
  const Scene scene = importMesh(dir / "quad.obj");
  ASSERT_EQ(scene.instances.size(), 1u);
  EXPECT_EQ(scene.instances[0].category, "table top");
  EXPECT_EQ(scene.instances[0].texture.kind, SurfaceTexture::Kind::kImage);
  ASSERT_EQ(scene.texture_images.size(), 1u);
  EXPECT_EQ(scene.texture_images[0].type(), CV_8UC3);
  EXPECT_EQ(scene.texture_images[0].at<cv::Vec3b>(0, 0), cv::Vec3b(250, 20, 10));  // RGB order
  ASSERT_EQ(scene.vertex_uvs.size(), scene.vertices.size());
  // Flipped to image convention: vt (0, 0) (bottom-left in OBJ) is v = 1 (bottom row).
  for (std::size_t i = 0; i < scene.vertices.size(); ++i) {
    const bool at_z0 = scene.vertices[i].z() == 0.0f;
    EXPECT_FLOAT_EQ(scene.vertex_uvs[i].y(), at_z0 ? 1.0f : 0.0f) << "vertex " << i;
  }
  // A missing texture file degrades to the material colour with a warning.
  std::filesystem::remove(dir / "wood.png");
  const Scene plain = importMesh(dir / "quad.obj");
  EXPECT_EQ(plain.instances[0].texture.kind, SurfaceTexture::Kind::kVertexColor);
  EXPECT_TRUE(plain.texture_images.empty());
}

TEST(MeshImport, EmbeddedGlbTextureGivesImageAndUvs) {
  const auto dir = test::tempDir("glbtex");
  cv::Mat rgb(2, 2, CV_8UC3);
  rgb.at<cv::Vec3b>(0, 0) = {255, 0, 0};  // top-left red, then green, blue, white
  rgb.at<cv::Vec3b>(0, 1) = {0, 255, 0};
  rgb.at<cv::Vec3b>(1, 0) = {0, 0, 255};
  rgb.at<cv::Vec3b>(1, 1) = {255, 255, 255};
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  std::vector<uchar> png;
  ASSERT_TRUE(cv::imencode(".png", bgr, png));
  test::writeTexturedGlb(dir / "painting.glb", std::string(png.begin(), png.end()));
  const Scene scene = importMesh(dir / "painting.glb");
  ASSERT_EQ(scene.instances.size(), 1u);
  EXPECT_EQ(scene.instances[0].name, "Painting_1");
  EXPECT_EQ(scene.instances[0].category, "painting");
  EXPECT_EQ(scene.instances[0].texture.kind, SurfaceTexture::Kind::kImage);
  EXPECT_EQ(scene.instances[0].texture.image, 0);
  ASSERT_EQ(scene.texture_images.size(), 1u);
  EXPECT_EQ(cv::norm(scene.texture_images[0], rgb, cv::NORM_INF), 0.0);  // decoded, in RGB order
  EXPECT_TRUE(scene.vertex_colors.empty());  // every part is textured
  ASSERT_EQ(scene.vertex_uvs.size(), scene.vertices.size());
  for (std::size_t i = 0; i < scene.vertices.size(); ++i) {
    // glTF uvs are already top-left based: the writer put uv = (x, y) of each corner.
    EXPECT_FLOAT_EQ(scene.vertex_uvs[i].x(), scene.vertices[i].x()) << "vertex " << i;
    EXPECT_FLOAT_EQ(scene.vertex_uvs[i].y(), scene.vertices[i].y()) << "vertex " << i;
  }
}

TEST(MeshImport, SameFileGivesSameScene) {
  const auto dir = test::tempDir("det");
  test::writeGltf(dir / "room.glb", threeBoxes(), true);
  const Scene a = importMesh(dir / "room.glb");
  const Scene b = importMesh(dir / "room.glb");
  EXPECT_EQ(a.vertices, b.vertices);
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.triangle_instance, b.triangle_instance);
}

TEST(MeshImport, BadFilesAreErrorsNamingTheFile) {
  const auto dir = test::tempDir("bad");
  EXPECT_NE(errorOf([&] { importMesh(dir / "absent.glb"); }).find("does not exist"), std::string::npos);

  test::writeText(dir / "room.stl", "solid x\nendsolid x\n");
  EXPECT_NE(errorOf([&] { importMesh(dir / "room.stl"); }).find("'.stl' is not supported"), std::string::npos);

  test::writeText(dir / "garbage.glb", std::string(300, '\x7f'));
  EXPECT_NE(errorOf([&] { importMesh(dir / "garbage.glb"); }).find("garbage.glb"), std::string::npos);

  test::writeGltf(dir / "full.glb", threeBoxes(), true);
  const std::string glb = test::readBytes(dir / "full.glb");
  test::writeBytes(dir / "cut.glb", glb.substr(0, glb.size() / 2));
  EXPECT_NE(errorOf([&] { importMesh(dir / "cut.glb"); }).find("cut.glb"), std::string::npos);

  test::writeDae(dir / "full.dae", threeBoxes());
  const std::string dae = test::readBytes(dir / "full.dae");
  test::writeBytes(dir / "cut.dae", dae.substr(0, dae.size() / 2));
  EXPECT_NE(errorOf([&] { importMesh(dir / "cut.dae"); }).find("cut.dae"), std::string::npos);

  test::writeText(dir / "points.obj", "o lonely\nv 0 0 0\nv 1 0 0\nv 0 1 0\n");
  EXPECT_NE(errorOf([&] { importMesh(dir / "points.obj"); }).find("points.obj' contains no triangles"), std::string::npos);

  test::writeText(dir / "empty.ply", "");
  EXPECT_NE(errorOf([&] { importMesh(dir / "empty.ply"); }).find("empty.ply"), std::string::npos);
}

TEST(MeshImport, ParserHangsAndAbortsBecomeErrors) {
  const auto dir = test::tempDir("hang");
  // assimp 5.2 loops forever on a non-numeric character in a Collada index list.
  test::writeDae(dir / "full.dae", threeBoxes());
  std::string dae = test::readBytes(dir / "full.dae");
  dae.replace(dae.find("<p>0 2 1") + 3, 1, "x");
  test::writeBytes(dir / "loop.dae", dae);
  MeshImportOptions options;
  options.timeout_s = 1.0;
  EXPECT_NE(errorOf([&] { importMesh(dir / "loop.dae", options); }).find("not finished after 1 s"), std::string::npos);
  // ... and Debian's build aborts (ai_assert) on a PLY whose vertex list is cut short.
  test::writePly(dir / "full.ply", threeBoxes());
  const std::string ply = test::readBytes(dir / "full.ply");
  test::writeBytes(dir / "cut.ply", ply.substr(0, ply.find("end_header") + 11 + 40));
  EXPECT_NE(errorOf([&] { importMesh(dir / "cut.ply", options); }).find("cut.ply"), std::string::npos);
}

// Before: the default timeout was 600 s whatever the file; now seconds for a small file.
TEST(MeshImport, ParserTimeoutScalesWithTheFileSize) {
  MeshImportOptions options;
  EXPECT_DOUBLE_EQ(options.parserTimeout(0), 5.0);          // the base
  EXPECT_DOUBLE_EQ(options.parserTimeout(1 << 20), 6.0);    // + 1 s per MiB
  EXPECT_DOUBLE_EQ(options.parserTimeout(200 << 20), 205.0);
  options.timeout_s = 30;
  EXPECT_DOUBLE_EQ(options.parserTimeout(200 << 20), 30.0);  // an explicit timeout wins
  options.max_memory_mb = 10;
  EXPECT_THROW(options.validate(), Error);
}

// The two Collada files of issue 15 (tests/fuzz/seeds/mesh): one ran until the 600 s
// timeout growing by ~115 MB/s, one died without a clean error.
TEST(MeshImport, IssueFifteenColladaFilesFailFast) {
  const auto seeds = test::sourceDir() / "tests" / "fuzz" / "seeds" / "mesh";
  for (const char* name : {"dae_parser_stalls.dae", "dae_negative_count.dae"}) {
    const std::string error = errorOf([&] { importMesh(seeds / name); });
    EXPECT_NE(error.find(name), std::string::npos) << error;
  }
}

TEST(MeshImport, PolygonsWithoutTriangulateAreErrors) {
  const auto dir = test::tempDir("quad");
  test::writeText(dir / "quad.obj", "o q\nv 0 0 0\nv 1 0 0\nv 1 0 1\nv 0 0 1\nf 1 2 3 4\n");
  EXPECT_EQ(importMesh(dir / "quad.obj").triangles.size(), 2u);  // triangulated by default
  MeshImportOptions options;
  options.triangulate = false;
  EXPECT_NE(errorOf([&] { importMesh(dir / "quad.obj", options); }).find("expected triangles"), std::string::npos);
}

TEST(MeshImport, BadSideFilesAndOptionsAreErrors) {
  const auto dir = test::tempDir("badside");
  test::writeObj(dir / "room.obj", threeBoxes());
  test::writeText(dir / "room.obj.categories.json", "{\"Chair_1\": ");
  EXPECT_NE(errorOf([&] { importMesh(dir / "room.obj"); }).find("not valid JSON"), std::string::npos);
  test::writeText(dir / "room.obj.categories.json", "[\"chair\"]");
  EXPECT_NE(errorOf([&] { importMesh(dir / "room.obj"); }).find("expected a JSON object"), std::string::npos);
  test::writeText(dir / "room.obj.categories.json", "{\"Chair_1\": 3}");
  EXPECT_NE(errorOf([&] { importMesh(dir / "room.obj"); }).find("'Chair_1'"), std::string::npos);
  std::filesystem::remove(dir / "room.obj.categories.json");

  MeshImportOptions options;
  options.category_file = (dir / "absent.json").string();
  EXPECT_NE(errorOf([&] { importMesh(dir / "room.obj", options); }).find("absent.json"), std::string::npos);
  options = {};
  EXPECT_NE(errorOf([&] { applyOverrides(options, {"up_axis=x"}); }).find("'up_axis' = 'x': expected one of y, z"),
            std::string::npos);
  options = {};
  options.timeout_s = -1.0;  // 0 is valid: from the file size
  EXPECT_NE(errorOf([&] { importMesh(dir / "room.obj", options); }).find("timeout_s"), std::string::npos);
  options = {};
  options.unit_scale = 0.0;
  EXPECT_NE(errorOf([&] { importMesh(dir / "room.obj", options); }).find("unit_scale"), std::string::npos);
}

}  // namespace
}  // namespace tango::sim
