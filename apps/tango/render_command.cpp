// `tango render`: one view of a procedural house as a PNG panel (rgb | depth |
// instances), or a top-down picture of the whole house.
#include <spdlog/spdlog.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <string>
#include <vector>

#include "command_registry.hpp"
#include "help_text.hpp"
#include "core/atomic_file.hpp"
#include "core/camera.hpp"
#include "core/config.hpp"
#include "core/error.hpp"
#include "sim/house_generator.hpp"
#include "sim/observation_panel.hpp"
#include "sim/renderer.hpp"

namespace tango::app {
namespace {

// What --config FILE and --set reach; the camera flags below are applied after them.
struct RenderSettings {
  sim::HouseConfig house;
  CameraConfig camera;
  sim::RenderConfig render;
  void validate(const ConfigKey& key = {}) const {
    house.validate(key / "house");
    camera.validate(key / "camera");
    render.validate(key / "render");
  }
  template <class V>
  void visit(V&& v) {
    v("house", house, "procedural house generator");
    v("camera", camera, "camera of the view");
    v("render", render, "renderer");
  }
};

struct RenderOptions {
  std::uint64_t seed = 0;
  std::optional<double> x, z;
  double yaw_deg = 0.0;
  std::optional<double> camera_height_m, hfov_deg, max_depth_m;
  std::optional<int> width, height;
  std::string out, config_file;
  std::vector<std::string> overrides;
  bool topdown = false;
  double metres_per_pixel = 0.02;
};

RenderSettings renderSettings(const RenderOptions& o) {
  RenderSettings settings;
  if (!o.config_file.empty()) loadYamlFile(settings, o.config_file);
  applyOverrides(settings, o.overrides);
  CameraConfig& c = settings.camera;
  if (o.camera_height_m) c.height_m = *o.camera_height_m;
  if (o.hfov_deg) c.hfov_deg = *o.hfov_deg;
  if (o.width) c.width = *o.width;
  if (o.height) c.height = *o.height;
  if (o.max_depth_m) c.max_depth_m = *o.max_depth_m;
  settings.validate();
  return settings;
}

void writeRgbPng(const std::string& path, const cv::Mat& rgb) {
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  writeImageAtomic(path, bgr);
}

void runRender(const RenderOptions& o) {
  require(std::filesystem::path(o.out).extension() == ".png", "render --out '{}': expected a .png path", o.out);
  require(o.x.has_value() == o.z.has_value(), "render: give both --x and --z, or neither");
  require(!o.x || (std::isfinite(*o.x) && std::isfinite(*o.z)), "render --x/--z: expected finite numbers");
  require(std::isfinite(o.yaw_deg), "render --yaw = {}: expected a finite number", o.yaw_deg);
  const RenderSettings settings = renderSettings(o);
  const CameraConfig& camera = settings.camera;
  const sim::Scene house = sim::generateHouse(o.seed, settings.house);
  const sim::Renderer renderer(house, settings.render);
  if (o.topdown) {
    require(std::isfinite(o.metres_per_pixel) && o.metres_per_pixel >= 0.002,
            "render --resolution = {}: expected >= 0.002 metres per pixel", o.metres_per_pixel);
    const Eigen::AlignedBox3f b = house.bounds();
    const Observation top = renderer.renderTopDown(b.min().x(), b.min().z(), b.max().x(), b.max().z(),
                                                   o.metres_per_pixel, b.max().y() + 0.01);
    writeRgbPng(o.out, top.rgb);
    spdlog::info("wrote top-down view of house {} ({} x {} px) to {}", o.seed, top.rgb.cols, top.rgb.rows, o.out);
    return;
  }
  Pose pose;
  if (o.x) {
    pose.position = Vec3d(*o.x, 0.0, *o.z);
  } else {
    pose.position = sim::roomCentres(house).front();
  }
  pose.yaw_rad = o.yaw_deg * std::numbers::pi / 180.0;
  const Observation obs = renderer.render(pose, camera);
  writeRgbPng(o.out, sim::observationPanel(obs, camera.max_depth_m));
  spdlog::info("wrote view of house {} at ({:.2f}, {:.2f}) yaw {:.1f} deg to {}", o.seed, pose.position.x(),
               pose.position.z(), o.yaw_deg, o.out);
}

CommandRegistrar reg("render", [](CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  auto* cmd = app.add_subcommand("render", "render a procedural house: a view as rgb | depth | instances, or top-down");
  cmd->add_option("--house", o->seed, "house seed")->required();
  cmd->add_option("--x", o->x, "agent x, metres (default: centre of the first room)");
  cmd->add_option("--z", o->z, "agent z, metres");
  cmd->add_option("--yaw", o->yaw_deg, "heading, degrees (0 faces -z, positive turns left)");
  cmd->add_option("--camera-height", o->camera_height_m,
                  withDefault("camera height above the floor, metres (camera.height_m)", CameraConfig{}.height_m));
  cmd->add_option("--hfov", o->hfov_deg, withDefault("horizontal field of view, degrees", CameraConfig{}.hfov_deg));
  cmd->add_option("--width", o->width, withDefault("image width, pixels", CameraConfig{}.width));
  cmd->add_option("--height", o->height, withDefault("image height, pixels", CameraConfig{}.height));
  cmd->add_option("--max-depth", o->max_depth_m, withDefault("depth range, metres", CameraConfig{}.max_depth_m));
  cmd->add_option("--config", o->config_file, "YAML file with house:, camera:, render: keys (the flags above win)");
  cmd->add_option("--set", o->overrides, "override a setting: key=value (house.*, camera.*, render.*)");
  cmd->add_flag("--topdown", o->topdown, "write a top-down view of the whole house instead");
  cmd->add_option("--resolution", o->metres_per_pixel,
                  withDefault("top-down metres per pixel", RenderOptions{}.metres_per_pixel));
  cmd->add_option("--out", o->out, "output PNG")->required();
  cmd->callback([o] { runRender(*o); });
});

}  // namespace
}  // namespace tango::app
