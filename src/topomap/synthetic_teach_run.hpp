#pragma once
// A generated teach run for tests, benchmarks and demos without the simulator: a camera
// sliding sideways past three rows of flat objects on a long panorama, `step_px` pixels
// per frame. Every frame has RGB, planar depth and instance ids, so the gt back-ends
// and the whole map / localiser / planner stack run on it.
#include <cstdint>
#include <opencv2/core/types.hpp>
#include <string>
#include <vector>

#include "core/config_key.hpp"
#include "core/observation.hpp"

namespace tango::topomap {

struct SyntheticTeachConfig {
  int image_count = 40;   // frames
  int width = 320;        // pixels
  int height = 240;       // pixels
  int step_px = 24;       // camera shift per frame along the panorama
  bool with_floor = false;  // a floor band (instance 1) under everything
  std::uint64_t seed = 1;
  void validate(const ConfigKey& key = {}) const;
  template <class V>
  void visit(V&& v) {
    v("image_count", image_count, "frames");
    v("width", width, "image width, pixels");
    v("height", height, "image height, pixels");
    v("step_px", step_px, "camera shift per frame, pixels");
    v("with_floor", with_floor, "add a floor band (instance 1)");
    v("seed", seed, "random seed of the object layout");
  }
};

struct SyntheticObject {
  std::uint32_t id = 0;  // >= 2 (1 is the floor)
  cv::Rect rect;         // panorama pixels
  float depth_m = 3.f;
};

struct SyntheticTeachRun {
  SyntheticTeachConfig config;
  std::vector<SyntheticObject> objects;
  std::vector<Observation> frames;
  std::uint32_t goal_instance_id = 0;  // the object nearest the last frame's centre
};

SyntheticTeachRun makeSyntheticTeachRun(const SyntheticTeachConfig& config);
// The view at panorama offset `offset_px` (frame k is offset k·step_px); offsets
// between frames give query views the map never saw exactly.
Observation renderSyntheticView(const SyntheticTeachRun& run, int offset_px);

}  // namespace tango::topomap
