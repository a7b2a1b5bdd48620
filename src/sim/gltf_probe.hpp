#pragma once
// Checks on a glTF/GLB file made before assimp parses it (internal to sim).
#include <filesystem>

namespace tango::sim::detail {

// tango::Error naming the file when its textures are Basis Universal compressed (HM3D's
// *.basis.glb files: extension KHR_texture_basisu or GOOGLE_texture_basis, or images of
// type image/ktx2 or image/basis), which tango cannot decode: the message names HM3D's
// plain-glb release instead. Other files, and files of other extensions, pass.
void checkGltfTextures(const std::filesystem::path& file);

}  // namespace tango::sim::detail
