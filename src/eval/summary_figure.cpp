#include "eval/summary_figure.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <functional>
#include <opencv2/imgproc.hpp>

namespace tango::eval {
namespace {

constexpr auto kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr int kBarW = 22, kBarGap = 4, kDifficultyGap = 30;  // pixels
constexpr int kAxisW = 44;                                   // tick labels left of each plot

cv::Scalar controllerColor(nav::ControllerKind controller) {
  switch (controller) {
    case nav::ControllerKind::kRoboHop: return {60, 130, 230};         // orange (BGR)
    case nav::ControllerKind::kTango: return {180, 120, 30};           // blue
    case nav::ControllerKind::kTangoNoSwitch: return {200, 190, 110};  // light blue
  }
  return {120, 120, 120};
}

int textWidth(const std::string& s, double scale) {
  int baseline = 0;
  return cv::getTextSize(s, kFont, scale, 1, &baseline).width;
}

void text(cv::Mat& img, const std::string& s, cv::Point at, double scale, cv::Scalar colour = {0, 0, 0}) {
  cv::putText(img, s, at, kFont, scale, colour, 1, cv::LINE_AA);
}

// One bar plot: value(g) in [0, max_value] per controller bar, grouped by difficulty.
struct Plot {
  std::string title;  // above the plot, left-aligned
  double max_value;
  std::vector<double> ticks;
  std::function<std::string(double)> tick_label;
  std::function<double(const GroupStats&)> value;
  std::function<std::string(const GroupStats&)> bar_label;
  std::function<std::pair<double, double>(const GroupStats&)> whisker;  // may be empty
};

}  // namespace

cv::Mat drawSummaryFigure(const std::vector<GroupStats>& all) {
  int main_steps = 0;
  for (const auto& g : all) main_steps = std::max(main_steps, g.max_steps);
  std::vector<GroupStats> groups;
  for (const auto& g : all)
    if (g.goals == GoalKind::kTeach && g.max_steps == main_steps) groups.push_back(g);

  const auto sources = presentValues(groups, [](const auto& g) { return g.goal_source; });
  const auto controllers = presentValues(groups, [](const auto& g) { return g.controller; });
  const auto difficulties = presentValues(groups, [](const auto& g) { return g.difficulty; });

  const std::vector<Plot> plots{
      {"success % (95 % CI)", 100.0, {0, 25, 50, 75, 100}, [](double v) { return fmt::format("{:.0f}", v); },
       [](const GroupStats& g) { return g.success_pct; },
       [](const GroupStats& g) { return fmt::format("{:.0f}", g.success_pct); },
       [](const GroupStats& g) { return std::pair{100.0 * g.success_ci.low, 100.0 * g.success_ci.high}; }},
      {"SPL", 1.0, {0, 0.5, 1.0}, [](double v) { return fmt::format("{:.1f}", v); },
       [](const GroupStats& g) { return g.mean_spl; },
       [](const GroupStats& g) { return fmt::format("{:.2f}", g.mean_spl); }, nullptr}};
  const int plot_h[2] = {170, 100};

  // Column width: the bars, or the longest title, whichever is wider.
  const int bars_w = static_cast<int>(difficulties.size()) *
                         (static_cast<int>(controllers.size()) * (kBarW + kBarGap) + kDifficultyGap) + 10;
  int col_w = kAxisW + bars_w;
  for (const auto s : sources) col_w = std::max(col_w, textWidth(enumName(s), 0.6) + 20);
  for (const auto& p : plots) col_w = std::max(col_w, kAxisW + textWidth(p.title, 0.42) + 20);

  // Vertical layout: source name, then per plot a title, the plot (value labels above the
  // bars need 14 px) and the difficulty labels.
  const int source_y = 24;
  int y = source_y + 14;
  int plot_top[2];
  for (int p = 0; p < 2; ++p) {
    y += 18;  // plot title
    plot_top[p] = y + 18;
    y = plot_top[p] + plot_h[p] + 24;  // difficulty labels
  }

  // Legend: measured items, wrapped onto new rows; the step note on a row of its own.
  const std::string note =
      fmt::format("{} steps, teach goals; whiskers: 95 % Wilson interval of the success rate", main_steps);
  const int width = std::max({360, col_w * std::max<int>(1, static_cast<int>(sources.size())) + 10,
                              textWidth(note, 0.4) + 20});
  std::vector<std::pair<cv::Point, nav::ControllerKind>> legend;
  int lx = 10, ly = y + 22;
  for (const auto c : controllers) {
    const int item_w = 18 + textWidth(enumName(c), 0.45) + 24;
    if (lx + item_w > width && lx > 10) {
      lx = 10;
      ly += 22;
    }
    legend.emplace_back(cv::Point{lx, ly}, c);
    lx += item_w;
  }
  const int note_y = ly + 24;
  cv::Mat img(note_y + 14, width, CV_8UC3, cv::Scalar(255, 255, 255));

  for (std::size_t s = 0; s < sources.size(); ++s) {
    const int x0 = static_cast<int>(s) * col_w + 10;
    text(img, enumName(sources[s]), {x0, source_y}, 0.6);
    for (int p = 0; p < 2; ++p) {
      const Plot& plot = plots[static_cast<std::size_t>(p)];
      const int top = plot_top[p], h = plot_h[p], ax = x0 + kAxisW;
      text(img, plot.title, {ax, top - 18}, 0.42, {60, 60, 60});
      const auto to_y = [&](double v) { return top + h - static_cast<int>(std::clamp(v / plot.max_value, 0.0, 1.0) * h); };
      for (double t : plot.ticks) {
        cv::line(img, {ax - 4, to_y(t)}, {ax + bars_w, to_y(t)}, {225, 225, 225}, 1);
        const std::string label = plot.tick_label(t);
        text(img, label, {ax - 8 - textWidth(label, 0.35), to_y(t) + 4}, 0.35, {80, 80, 80});
      }
      int x = ax + 8;
      for (const auto d : difficulties) {
        const int group_x = x;
        for (const auto c : controllers) {
          const auto it = std::find_if(groups.begin(), groups.end(), [&](const GroupStats& g) {
            return g.goal_source == sources[s] && g.controller == c && g.difficulty == d;
          });
          if (it != groups.end()) {
            const int bar_top = to_y(plot.value(*it));
            cv::rectangle(img, {x, bar_top}, {x + kBarW, top + h}, controllerColor(c), cv::FILLED);
            int label_y = bar_top - 4;
            if (plot.whisker) {
              const auto [lo, hi] = plot.whisker(*it);
              const int cx = x + kBarW / 2;
              cv::line(img, {cx, to_y(lo)}, {cx, to_y(hi)}, {40, 40, 40}, 1);
              cv::line(img, {cx - 4, to_y(hi)}, {cx + 4, to_y(hi)}, {40, 40, 40}, 1);
              cv::line(img, {cx - 4, to_y(lo)}, {cx + 4, to_y(lo)}, {40, 40, 40}, 1);
              label_y = std::min(label_y, to_y(hi) - 4);
            }
            const std::string label = plot.bar_label(*it);
            // At 100 % the label sits between the plot title (top - 16) and the plot's top line.
            text(img, label, {x + (kBarW - textWidth(label, 0.32)) / 2, label_y}, 0.32);
          }
          x += kBarW + kBarGap;
        }
        text(img, enumName(d), {group_x, top + h + 17}, 0.45);
        x += kDifficultyGap;
      }
    }
  }
  for (const auto& [at, c] : legend) {
    cv::rectangle(img, {at.x, at.y - 12}, {at.x + 14, at.y + 2}, controllerColor(c), cv::FILLED);
    text(img, enumName(c), {at.x + 18, at.y}, 0.45);
  }
  text(img, note, {10, note_y}, 0.4, {60, 60, 60});
  return img;
}

}  // namespace tango::eval
