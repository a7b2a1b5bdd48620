#include "sim/hm3d_scene.hpp"

#include <gtest/gtest.h>

#include <map>

#include "core/error.hpp"
#include "sim/hm3d_fixtures.hpp"
#include "sim/house_generator.hpp"
#include "sim/renderer.hpp"
#include "test_util.hpp"

namespace tango::sim {
namespace {
namespace fs = std::filesystem;

struct Hm3dFolder {
  Scene house;
  fs::path dir;
  fs::path glb() const { return dir / "ABCDEFGHIJK.glb"; }
  fs::path semantic() const { return dir / "ABCDEFGHIJK.semantic.glb"; }
  fs::path table() const { return dir / "ABCDEFGHIJK.semantic.txt"; }
};

// A procedural house written as an HM3D scene folder (val/00800-ABCDEFGHIJK/).
Hm3dFolder houseAsHm3d(const std::string& name) {
  Hm3dFolder f{generateHouse(4), test::tempDir(name) / "val" / "00800-ABCDEFGHIJK"};
  test::writeSceneAsHm3d(f.house, f.dir, "ABCDEFGHIJK");
  return f;
}

TEST(Hm3dScene, RenderMeshCarriesTheSemanticIdsAndCategories) {
  const Hm3dFolder f = houseAsHm3d("ids");
  const Scene scene = importHm3dScene(f.glb(), f.semantic(), f.table());
  EXPECT_GT(scene.triangles.size(), f.house.triangles.size());  // the render triangulation
  EXPECT_EQ(scene.instances.size(), f.house.instances.size());
  EXPECT_EQ(scene.texture_images.size(), 2u);
  ASSERT_EQ(scene.triangle_texture.size(), scene.triangles.size());
  // Ids and categories: the table's, raw names mapped ("couch" -> sofa, "tv" -> tv_monitor).
  for (const Instance& inst : scene.instances) {
    const Instance* src = f.house.instance(inst.id);
    ASSERT_NE(src, nullptr) << inst.id;
    EXPECT_EQ(inst.category, src->category) << inst.name;
    EXPECT_EQ(inst.name, test::hm3dRawName(src->category));
    // (Bounds can differ: where two objects' faces coincide, as a picture's back on its
    // wall, either id is the nearest surface; the renders below bound that.)
  }
  // Rendered: the instance image equals the house's own, but for pixels on object borders.
  const Renderer hm3d(scene), own(f.house);
  CameraConfig camera;
  camera.height_m = 1.31;
  int agree = 0, both = 0;
  for (const Vec3d& c : roomCentres(f.house)) {
    const Observation a = hm3d.render(Pose{c, 0.7}, camera), b = own.render(Pose{c, 0.7}, camera);
    for (int r = 0; r < a.instances.rows; ++r)
      for (int col = 0; col < a.instances.cols; ++col) {
        const int ia = a.instances.at<int>(r, col), ib = b.instances.at<int>(r, col);
        both += ia > 0 && ib > 0;
        agree += ia > 0 && ia == ib;
      }
  }
  ASSERT_GT(both, 100000);
  EXPECT_GT(agree, 0.98 * both) << agree << " of " << both;
}

TEST(Hm3dScene, JpegTexturesRenderWithTheirUvs) {
  const fs::path dir = test::tempDir("jpeg");
  // One floor quad, uv (0..0.5, 0..1): the left half of a red | blue JPEG.
  cv::Mat img(64, 64, CV_8UC3, cv::Scalar(255, 0, 0));  // BGR blue
  img(cv::Rect(0, 0, 32, 64)).setTo(cv::Scalar(0, 0, 255));  // left half red
  std::vector<unsigned char> jpg;
  cv::imencode(".jpg", img, jpg);
  test::GlbMesh floor{"floor", {{-5, 0, -5}, {-5, 0, 5}, {5, 0, 5}, {5, 0, -5}}, {{0, 0}, {0, 1}, {0.5f, 1}, {0.5f, 0}},
                      {}, {0, 1, 2, 0, 2, 3}, 0};
  test::writeGlb(dir / "Q.glb", {floor}, {{std::string(jpg.begin(), jpg.end()), "image/jpeg"}});
  test::GlbMesh sem{"s", {{-5, 0, -5}, {-5, 0, 5}, {5, 0, -5}, {5, 0, 5}}, {}, {{1, 0, 0}, {1, 0, 0}, {1, 0, 0}, {1, 0, 0}},
                    {0, 1, 2, 2, 1, 3}, -1};
  test::writeGlb(dir / "Q.semantic.glb", {sem});
  test::writeBytes(dir / "Q.semantic.txt", "HM3D Semantic Annotations\n5,FF0000,\"floor\",0\n");
  const Scene scene = importHm3dScene(dir / "Q.glb", dir / "Q.semantic.glb", dir / "Q.semantic.txt");
  const Observation o =
      Renderer(scene, RenderConfig{.ambient = 1.0, .diffuse = 0.0}).render(Pose{Vec3d(0, 0, 0), 0.0}, CameraConfig{});
  const cv::Vec3b px = o.rgb.at<cv::Vec3b>(200, 160);  // floor ahead
  EXPECT_GT(px[0], 200) << px;  // red (RGB), JPEG-rounded
  EXPECT_LT(px[2], 60) << px;
  EXPECT_EQ(o.instances.at<int>(200, 160), 5);
}

TEST(Hm3dScene, BasisTexturesAndBadFilesAreNamedErrors) {
  const Hm3dFolder f = houseAsHm3d("errors");
  const fs::path basis = f.dir / "ABCDEFGHIJK.basis.glb";
  test::GlbMesh quad{"q", {{0, 0, 0}, {1, 0, 0}, {1, 0, 1}}, {{0, 0}, {1, 0}, {1, 1}}, {}, {0, 2, 1}, 0};
  test::writeGlb(basis, {quad}, {{"not an image", "image/ktx2"}}, {"KHR_texture_basisu"});
  const std::string basis_error = test::errorMessage([&] { importHm3dScene(basis, f.semantic(), f.table()); });
  EXPECT_NE(basis_error.find("Basis Universal"), std::string::npos) << basis_error;
  EXPECT_NE(basis_error.find("hm3d-<split>-glb-v0.2"), std::string::npos) << basis_error;
  EXPECT_NE(basis_error.find(basis.string()), std::string::npos) << basis_error;
  EXPECT_NE(test::errorMessage([&] { importHm3dScene(f.dir / "nope.glb", f.semantic(), f.table()); }).find("nope.glb"),
            std::string::npos);
  EXPECT_NE(test::errorMessage([&] { importHm3dScene(f.glb(), f.semantic(), f.dir / "missing.txt"); }).find("missing.txt"),
            std::string::npos);
  test::writeBytes(f.dir / "bad.semantic.txt", "not the header\n");
  EXPECT_NE(test::errorMessage([&] { importHm3dScene(f.glb(), f.semantic(), f.dir / "bad.semantic.txt"); })
                .find("HM3D Semantic Annotations"),
            std::string::npos);
  test::writeBytes(f.dir / "corrupt.glb", "glTF\x02\0\0\0 truncated");
  EXPECT_NE(test::errorMessage([&] { importHm3dScene(f.dir / "corrupt.glb", f.semantic(), f.table()); }).find("corrupt.glb"),
            std::string::npos);
  MeshImportOptions bad;
  bad.semantic_max_distance_m = -1.0;
  EXPECT_NE(test::errorMessage([&] { importHm3dScene(f.glb(), f.semantic(), f.table(), bad); }).find("semantic_max_distance_m"),
            std::string::npos);
}

}  // namespace
}  // namespace tango::sim
