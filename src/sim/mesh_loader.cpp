#include "sim/mesh_loader.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <cstring>
#include <type_traits>
#include <map>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"
#include "core/image_io.hpp"
#include "sim/gltf_probe.hpp"
#include "sim/isolated_call.hpp"

namespace tango::sim::detail {
namespace fs = std::filesystem;
namespace {

std::uint8_t toByte(float c) { return static_cast<std::uint8_t>(std::lround(std::clamp(c, 0.0f, 1.0f) * 255.0f)); }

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

// A texture as assimp holds it; decoded in the parent, so the child needs no OpenCV.
struct TexturePayload {
  enum Kind : std::uint8_t { kEncoded, kBgra, kFile };
  std::string ref;    // as the material names it
  Kind kind = kFile;
  int width = 0, height = 0;  // kBgra
  std::string bytes;  // kEncoded: png/jpg bytes; kBgra: texels; kFile: resolved path
};

struct RawMesh {
  LoadedMesh mesh;  // part.texture indexes payloads; mesh.textures empty
  std::vector<TexturePayload> payloads;
};

// Byte (de)serialisation of RawMesh between the parser process and the caller.
struct Writer {
  std::string out;
  template <class T>
  void pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  void str(const std::string& s) {
    pod(static_cast<std::uint64_t>(s.size()));
    out += s;
  }
  template <class T>  // T: plain values (std::array, fixed-size Eigen vectors)
  void vec(const std::vector<T>& v) {
    pod(static_cast<std::uint64_t>(v.size()));
    if (!v.empty()) out.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
};

struct Reader {
  const std::string& in;
  std::size_t at = 0;
  const char* take(std::size_t n) {
    invariant(n <= in.size() - at, "mesh parser reply truncated");
    at += n;
    return in.data() + at - n;
  }
  template <class T>
  T pod() {
    T v;
    std::memcpy(&v, take(sizeof(T)), sizeof(T));
    return v;
  }
  std::string str() {
    const auto n = pod<std::uint64_t>();
    return std::string(take(n), n);
  }
  template <class T>
  std::vector<T> vec() {
    const auto n = pod<std::uint64_t>();
    invariant(n <= (in.size() - at) / sizeof(T), "mesh parser reply truncated");
    std::vector<T> v(n);
    if (n > 0) std::memcpy(static_cast<void*>(v.data()), take(n * sizeof(T)), n * sizeof(T));  // data() may be null
    return v;
  }
};

std::string serialize(const RawMesh& raw) {
  Writer w;
  w.pod(static_cast<std::uint64_t>(raw.mesh.parts.size()));
  for (const auto& p : raw.mesh.parts) {
    w.str(p.node_name);
    w.str(p.mesh_name);
    w.vec(p.positions);
    w.vec(p.triangles);
    w.vec(p.colors);
    w.vec(p.uvs);
    w.pod(p.diffuse);
    w.pod(p.texture);
  }
  w.pod(static_cast<std::uint64_t>(raw.payloads.size()));
  for (const auto& t : raw.payloads) {
    w.str(t.ref);
    w.pod(t.kind);
    w.pod(t.width);
    w.pod(t.height);
    w.str(t.bytes);
  }
  return std::move(w.out);
}

RawMesh deserialize(const std::string& bytes) {
  Reader r{bytes};
  RawMesh raw;
  raw.mesh.parts.resize(r.pod<std::uint64_t>());
  for (auto& p : raw.mesh.parts) {
    p.node_name = r.str();
    p.mesh_name = r.str();
    p.positions = r.vec<Vec3f>();
    p.triangles = r.vec<std::array<std::uint32_t, 3>>();
    p.colors = r.vec<std::array<std::uint8_t, 3>>();
    p.uvs = r.vec<Vec2f>();
    p.diffuse = r.pod<std::array<std::uint8_t, 3>>();
    p.texture = r.pod<int>();
  }
  raw.payloads.resize(r.pod<std::uint64_t>());
  for (auto& t : raw.payloads) {
    t.ref = r.str();
    t.kind = r.pod<TexturePayload::Kind>();
    t.width = r.pod<int>();
    t.height = r.pod<int>();
    t.bytes = r.str();
  }
  return raw;
}

cv::Mat decodeTexture(const TexturePayload& t) {
  switch (t.kind) {
    case TexturePayload::kEncoded: return toRgb8(decodeImage(t.bytes, "(embedded)"));
    case TexturePayload::kBgra:
      require(t.width > 0 && t.height > 0 && static_cast<long long>(t.width) * t.height <= kMaxImagePixels &&
                  t.bytes.size() == std::size_t(t.width) * t.height * 4,
              "embedded raw image of {} x {} pixels has a bad size", t.width, t.height);
      return toRgb8(cv::Mat(t.height, t.width, CV_8UC4, const_cast<char*>(t.bytes.data())));
    case TexturePayload::kFile: return toRgb8(readImage(t.bytes));
  }
  fail("unknown texture payload kind {}", static_cast<int>(t.kind));
}

// Collects parts depth-first and each referenced texture once (as a payload).
class Flattener {
 public:
  Flattener(const aiScene& scene, const fs::path& file, const MeshImportOptions& options)
      : scene_(scene), file_(file), options_(options) {}

