// The robot's path end to end: an eval run drives a generated episode (TANGO on gt-metric,
// so the path reliably reaches the goal and the test checks the replay, not the driving);
// the robot-camera frames along the path its agent took are written as a camera driver
// would (BGR PNGs, uint16 millimetre depth, unpadded names), the map is built from the
// teach images with `tango map build --images`, and `tango navigate` replays the frames
// and reaches `arrived`.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "core/atomic_file.hpp"
#include "eval/episode_runner.hpp"
#include "sim/episode_generator.hpp"
#include "sim/house_generator.hpp"
#include "test_util.hpp"

namespace tango {
namespace {
namespace fs = std::filesystem;

void writeCameraFrame(const Observation& obs, const fs::path& dir, const std::string& name) {
  cv::Mat bgr, mm;
  cv::cvtColor(obs.rgb, bgr, cv::COLOR_RGB2BGR);
  writeImageAtomic(dir / "rgb" / (name + ".png"), bgr);
  obs.depth.convertTo(mm, CV_16U, 1000.0);
  writeImageAtomic(dir / "depth" / (name + ".png"), mm);
}

TEST(NavigateReplay, FramesAlongTheEvalAgentsPathReachArrived) {
  const fs::path dir = test::tempDir("replay");
  const eval::World world(sim::generateHouse(3), sim::NavMeshConfig{}, sim::RenderConfig{});
  const sim::EpisodeSceneContext ctx{world.scene, world.navmesh, world.renderer, {}, "replay"};
  // Full-size (320x240) images: at 160x120 the classical matcher loses the view near the
  // goal in this house.
  const sim::Episode episode = sim::generateEpisodes(ctx, 1, 7, sim::EpisodeConfig{}).at(0);
  const std::vector<Observation> teach = sim::renderTeachRun(world.renderer, episode);

  // The eval's run: TANGO steered by simulator geodesics.
  eval::EvalConfig config;
  config.success_distance_m = 0.5;  // drive close to the goal, as a robot asked to arrive would
  eval::EpisodeRunner runner(world, episode, teach, config);
  eval::RunTrace trace;
  const eval::EpisodeResult result = runner.run({episode.id, nav::ControllerKind::kTango, nav::GoalSourceKind::kGtMetric, sim::Difficulty::kEasy,
                                                       eval::GoalKind::kTeach, 300},
                                                      &trace);
  ASSERT_TRUE(result.success()) << result.error << " after " << result.steps << " steps, " << result.final_geodesic_m
                               << " m from the goal (started " << result.start_geodesic_m << " m)";

  for (std::size_t i = 0; i < teach.size(); ++i) writeCameraFrame(teach[i], dir / "teach", "teach_" + std::to_string(i));
  Observation obs;
  for (std::size_t i = 0; i < trace.poses.size(); ++i) {
    world.renderer.render(trace.poses[i], episode.robot_camera, obs);
    writeCameraFrame(obs, dir / "robot", "frame_" + std::to_string(i));
  }
  const int goal_image = static_cast<int>(teach.size()) - 1;
  writeImageAtomic(dir / "goal.png", teach.back().instances == static_cast<int>(episode.goal_instance_id));

  const std::string camera = fmt::format(" --hfov {}", episode.teach_camera.hfov_deg);
  const test::CommandRun map = test::runTango("map build --images " + (dir / "teach" / "rgb").string() + " --depth " +
                                              (dir / "teach" / "depth").string() + camera +
                                              " --perception classical --quiet --out " + (dir / "map").string());
  ASSERT_EQ(map.exit_code, 0) << map.output;
  const test::CommandRun nav = test::runTango(
      "navigate --map " + (dir / "map").string() + " --goal image:" + std::to_string(goal_image) +
      ",mask:" + (dir / "goal.png").string() + " --frames " + (dir / "robot" / "rgb").string() + " --depth " +
      (dir / "robot" / "depth").string() + fmt::format(" --hfov {} --camera-height {}", episode.robot_camera.hfov_deg,
                                                        episode.robot_camera.height_m) +
      " --rate 5 -q --out " + (dir / "out").string());
  ASSERT_EQ(nav.exit_code, 0) << nav.output;

  std::ifstream in(dir / "out" / "steps.jsonl");
  std::vector<nlohmann::json> steps;
  for (std::string line; std::getline(in, line);) steps.push_back(nlohmann::json::parse(line));
  ASSERT_EQ(steps.size(), trace.poses.size());  // one line per frame
  int first_arrived = -1;
  for (std::size_t i = 0; i < steps.size(); ++i)
    if (steps[i].at("arrived").get<bool>() && first_arrived < 0) first_arrived = static_cast<int>(i);
  ASSERT_GE(first_arrived, 0) << nav.output << "\nlast step: " << steps.back().dump();
  // Arrival is at the end of the path, never at its start (the first step searches the
  // whole map, which does not count); and it comes with an estimate within the default
  // loc_radius (4) of the goal image.
  EXPECT_GT(first_arrived, static_cast<int>(steps.size()) / 2) << nav.output;
  EXPECT_GE(steps[first_arrived].at("image").get<int>(), goal_image - 4);
  EXPECT_NE(nav.output.find("arrived at frame"), std::string::npos) << nav.output;
}

}  // namespace
}  // namespace tango
