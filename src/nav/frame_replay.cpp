#include "nav/frame_replay.hpp"

#include <cmath>
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "core/atomic_file.hpp"
#include "core/depth_image.hpp"
#include "core/error.hpp"
#include "core/frame_folder.hpp"
#include "nav/nav_step_json.hpp"
#include "nav/step_panel.hpp"

namespace fs = std::filesystem;

namespace tango::nav {

ReplaySummary replayFrames(Navigator& navigator, const ReplayOptions& options, const fs::path& out_dir,
                           const std::function<void()>& progress) {
  const std::vector<fs::path> files = listFrameFiles(options.frames);
  if (!options.depth.empty())
    require(fs::is_directory(options.depth), "depth '{}': no such folder", options.depth.string());
  if (options.rate_hz)
    require(std::isfinite(*options.rate_hz) && *options.rate_hz > 0, "replay rate {} Hz: expected > 0",
            *options.rate_hz);
  control::BevConfig bev = navigator.config().tango.bev;  // as the controller draws it
  bev.camera_height_m = navigator.config().camera.height_m;
  ReplaySummary summary;
  std::string lines;
  for (std::size_t i = 0; i < files.size(); ++i) {
    NavFrame frame;
    frame.image = readRgbFile(files[i]);
    if (!options.depth.empty()) frame.depth = readDepthFile(depthFileFor(options.depth, files[i]));
    frame.intrinsics = options.intrinsics;
    if (options.rate_hz) frame.timestamp_s = static_cast<double>(i) / *options.rate_hz;
    NavStep step;
    try {
      step = navigator.step(frame);
    } catch (const Error& e) {
      fail("frame '{}': {}", files[i].string(), e.what());
    }
    nlohmann::json line = {{"frame", files[i].filename().string()}, {"index", i}};
    line["t"] = frame.timestamp_s ? nlohmann::json(*frame.timestamp_s) : nlohmann::json(nullptr);
    line.update(navStepJson(step));
    lines += line.dump() + "\n";
    if (step.arrived && !summary.first_arrived) summary.first_arrived = static_cast<int>(i);
    if (options.panels)
      writeImageAtomic(out_dir / "panels" / (files[i].stem().string() + ".png"),
                       navStepPanel(step, frame.image, cv::Mat(), bev,
                                    fmt::format("{} {} {}{}", files[i].filename().string(),
                                                control::toString(step.control.acting), enumName(step.localization),
                                                step.arrived ? " arrived" : "")));
    ++summary.frames;
    if (progress) progress();
  }
  writeFileAtomic(out_dir / "steps.jsonl", lines);
  return summary;
}

}  // namespace tango::nav
