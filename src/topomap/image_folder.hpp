#pragma once
// A teach run from one's own camera: a folder of PNG / JPEG frames in natural order
// (core/frame_folder.hpp), any size, with an optional parallel folder of depth files.
#include <filesystem>
#include <optional>

#include "core/camera.hpp"
#include "topomap/teach_run.hpp"

namespace tango::topomap {

struct ImageFolderCamera {
  std::optional<double> hfov_deg;  // horizontal field of view, degrees
  std::optional<double> fx, fy, cx, cy;  // pinhole intrinsics, pixels (fx decides the map's hfov)
};

// The teach camera of `width` × `height` frames: hfov from fx, else from hfov_deg, else
// CameraConfig's default. tango::Error on non-positive or non-finite values.
CameraConfig imageFolderCamera(const ImageFolderCamera& camera, int width, int height);

// Every frame of `images` (RGB from PNG / JPEG), each with its depth from `depth_dir`
// when that is not empty (core/depth_image.hpp encodings; a frame without its depth
// file is an error). tango::Error naming the file on an unreadable or missing frame
// (including a gap in the numbering), a depth of another size, or frames of different
// sizes: a map is never built from fewer frames than the folder holds.
TeachRun loadImageFolder(const std::filesystem::path& images, const std::filesystem::path& depth_dir,
                         const ImageFolderCamera& camera);

}  // namespace tango::topomap
