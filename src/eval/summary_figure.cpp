#include "eval/summary_figure.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <set>

namespace tango::eval {
namespace {

cv::Scalar controllerColor(const std::string& controller) {
  if (controller == "robohop") return {60, 130, 230};         // orange (BGR)
  if (controller == "tango") return {180, 120, 30};           // blue
  if (controller == "tango-noswitch") return {200, 190, 110}; // light blue
  return {120, 120, 120};
}

template <class T>
std::vector<std::string> ordered(const std::vector<GroupStats>& groups, T get, const std::vector<std::string>& order) {
  std::set<std::string> present;
  for (const auto& g : groups) present.insert(get(g));
  std::vector<std::string> out;
  for (const auto& o : order)
    if (present.erase(o)) out.push_back(o);
  out.insert(out.end(), present.begin(), present.end());
  return out;
}

}  // namespace

cv::Mat drawSummaryFigure(const std::vector<GroupStats>& all) {
  int main_steps = 0;
  for (const auto& g : all) main_steps = std::max(main_steps, g.max_steps);
  std::vector<GroupStats> groups;
  for (const auto& g : all)
    if (g.goals == "teach" && g.max_steps == main_steps) groups.push_back(g);

  const auto sources = ordered(groups, [](const auto& g) { return g.goal_source; },
                               {"gt-metric", "gt-topological", "no-gt", "topological"});
  const auto controllers = ordered(groups, [](const auto& g) { return g.controller; }, {"robohop", "tango-noswitch", "tango"});
  const auto difficulties = ordered(groups, [](const auto& g) { return g.difficulty; }, {"easy", "hard", "full"});

  const int panel_w = 60 + static_cast<int>(difficulties.size()) * (static_cast<int>(controllers.size()) * 26 + 30);
  const int panel_h = 300, top = 40, plot_h = 200;
  const int width = std::max(320, panel_w * std::max<int>(1, sources.size()));
  cv::Mat img(panel_h + 40, width, CV_8UC3, cv::Scalar(255, 255, 255));
  const auto font = cv::FONT_HERSHEY_SIMPLEX;

  for (std::size_t s = 0; s < sources.size(); ++s) {
    const int x0 = static_cast<int>(s) * panel_w + 45;
    cv::putText(img, sources[s], {x0, 25}, font, 0.55, {0, 0, 0}, 1, cv::LINE_AA);
    for (int pct = 0; pct <= 100; pct += 25) {
      const int y = top + plot_h - pct * plot_h / 100;
      cv::line(img, {x0 - 5, y}, {x0 + panel_w - 60, y}, {225, 225, 225}, 1);
      cv::putText(img, std::to_string(pct), {x0 - 40, y + 4}, font, 0.35, {80, 80, 80}, 1, cv::LINE_AA);
    }
    int x = x0 + 10;
    for (const auto& d : difficulties) {
      const int group_x = x;
      for (const auto& c : controllers) {
        const auto it = std::find_if(groups.begin(), groups.end(), [&](const GroupStats& g) {
          return g.goal_source == sources[s] && g.controller == c && g.difficulty == d;
        });
        if (it != groups.end()) {
          const int h = static_cast<int>(it->success_pct * plot_h / 100.0);
          cv::rectangle(img, {x, top + plot_h - h}, {x + 22, top + plot_h}, controllerColor(c), cv::FILLED);
          cv::putText(img, fmt::format("{:.0f}", it->success_pct), {x, top + plot_h - h - 4}, font, 0.33, {0, 0, 0},
                      1, cv::LINE_AA);
        }
        x += 26;
      }
      cv::putText(img, d, {group_x, top + plot_h + 18}, font, 0.45, {0, 0, 0}, 1, cv::LINE_AA);
      x += 30;
    }
  }
  int lx = 10;
  for (const auto& c : controllers) {
    cv::rectangle(img, {lx, panel_h + 12}, {lx + 14, panel_h + 26}, controllerColor(c), cv::FILLED);
    cv::putText(img, c, {lx + 18, panel_h + 24}, font, 0.45, {0, 0, 0}, 1, cv::LINE_AA);
    lx += 30 + 9 * static_cast<int>(c.size());
  }
  cv::putText(img, fmt::format("success % ({} steps)", main_steps), {width - 190, panel_h + 24}, font, 0.45,
              {60, 60, 60}, 1, cv::LINE_AA);
  return img;
}

}  // namespace tango::eval
