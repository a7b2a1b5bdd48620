#include "topomap/teach_run.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "core/atomic_file.hpp"
#include "core/config.hpp"
#include "core/error.hpp"
#include "core/frame_folder.hpp"
#include "core/json_reader.hpp"
#include "core/npy.hpp"
#include "perception/segment_matcher.hpp"
#include "perception/segmenter.hpp"
#include "topomap/global_planner.hpp"

namespace fs = std::filesystem;

namespace tango::topomap {
namespace {
std::string frameName(int i, const char* ext) { return fmt::format("{:05d}.{}", i, ext); }
}  // namespace

bool isBenchmarkEpisodeFolder(const fs::path& dir) {
  const fs::path ep = dir / "episode.json";
  return fs::is_regular_file(ep) && readTextFile(ep.string()).find("\"tango-episode\"") != std::string::npos;
}

TeachRun loadTeachRun(const fs::path& dir) {
  require(fs::is_directory(dir), "teach run '{}': no such folder", dir.string());
  TeachRun run;
  run.source = dir.string();
  const fs::path ep = dir / "episode.json";
  // A benchmark episode folder has its own validated loader, in the simulator's stage.
  require(!isBenchmarkEpisodeFolder(dir),
          "'{}' is a benchmark episode folder: it is read by the simulator build of tango (eval::loadTeachFolder)",
          dir.string());
  if (fs::exists(ep)) {
    const nlohmann::json j = parseJsonText(readTextFile(ep.string()), ep.string());
    require(j.is_object(), "'{}': expected a JSON object", ep.string());
    // Any other "format" is a file tango does not know: refuse it rather than guess.
    require(!j.contains("format"), "'{}': unknown format {} (a benchmark episode's is \"tango-episode\")",
            ep.string(), j.contains("format") ? j.at("format").dump() : "");
    const JsonReader r{ep.string()};
    if (j.contains("camera")) r.config(j, "camera", "camera", run.camera);
    if (j.contains("goal_instance_id") && !j.at("goal_instance_id").is_null())
      run.goal_instance_id = r.uint32(j, "goal_instance_id", "goal_instance_id");
  }
  run.camera.validate();
  for (int i = 0;; ++i) {
    const fs::path rgb_path = dir / "images" / frameName(i, "png");
    if (!fs::exists(rgb_path)) break;
    Observation obs;
    obs.rgb = readRgbFile(rgb_path);
    require(obs.rgb.cols == run.camera.width && obs.rgb.rows == run.camera.height,
            "'{}' is {}x{}: the camera is {}x{}", rgb_path.string(), obs.rgb.cols, obs.rgb.rows, run.camera.width,
            run.camera.height);
    const fs::path inst_path = dir / "instances" / frameName(i, "png");
    if (fs::exists(inst_path)) {
      const cv::Mat ids = readImage(inst_path);
      require(ids.type() == CV_16UC1 || ids.type() == CV_8UC1, "'{}': expected a 16-bit single-channel id image",
              inst_path.string());
      require(ids.size() == obs.rgb.size(), "'{}' is {}x{}: expected {}x{}", inst_path.string(), ids.cols, ids.rows,
              obs.rgb.cols, obs.rgb.rows);
      ids.convertTo(obs.instances, CV_32SC1);
    }
    const fs::path depth_path = dir / "depth" / frameName(i, "npy");
    if (fs::exists(depth_path)) {
      obs.depth = readNpy(depth_path);
      require(obs.depth.type() == CV_32FC1 && obs.depth.size() == obs.rgb.size(),
              "'{}': expected float32 depth of {}x{}", depth_path.string(), obs.rgb.cols, obs.rgb.rows);
    }
    run.frames.push_back(std::move(obs));
  }
  require(!run.frames.empty(), "teach run '{}': no images/00000.png", dir.string());
  return run;
}

void saveTeachRun(const TeachRun& run, const fs::path& dir) {
  for (std::size_t i = 0; i < run.frames.size(); ++i) {
    const Observation& obs = run.frames[i];
    validateObservation(obs, "save teach run");
    cv::Mat bgr;
    cv::cvtColor(obs.rgb, bgr, cv::COLOR_RGB2BGR);
    writeImageAtomic(dir / "images" / frameName(static_cast<int>(i), "png"), bgr);
    if (!obs.instances.empty()) {
      double lo, hi;
      cv::minMaxLoc(obs.instances, &lo, &hi);
      require(lo >= 0 && hi <= 65535, "save teach run: instance ids {}..{} do not fit 16 bits", lo, hi);
      cv::Mat ids;
      obs.instances.convertTo(ids, CV_16UC1);
      writeImageAtomic(dir / "instances" / frameName(static_cast<int>(i), "png"), ids);
    }
    if (!obs.depth.empty()) writeNpy(dir / "depth" / frameName(static_cast<int>(i), "npy"), obs.depth);
  }
  CameraConfig camera = run.camera;
  nlohmann::json j = {{"camera", toJson(fieldsOf(camera))}};
  j["goal_instance_id"] = run.goal_instance_id ? nlohmann::json(*run.goal_instance_id) : nlohmann::json(nullptr);
  writeFileAtomic(dir / "episode.json", j.dump(2));
}

TopoMap buildMapForTeachRun(const TeachRun& run, const perception::PerceptionConfig& perception,
                            const MapBuildConfig& config, const BuildProgress& progress) {
  perception::PerceptionContext context{run.camera, nullptr};
  const auto segmenter = perception::makeSegmenter(perception, context);
  const auto matcher = perception::makeSegmentMatcher(perception, context);
  MapMetadata meta;
  meta.camera = run.camera;
  meta.perception = perception;
  meta.goal_instance_id = run.goal_instance_id;
  meta.source = run.source;
  TopoMap map = buildMap(run.frames, *segmenter, *matcher, config, meta, progress);
  const Observation& last = run.frames.back();
  if (run.goal_instance_id && !last.instances.empty()) {
    const cv::Mat goal_mask = (last.instances == static_cast<int>(*run.goal_instance_id));
    if (auto goal = selectGoalNode(map, map.imageCount() - 1, goal_mask)) map.meta.goal_node = goal->node;
  }
  return map;
}

}  // namespace tango::topomap
