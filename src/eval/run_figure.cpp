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
  base.has_alt_goal = episode.alt_goal.has_value();
  return base;
}

cv::Mat drawRunFigure(const RunFigureBase& base, const RunTrace& trace, const EpisodeResult& result) {
  cv::Mat img = base.image.clone();  // RGB
  const auto& f = base.frame;
  const int thick = std::max(1, static_cast<int>(std::lround(0.05 / f.metres_per_pixel)));
  // RGB, apart from the teach path and the start markers.
  const cv::Scalar kTango(220, 30, 160), kRoboHop(140, 70, 20), kOther(120, 120, 120);
  // A failed run ends in a dark dot: red is the goal's colour.
  const cv::Scalar kRadius(20, 170, 60), kSucceededEnd(20, 140, 50), kFailedEnd(40, 40, 40), kFailedText(200, 30, 30);
  for (std::size_t i = 1; i < trace.positions.size(); ++i) {
    const auto acting = i - 1 < trace.acting.size() ? trace.acting[i - 1] : control::ActingController::kNone;
    const cv::Scalar color = acting == control::ActingController::kTango     ? kTango
                             : acting == control::ActingController::kRoboHop ? kRoboHop
                                                                             : kOther;
    cv::line(img, f.toPixel(trace.positions[i - 1]), f.toPixel(trace.positions[i]), color, thick, cv::LINE_AA);
  }
  const int radius_px = static_cast<int>(std::lround(1.0 / f.metres_per_pixel));
  cv::circle(img, f.toPixel(trace.goal_position), radius_px, kRadius, 1, cv::LINE_AA);
  if (!trace.positions.empty())
    cv::circle(img, f.toPixel(trace.positions.back()), thick + 3, result.success() ? kSucceededEnd : kFailedEnd,
               cv::FILLED, cv::LINE_AA);

  // Banner: run, outcome, then the legend of everything drawn, wrapped to the width.
  using Mark = sim::LegendItem::Mark;
  std::vector<sim::LegendItem> legend{{"trajectory: tango acting", kTango, Mark::kLine},
                                      {"robohop acting", kRoboHop, Mark::kLine},
                                      {"no controller", kOther, Mark::kLine}};
  for (auto& item : sim::episodeOverlayLegend(base.has_alt_goal)) legend.push_back(std::move(item));
  legend.push_back({"success radius", kRadius, Mark::kRing});
  legend.push_back({result.success() ? "run end (success)" : "run end (goal not reached)",
                    result.success() ? kSucceededEnd : kFailedEnd, Mark::kDot});
  const auto& k = result.key;
  const std::string line1 = fmt::format("{}  {}", k.episode_id, k.modes(" / "));
  const std::string line2 =
      fmt::format("{}  steps {}  distance to goal {:.2f} m  SPL {:.2f}  soft-SPL {:.2f}  collisions {}  fallback {:.0f}%",
                  result.success() ? "SUCCESS" : (result.outcome == Outcome::kError ? "ERROR" : "FAILED"),
                  result.steps, result.final_geodesic_m, result.spl, result.softSpl(), result.collisions,
                  100.0 * result.fallback_fraction);
  const auto font = cv::FONT_HERSHEY_SIMPLEX;
  int baseline = 0;
  const int width = std::max({img.cols, 560, cv::getTextSize(line1, font, 0.45, 1, &baseline).width + 12,
                              cv::getTextSize(line2, font, 0.45, 1, &baseline).width + 12});
  std::vector<cv::Point> at;
  int x = 6, y = 56;
  for (const auto& item : legend) {
    const int w = 24 + cv::getTextSize(item.label, font, 0.4, 1, &baseline).width + 14;
    if (x + w > width && x > 6) {
      x = 6;
      y += 18;
    }
    at.push_back({x, y});
    x += w;
  }
  const int banner = y + 10;
  cv::Mat out(img.rows + banner, width, CV_8UC3, cv::Scalar(255, 255, 255));
  img.copyTo(out(cv::Rect(0, banner, img.cols, img.rows)));
  cv::putText(out, line1, {6, 17}, font, 0.45, {0, 0, 0}, 1, cv::LINE_AA);
  cv::putText(out, line2, {6, 37}, font, 0.45, result.success() ? kSucceededEnd : kFailedText, 1, cv::LINE_AA);
  for (std::size_t i = 0; i < legend.size(); ++i) {
    const auto& item = legend[i];
    const cv::Point p = at[i];
    if (item.mark == Mark::kLine) cv::line(out, {p.x, p.y - 4}, {p.x + 18, p.y - 4}, item.rgb, 3);
    if (item.mark == Mark::kDot) cv::circle(out, {p.x + 9, p.y - 4}, 5, item.rgb, cv::FILLED, cv::LINE_AA);
    if (item.mark == Mark::kRing) cv::circle(out, {p.x + 9, p.y - 4}, 6, item.rgb, 1, cv::LINE_AA);
    cv::putText(out, item.label, {p.x + 24, p.y}, font, 0.4, {0, 0, 0}, 1, cv::LINE_AA);
  }
  cv::Mat bgr;
  cv::cvtColor(out, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

}  // namespace tango::eval