  RawMesh run() {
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
    if (options_.up_axis == UpAxis::kZ) v = Vec3f(v.x(), v.z(), -v.y());  // z-up → y-up: rotate -90° about x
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
    if (part.texture >= 0 && mesh.HasTextureCoords(0)) {  // uvs kept until the parent knows it decodes
      part.uvs.reserve(mesh.mNumVertices);
      for (unsigned i = 0; i < mesh.mNumVertices; ++i)
        part.uvs.emplace_back(mesh.mTextureCoords[0][i].x, mesh.mTextureCoords[0][i].y);
    } else {
      part.texture = -1;  // a texture without uvs cannot be mapped
    }
    out_.mesh.parts.push_back(std::move(part));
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

  // Index of the texture's payload; images are decoded by the parent (decodeTexture).
  int textureIndex(const std::string& ref) {
    if (auto it = texture_of_.find(ref); it != texture_of_.end()) return it->second;
    TexturePayload payload;
    payload.ref = ref;
    if (const aiTexture* tex = scene_.GetEmbeddedTexture(ref.c_str())) {
      const auto* data = reinterpret_cast<const char*>(tex->pcData);
      if (tex->mHeight == 0) {  // compressed (png, jpg): mWidth bytes
        payload.kind = TexturePayload::kEncoded;
        payload.bytes.assign(data, tex->mWidth);
      } else {  // raw aiTexel rows: b, g, r, a
        payload.kind = TexturePayload::kBgra;
        payload.width = static_cast<int>(tex->mWidth);
        payload.height = static_cast<int>(tex->mHeight);
        payload.bytes.assign(data, std::size_t{tex->mWidth} * tex->mHeight * 4);
      }
    } else {
      fs::path p(ref);
      if (p.is_relative()) p = file_.parent_path() / p;
      payload.kind = TexturePayload::kFile;
      payload.bytes = p.string();
    }
    const int index = static_cast<int>(out_.payloads.size());
    out_.payloads.push_back(std::move(payload));
    texture_of_[ref] = index;
    return index;
  }

  const aiScene& scene_;
  const fs::path& file_;
  const MeshImportOptions& options_;
  RawMesh out_;
  std::map<std::string, int> texture_of_;
};

// Runs assimp on the file and flattens its scene (in the parser process).
RawMesh parseWithAssimp(const fs::path& file, const MeshImportOptions& options) {
  const std::string ext = lowercaseExtension(file);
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

}  // namespace

std::string lowercase(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::string lowercaseExtension(const fs::path& file) { return lowercase(file.extension().string()); }

LoadedMesh loadMeshFile(const fs::path& file, const MeshImportOptions& options) {
  options.validate();
  require(fs::exists(file), "mesh file '{}' does not exist", file.string());
  require(fs::is_regular_file(file), "mesh file '{}' is not a regular file", file.string());
  const std::string ext = lowercaseExtension(file);
  const auto& exts = supportedMeshExtensions();
  if (std::find(exts.begin(), exts.end(), ext) == exts.end())
    fail("mesh file '{}': extension '{}' is not supported (expected one of {})", file.string(), ext,
         fmt::join(exts, ", "));
  checkGltfTextures(file);

  // assimp runs in a child process: on some corrupt files it loops forever or aborts.
  IsolationLimits limits;
  limits.timeout_s = options.parserTimeout(fs::file_size(file));
  limits.memory_bytes = static_cast<std::size_t>(options.max_memory_mb) << 20;
  RawMesh raw = deserialize(runIsolated([&] { return serialize(parseWithAssimp(file, options)); }, limits,
                                        fmt::format("mesh file '{}'", file.string())));
  // Decode each texture once; one that cannot be read leaves its parts with their
  // material colour (a mesh whose texture files were not shipped still imports).
  std::vector<int> index_of_payload;
  for (const auto& t : raw.payloads) {
    int index = -1;
    try {
      raw.mesh.textures.push_back(decodeTexture(t));
      index = static_cast<int>(raw.mesh.textures.size()) - 1;
    } catch (const std::exception& e) {
      spdlog::warn("mesh file '{}': texture '{}' not used: {}", file.string(), t.ref, e.what());
    }
    index_of_payload.push_back(index);
  }
  for (auto& part : raw.mesh.parts) {
    if (part.texture >= 0) {
      invariant(part.texture < static_cast<int>(index_of_payload.size()), "mesh parser reply inconsistent");
      part.texture = index_of_payload[part.texture];
    }
    if (part.texture < 0) part.uvs.clear();
  }
  return std::move(raw.mesh);
}

}  // namespace tango::sim::detail
