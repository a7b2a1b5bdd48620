#include "sim/mesh_loader.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace tango::sim::detail {
namespace fs = std::filesystem;
namespace {

std::uint8_t toByte(float c) { return static_cast<std::uint8_t>(std::lround(std::clamp(c, 0.0f, 1.0f) * 255.0f)); }

std::string lowercaseExtension(const fs::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

// Any image (gray, BGR, BGRA, 16-bit) as CV_8UC3 RGB.
cv::Mat toRgb8(const cv::Mat& bgr_any) {
  cv::Mat img = bgr_any;
  if (img.depth() == CV_16U) img.convertTo(img, CV_8U, 1.0 / 257.0);
  cv::Mat rgb;
  if (img.channels() == 1)
    cv::cvtColor(img, rgb, cv::COLOR_GRAY2RGB);
  else if (img.channels() == 4)
    cv::cvtColor(img, rgb, cv::COLOR_BGRA2RGB);
  else
    cv::cvtColor(img, rgb, cv::COLOR_BGR2RGB);
  return rgb;
}

// Collects parts depth-first and decodes each referenced texture once.
class Flattener {
 public:
  Flattener(const aiScene& scene, const fs::path& file, const MeshImportOptions& options)
      : scene_(scene), file_(file), options_(options) {}

  LoadedMesh run() {
    visit(*scene_.mRootNode, aiMatrix4x4());
    return std::move(out_);
  }

 private:
  void visit(const aiNode& node, const aiMatrix4x4& parent) {
    const aiMatrix4x4 world = parent * node.mTransformation;
    for (unsigned m = 0; m < node.mNumMeshes; ++m) {
      require(node.mMeshes[m] < scene_.mNumMeshes, "mesh file '{}': node '{}' names mesh {} of {}", file_.string(),
              node.mName.C_Str(), node.mMeshes[m], scene_.mNumMeshes);
      addPart(node, *scene_.mMeshes[node.mMeshes[m]], world);
    }
    for (unsigned c = 0; c < node.mNumChildren; ++c) visit(*node.mChildren[c], world);
  }

  Vec3f toWorld(const aiMatrix4x4& world, const aiVector3D& p) const {
    const aiVector3D w = world * p;
    Vec3f v(w.x, w.y, w.z);
    if (options_.up_axis == "z") v = Vec3f(v.x(), v.z(), -v.y());  // z-up → y-up: rotate -90° about x
    return v * static_cast<float>(options_.unit_scale);
  }

  void addPart(const aiNode& node, const aiMesh& mesh, const aiMatrix4x4& world) {
    if (!(mesh.mPrimitiveTypes & (aiPrimitiveType_TRIANGLE | aiPrimitiveType_POLYGON))) return;  // points, lines
    MeshPart part;
    part.node_name = node.mName.C_Str();
    part.mesh_name = mesh.mName.C_Str();
    part.positions.reserve(mesh.mNumVertices);
    for (unsigned i = 0; i < mesh.mNumVertices; ++i) part.positions.push_back(toWorld(world, mesh.mVertices[i]));
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices < 3) continue;  // stray point/line in a mixed mesh
      require(face.mNumIndices == 3,
              "mesh file '{}': mesh '{}' face {} has {} vertices: expected triangles (set triangulate: true)",
              file_.string(), part.mesh_name, f, face.mNumIndices);
      std::array<std::uint32_t, 3> tri{};
      for (int k = 0; k < 3; ++k) {
        require(face.mIndices[k] < mesh.mNumVertices, "mesh file '{}': mesh '{}' face {} index {} of {} vertices",
                file_.string(), part.mesh_name, f, face.mIndices[k], mesh.mNumVertices);
        tri[k] = face.mIndices[k];
      }
      part.triangles.push_back(tri);
    }
    if (mesh.HasVertexColors(0)) {
      part.colors.reserve(mesh.mNumVertices);
      for (unsigned i = 0; i < mesh.mNumVertices; ++i) {
        const aiColor4D& c = mesh.mColors[0][i];
        part.colors.push_back({toByte(c.r), toByte(c.g), toByte(c.b)});
      }
    }
    if (mesh.mMaterialIndex < scene_.mNumMaterials) readMaterial(*scene_.mMaterials[mesh.mMaterialIndex], part);
    if (part.texture >= 0 && mesh.HasTextureCoords(0)) {
      part.uvs.reserve(mesh.mNumVertices);
      for (unsigned i = 0; i < mesh.mNumVertices; ++i)
        part.uvs.emplace_back(mesh.mTextureCoords[0][i].x, mesh.mTextureCoords[0][i].y);
    } else {
      part.texture = -1;  // a texture without uvs cannot be mapped
    }
    out_.parts.push_back(std::move(part));
  }

