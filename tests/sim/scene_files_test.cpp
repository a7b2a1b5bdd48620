#include "sim/scene_files.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "test_util.hpp"

namespace tango::sim {
namespace {
namespace fs = std::filesystem;

void touch(const fs::path& p) {
  fs::create_directories(p.parent_path());
  test::writeBytes(p, "x");
}

std::string errorOf(const std::vector<fs::path>& paths) {
  try {
    findScenes(paths);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(FindScenes, ReadsHm3dLayoutsAndPlainMeshes) {
  const fs::path root = test::tempDir("layout");
  // HM3D val/ with split folders, plain glb next to basis glb and the semantic files.
  for (const char* f : {"val/00800-TEEsavR23oF/TEEsavR23oF.glb", "val/00800-TEEsavR23oF/TEEsavR23oF.basis.glb",
                        "val/00800-TEEsavR23oF/TEEsavR23oF.basis.navmesh", "val/00800-TEEsavR23oF/TEEsavR23oF.semantic.glb",
                        "val/00800-TEEsavR23oF/TEEsavR23oF.semantic.txt", "own/kitchen.obj", "own/kitchen.mtl",
                        "own/kitchen.obj.categories.json", "own/flat/scan.ply", "own/notes.txt"})
    touch(root / f);
  const std::vector<SceneFiles> scenes = findScenes({root});
  ASSERT_EQ(scenes.size(), 3u);
  EXPECT_EQ(scenes[0].name, "TEEsavR23oF");  // sorted by name
  EXPECT_TRUE(scenes[0].isHm3d());
  EXPECT_EQ(scenes[0].mesh.filename(), "TEEsavR23oF.glb");  // the plain glb, not the basis one
  EXPECT_EQ(scenes[0].semantic_table.filename(), "TEEsavR23oF.semantic.txt");
  EXPECT_EQ(scenes[1].name, "kitchen");
  EXPECT_FALSE(scenes[1].isHm3d());
  EXPECT_EQ(scenes[2].name, "scan");
  EXPECT_EQ(commonSceneRoot(scenes), fs::absolute(root).lexically_normal());
  // Paths relative to a root; absolute when outside it.
  const SceneRef ref = scenes[0].ref(root / "val", MeshImportOptions{});
  EXPECT_EQ(ref.kind, SceneRef::Kind::kHm3d);
  EXPECT_EQ(ref.mesh_path, "00800-TEEsavR23oF/TEEsavR23oF.glb");
  EXPECT_EQ(ref.semantic_mesh_path, "00800-TEEsavR23oF/TEEsavR23oF.semantic.glb");
  EXPECT_EQ(scenes[1].ref(root / "val", {}).mesh_path, "../own/kitchen.obj");
  EXPECT_EQ(scenes[1].ref("/somewhere/else", {}).kind, SceneRef::Kind::kMesh);
}

TEST(FindScenes, JoinsSeparateHm3dReleaseTreesAndKeepsALoneBasisGlb) {
  const fs::path root = test::tempDir("trees");
  touch(root / "hm3d-val-glb-v0.2/00801-HaxA7YrQdEC/HaxA7YrQdEC.glb");
  touch(root / "hm3d-val-semantic-annots-v0.2/00801-HaxA7YrQdEC/HaxA7YrQdEC.semantic.glb");
  touch(root / "hm3d-val-semantic-annots-v0.2/00801-HaxA7YrQdEC/HaxA7YrQdEC.semantic.txt");
  touch(root / "habitat/00802-wcojb4TFT35/wcojb4TFT35.basis.glb");
  const std::vector<SceneFiles> scenes =
      findScenes({root / "hm3d-val-glb-v0.2", root / "hm3d-val-semantic-annots-v0.2", root / "habitat"});
  ASSERT_EQ(scenes.size(), 2u);
  EXPECT_TRUE(scenes[0].isHm3d());
  EXPECT_EQ(scenes[1].mesh.filename(), "wcojb4TFT35.basis.glb");  // fails later, by name, with the basis error
  EXPECT_EQ(commonSceneRoot(scenes), fs::absolute(root).lexically_normal());
}

TEST(FindScenes, NamesSameStemsByFolderAndRejectsBadLayouts) {
  const fs::path root = test::tempDir("bad");
  touch(root / "a/house.obj");
  touch(root / "b/house.obj");
  const auto scenes = findScenes({root});
  ASSERT_EQ(scenes.size(), 2u);
  EXPECT_EQ(scenes[0].name, "a_house");
  EXPECT_EQ(scenes[1].name, "b_house");

  EXPECT_NE(errorOf({root / "missing"}).find("does not exist"), std::string::npos);
  EXPECT_NE(errorOf({}).find("no scene paths"), std::string::npos);
  touch(root / "empty/readme.md");
  EXPECT_NE(errorOf({root / "empty"}).find("holds no mesh"), std::string::npos);
  EXPECT_NE(errorOf({root / "empty/readme.md"}).find("is not a mesh"), std::string::npos);
  touch(root / "sem/X.semantic.glb");
  touch(root / "sem/X.semantic.txt");
  EXPECT_NE(errorOf({root / "sem"}).find("no render mesh X.glb"), std::string::npos);
  touch(root / "sem/X.glb");
  fs::remove(root / "sem/X.semantic.txt");
  EXPECT_NE(errorOf({root / "sem"}).find("0 X.semantic.txt"), std::string::npos);
}

}  // namespace
}  // namespace tango::sim
