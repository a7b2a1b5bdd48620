#include "eval/run_figure.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>

namespace tango::eval {

RunFigureBase makeRunFigureBase(const World& world, const sim::Episode& episode) {
  const sim::TopDownOptions options;
  RunFigureBase base;
  base.image = sim::drawTopDownMap(world.scene, world.navmesh, world.renderer, &episode, options);
  base.frame = sim::TopDownFrame::around(world.scene.bounds(), options.margin_m, options.metres_per_pixel);
  return base;
}

cv::Mat drawRunFigure(const RunFigureBase& base, const RunTrace& trace, const EpisodeResult& result) {
  cv::Mat img = base.image.clone();  // RGB
  const auto& f = base.frame;
  const int thick = std::max(1, static_cast<int>(std::lround(0.05 / f.metres_per_pixel)));
  const cv::Scalar kTango(220, 30, 160), kRoboHop(245, 140, 20), kOther(120, 120, 120);  // RGB, apart from the teach path
  for (std::size_t i = 1; i < trace.positions.size(); ++i) {
    const auto acting = i - 1 < trace.acting.size() ? trace.acting[i - 1] : control::ActingController::kNone;
    const cv::Scalar color = acting == control::ActingController::kTango     ? kTango
                             : acting == control::ActingController::kRoboHop ? kRoboHop
                                                                             : kOther;
    cv::line(img, f.toPixel(trace.positions[i - 1]), f.toPixel(trace.positions[i]), color, thick, cv::LINE_AA);
  }
  const int radius_px = static_cast<int>(std::lround(1.0 / f.metres_per_pixel));
  cv::circle(img, f.toPixel(trace.goal_position), radius_px, {20, 170, 60}, 1, cv::LINE_AA);
  if (!trace.positions.empty())
    cv::circle(img, f.toPixel(trace.positions.back()), thick + 3, result.success() ? cv::Scalar(20, 170, 60)
                                                                                   : cv::Scalar(220, 30, 30),
               cv::FILLED, cv::LINE_AA);

  // Banner: run, outcome and legend.
  const int banner = 62;
  cv::Mat out(img.rows + banner, std::max(img.cols, 560), CV_8UC3, cv::Scalar(255, 255, 255));
  img.copyTo(out(cv::Rect(0, banner, img.cols, img.rows)));
  const auto& k = result.key;
  const std::string line1 = fmt::format("{}  {} / {} / {} / {}", k.episode_id, k.controller, k.goal_source,
                                        k.difficulty, k.goals);
  const std::string line2 =
      fmt::format("{}  steps {}  final {:.2f} m  SPL {:.2f}  collisions {}  fallback {:.0f}%",
                  result.success() ? "SUCCESS" : (result.outcome == Outcome::kError ? "ERROR" : "FAILED"),
                  result.steps, result.final_geodesic_m, result.spl, result.collisions,
                  100.0 * result.fallback_fraction);
  const auto font = cv::FONT_HERSHEY_SIMPLEX;
  cv::putText(out, line1, {6, 17}, font, 0.45, {0, 0, 0}, 1, cv::LINE_AA);
  cv::putText(out, line2, {6, 37}, font, 0.45, result.success() ? cv::Scalar(20, 140, 50) : cv::Scalar(200, 30, 30),
              1, cv::LINE_AA);
  int x = 6;
  for (const auto& [label, color] : {std::pair{"trajectory: tango", kTango}, std::pair{"robohop", kRoboHop},
                                     std::pair{"none", kOther}}) {
    cv::line(out, {x, 52}, {x + 18, 52}, color, 3);
    cv::putText(out, label, {x + 22, 56}, font, 0.4, {0, 0, 0}, 1, cv::LINE_AA);
    x += 30 + 8 * static_cast<int>(std::string(label).size());
  }
  cv::Mat bgr;
  cv::cvtColor(out, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

}  // namespace tango::eval
