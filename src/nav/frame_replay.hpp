#pragma once
// Runs a Navigator over a folder of frames as a robot would receive them (in natural
// order, core/frame_folder.hpp), for replaying a recorded run offline: one JSON line per
// frame in OUT/steps.jsonl and, if asked, a step panel per frame in OUT/panels/.
#include <filesystem>
#include <functional>
#include <optional>

#include "nav/navigator.hpp"

namespace tango::nav {

struct ReplayOptions {
  std::filesystem::path frames;         // PNG / JPG frames
  std::filesystem::path depth;          // optional: depth files of the same stems (core/depth_image.hpp)
  std::optional<Intrinsics> intrinsics;  // of every frame (none: the Navigator's camera)
  std::optional<double> rate_hz;        // frame i is stamped i / rate_hz s (none: no timestamps)
  bool panels = false;                  // write OUT/panels/<frame stem>.png
};

struct ReplaySummary {
  int frames = 0;
  std::optional<int> first_arrived;  // index of the first frame with arrived = true
};

// Writes OUT/steps.jsonl ({"frame": name, "index": i, "t": seconds or null, ...navStepJson})
// atomically after the last frame, panels (each atomically) as they are made. tango::Error
// naming the frame on an unreadable frame or depth or a bad step (steps.jsonl is not
// written then). `progress` is called after each frame.
ReplaySummary replayFrames(Navigator& navigator, const ReplayOptions& options, const std::filesystem::path& out_dir,
                           const std::function<void()>& progress = {});

}  // namespace tango::nav
