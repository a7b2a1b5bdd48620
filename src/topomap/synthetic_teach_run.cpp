#include "topomap/synthetic_teach_run.hpp"

#include <random>

#include "core/error.hpp"

namespace tango::topomap {

void SyntheticTeachConfig::validate(const ConfigKey& key) const {
  require(image_count >= 1, "{} = {}: expected >= 1", key("image_count"), image_count);
  require(width >= 32 && height >= 32, "{} x {} = {} x {}: expected >= 32 x 32", key("width"), key("height"), width,
          height);
  require(step_px >= 1 && step_px < width, "{} = {}: expected 1..{}", key("step_px"), step_px, width - 1);
}

namespace {
cv::Vec3b colourOf(std::uint32_t id) {
  std::uint64_t h = (id + 1) * 0x9E3779B97F4A7C15ull;
  h ^= h >> 29;
  return cv::Vec3b(static_cast<uchar>(40 + h % 200), static_cast<uchar>(40 + (h >> 8) % 200),
                   static_cast<uchar>(40 + (h >> 16) % 200));
}
}  // namespace

SyntheticTeachRun makeSyntheticTeachRun(const SyntheticTeachConfig& config) {
  config.validate();
  SyntheticTeachRun run;
  run.config = config;
  std::mt19937_64 rng(config.seed);
  const int pano_width = config.width + config.step_px * (config.image_count - 1);
  const int h = config.height;
  // Three rows of objects with gaps above the floor band; sizes scale with the image.
  const int rows[3][2] = {{h / 24, h * 7 / 24}, {h * 8 / 24, h * 13 / 24}, {h * 14 / 24, h * 19 / 24}};
  std::uint32_t next_id = 2;
  for (const auto& band : rows) {
    auto uni = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
    // Cluttered like a real room: narrow objects, small gaps, so every frame step
    // changes the set of visible instances.
    int x = uni(0, config.width / 8);
    while (x < pano_width) {
      const int w = uni(config.width / 16, config.width / 6);
      const int y0 = band[0] + uni(0, (band[1] - band[0]) / 4);
      const int y1 = band[1] - uni(0, (band[1] - band[0]) / 4);
      run.objects.push_back({next_id++, cv::Rect(x, y0, w, y1 - y0),
                             static_cast<float>(std::uniform_real_distribution<double>(2.0, 6.0)(rng))});
      x += w + uni(config.width / 64, config.width / 16);
    }
  }
  for (int k = 0; k < config.image_count; ++k) run.frames.push_back(renderSyntheticView(run, k * config.step_px));
  // Goal: the object whose centre is nearest the last frame's centre, fully visible.
  const double cx = (config.image_count - 1) * config.step_px + config.width / 2.0;
  double best = 1e18;
  for (const auto& o : run.objects) {
    const double d = std::abs(o.rect.x + o.rect.width / 2.0 - cx) + std::abs(o.rect.y + o.rect.height / 2.0 - h / 2.0);
    if (d < best) best = d, run.goal_instance_id = o.id;
  }
  return run;
}

Observation renderSyntheticView(const SyntheticTeachRun& run, int offset_px) {
  const auto& c = run.config;
  Observation obs;
  obs.rgb.create(c.height, c.width, CV_8UC3);
  obs.rgb.setTo(cv::Scalar(200, 200, 205));
  obs.depth.create(c.height, c.width, CV_32FC1);
  obs.depth.setTo(8.0f);
  obs.instances.create(c.height, c.width, CV_32SC1);
  obs.instances.setTo(0);
  const cv::Rect view(0, 0, c.width, c.height);
  if (c.with_floor) {
    const cv::Rect floor(0, c.height * 10 / 12, c.width, c.height - c.height * 10 / 12);
    obs.instances(floor).setTo(1);
    obs.rgb(floor).setTo(cv::Scalar(120, 100, 80));
    for (int r = floor.y; r < c.height; ++r)  // floor depth: nearer towards the bottom
      obs.depth.row(r).setTo(static_cast<float>(1.0 + 3.0 * (c.height - r) / (c.height - floor.y)));
  }
  for (const auto& o : run.objects) {
    const cv::Rect r = cv::Rect(o.rect.x - offset_px, o.rect.y, o.rect.width, o.rect.height) & view;
    if (r.area() == 0) continue;
    obs.instances(r).setTo(static_cast<int>(o.id));
    obs.depth(r).setTo(o.depth_m);
    const cv::Vec3b col = colourOf(o.id);
    obs.rgb(r).setTo(cv::Scalar(col[0], col[1], col[2]));
    // A stripe pattern fixed to the object, so appearance-based matchers have texture.
    for (int x = r.x; x < r.x + r.width; ++x)
      if (((x + offset_px - o.rect.x) / 6) % 2 == 0) obs.rgb(cv::Rect(x, r.y, 1, r.height)).setTo(cv::Scalar(col[2], col[0], col[1]));
  }
  return obs;
}

}  // namespace tango::topomap