  void readMaterial(const aiMaterial& material, MeshPart& part) {
    aiColor4D c;
    if (material.Get(AI_MATKEY_BASE_COLOR, c) == AI_SUCCESS || material.Get(AI_MATKEY_COLOR_DIFFUSE, c) == AI_SUCCESS)
      part.diffuse = {toByte(c.r), toByte(c.g), toByte(c.b)};
    aiString path;
    if (material.GetTexture(aiTextureType_BASE_COLOR, 0, &path) != AI_SUCCESS &&
        material.GetTexture(aiTextureType_DIFFUSE, 0, &path) != AI_SUCCESS)
      return;
    part.texture = textureIndex(path.C_Str());
  }

  // Index of the decoded texture, -1 (with a warning) if it cannot be read: a mesh whose
  // texture files were not shipped still imports, with its material colours.
  int textureIndex(const std::string& ref) {
    if (auto it = texture_of_.find(ref); it != texture_of_.end()) return it->second;
    cv::Mat rgb;
    try {
      rgb = decodeTexture(ref);
    } catch (const std::exception& e) {
      spdlog::warn("mesh file '{}': texture '{}' not used: {}", file_.string(), ref, e.what());
    }
    int index = -1;
    if (!rgb.empty()) {
      index = static_cast<int>(out_.textures.size());
      out_.textures.push_back(rgb);
    }
    texture_of_[ref] = index;
    return index;
  }

  cv::Mat decodeTexture(const std::string& ref) const {
    if (const aiTexture* tex = scene_.GetEmbeddedTexture(ref.c_str())) {
      if (tex->mHeight == 0) {  // compressed (png, jpg): mWidth bytes
        const cv::Mat bytes(1, static_cast<int>(tex->mWidth), CV_8UC1, const_cast<aiTexel*>(tex->pcData));
        const cv::Mat img = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
        require(!img.empty(), "embedded image cannot be decoded");
        return toRgb8(img);
      }
      // Raw aiTexel rows are b, g, r, a.
      const cv::Mat bgra(static_cast<int>(tex->mHeight), static_cast<int>(tex->mWidth), CV_8UC4,
                         const_cast<aiTexel*>(tex->pcData));
      return toRgb8(bgra);
    }
    fs::path p(ref);
    if (p.is_relative()) p = file_.parent_path() / p;
    return toRgb8(readImage(p));
  }

  const aiScene& scene_;
  const fs::path& file_;
  const MeshImportOptions& options_;
  LoadedMesh out_;
  std::map<std::string, int> texture_of_;
};

}  // namespace

LoadedMesh loadMeshFile(const fs::path& file, const MeshImportOptions& options) {
  options.validate();
  require(fs::exists(file), "mesh file '{}' does not exist", file.string());
  require(fs::is_regular_file(file), "mesh file '{}' is not a regular file", file.string());
  const std::string ext = lowercaseExtension(file);
  const auto& exts = supportedMeshExtensions();
  if (std::find(exts.begin(), exts.end(), ext) == exts.end())
    fail("mesh file '{}': extension '{}' is not supported (expected one of {})", file.string(), ext,
         fmt::join(exts, ", "));

  Assimp::Importer importer;
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  unsigned flags = aiProcess_ValidateDataStructure | aiProcess_SortByPType | aiProcess_FlipUVs;
  if (options.triangulate) flags |= aiProcess_Triangulate;
  if (options.join_identical_vertices) flags |= aiProcess_JoinIdenticalVertices;
  const aiScene* scene = nullptr;
  try {
    scene = importer.ReadFile(file.string(), flags);
  } catch (const std::exception& e) {  // assimp reports through ReadFile, but be safe
    fail("mesh file '{}' cannot be read: {}", file.string(), e.what());
  }
  // A file with only points or lines parses but fails validation for having no mesh.
  const std::string error = importer.GetErrorString();
  require(scene != nullptr || error.find("mNumMeshes is 0") == std::string::npos,
          "mesh file '{}' contains no triangles", file.string());
  require(scene != nullptr && scene->mRootNode != nullptr,
          "mesh file '{}' cannot be read (corrupt, truncated or not a {} file): {}", file.string(), ext, error);
  require(scene->mNumMeshes > 0, "mesh file '{}' contains no triangles", file.string());
  require(!(scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE), "mesh file '{}' is incomplete (corrupt or truncated)",
          file.string());
  return Flattener(*scene, file, options).run();
}

}  // namespace tango::sim::detail
