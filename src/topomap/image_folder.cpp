#include "topomap/image_folder.hpp"

#include <cmath>
#include <numbers>

#include "core/depth_image.hpp"
#include "core/error.hpp"
#include "core/frame_folder.hpp"

namespace fs = std::filesystem;

namespace tango::topomap {

CameraConfig imageFolderCamera(const ImageFolderCamera& camera, int width, int height) {
  CameraConfig c;
  c.width = width;
  c.height = height;
  for (const auto* v : {&camera.fx, &camera.fy, &camera.cx, &camera.cy, &camera.hfov_deg})
    require(!v->has_value() || std::isfinite(**v), "camera: a value is not finite");
  if (camera.fx) {
    require(*camera.fx > 0, "camera fx = {}: expected > 0 pixels", *camera.fx);
    require(!camera.fy || *camera.fy > 0, "camera fy = {}: expected > 0 pixels", camera.fy.value_or(0));
    c.hfov_deg = 2.0 * std::atan(width / (2.0 * *camera.fx)) * 180.0 / std::numbers::pi;
  } else if (camera.hfov_deg) {
    c.hfov_deg = *camera.hfov_deg;
  }
  c.validate();
  return c;
}

TeachRun loadImageFolder(const fs::path& images, const fs::path& depth_dir, const ImageFolderCamera& camera) {
  const std::vector<fs::path> files = listFrameFiles(images);
  if (!depth_dir.empty()) require(fs::is_directory(depth_dir), "depth '{}': no such folder", depth_dir.string());
  TeachRun run;
  run.source = images.string();
  run.frames.reserve(files.size());
  for (const fs::path& file : files) {
    Observation obs;
    obs.rgb = readRgbFile(file);
    if (!run.frames.empty()) {
      const cv::Mat& first = run.frames.front().rgb;
      require(obs.rgb.size() == first.size(), "'{}' is {}x{}: the first frame '{}' is {}x{} (one camera per run)",
              file.string(), obs.rgb.cols, obs.rgb.rows, files.front().filename().string(), first.cols, first.rows);
    }
    if (!depth_dir.empty()) {
      const fs::path depth_file = depthFileFor(depth_dir, file);
      obs.depth = readDepthFile(depth_file);
      require(obs.depth.size() == obs.rgb.size(), "'{}' is {}x{}: its frame '{}' is {}x{}", depth_file.string(),
              obs.depth.cols, obs.depth.rows, file.filename().string(), obs.rgb.cols, obs.rgb.rows);
    }
    run.frames.push_back(std::move(obs));
  }
  run.camera = imageFolderCamera(camera, run.frames.front().rgb.cols, run.frames.front().rgb.rows);
  return run;
}

}  // namespace tango::topomap
