#include "eval/report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <tuple>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "eval/provenance_check.hpp"
#include "eval/results_store.hpp"
#include "eval/summary_figure.hpp"

namespace tango::eval {
namespace {

std::string cell(const GroupStats* g) {
  if (g == nullptr) return "–";
  return fmt::format("{:.1f} [{:.0f}–{:.0f}] ({}/{}), SPL {:.2f}, soft {:.2f}", g->success_pct,
                     100.0 * g->success_ci.low, 100.0 * g->success_ci.high, g->successes, g->episodes, g->mean_spl,
                     g->mean_soft_spl);
}

const GroupStats* find(const std::vector<GroupStats>& groups, nav::ControllerKind controller,
                       nav::GoalSourceKind source, sim::Difficulty difficulty, GoalKind goals, int max_steps) {
  for (const auto& g : groups)
    if (g.controller == controller && g.goal_source == source && g.difficulty == difficulty && g.goals == goals &&
        g.max_steps == max_steps)
      return &g;
  return nullptr;
}

// The names of `values` (a table's header).
template <class E>
std::vector<std::string> names(const std::vector<E>& values) {
  std::vector<std::string> out;
  for (const E v : values) out.push_back(enumName(v));
  return out;
}

// Only no-gt runs localise against the map; the others have no estimate to score.
bool noGt(const GroupStats& g) { return g.goal_source == nav::GoalSourceKind::kTopological; }
std::string localizedPercent(const GroupStats& g) {
  return noGt(g) ? fmt::format("{:.1f}", 100.0 * g.mean_localized_fraction) : "–";
}

}  // namespace

std::vector<GroupStats> groupResults(const std::vector<EpisodeResult>& results) {
  // Ordered as the paper's tables: goal source, controller, goals, longest budget first, difficulty.
  using Key = std::tuple<nav::GoalSourceKind, nav::ControllerKind, GoalKind, int, sim::Difficulty>;
  std::map<Key, GroupStats> by_key;
  for (const auto& r : results) {
    const Key key{r.key.goal_source, r.key.controller, r.key.goals, -r.key.max_steps, r.key.difficulty};
    GroupStats& g = by_key[key];
    g.controller = r.key.controller;
    g.goal_source = r.key.goal_source;
    g.difficulty = r.key.difficulty;
    g.goals = r.key.goals;
    g.max_steps = r.key.max_steps;
    ++g.episodes;
    g.successes += r.success() ? 1 : 0;
    g.errors += r.outcome == Outcome::kError ? 1 : 0;
    g.mean_spl += r.spl;
    g.mean_soft_spl += r.softSpl();
    g.mean_num_steps += r.steps;
    g.mean_distance_to_goal += r.final_geodesic_m;
    g.mean_collisions += r.collisions;
    g.mean_fallback_fraction += r.fallback_fraction;
    g.mean_lost_fraction += r.lost_fraction;
    g.mean_tracked_fraction += r.tracked_fraction;
    g.mean_localized_fraction += r.localized_fraction;
  }
  std::vector<GroupStats> out;
  for (auto& [key, g] : by_key) {
    const double n = g.episodes;
    g.success_pct = 100.0 * g.successes / n;
    g.success_ci = wilsonInterval(g.successes, g.episodes);
    for (double* mean : {&g.mean_spl, &g.mean_soft_spl, &g.mean_num_steps, &g.mean_distance_to_goal,
                         &g.mean_collisions, &g.mean_fallback_fraction, &g.mean_lost_fraction,
                         &g.mean_tracked_fraction, &g.mean_localized_fraction})
      *mean /= n;
    out.push_back(g);
  }
  return out;
}

std::string summaryMarkdown(const std::vector<GroupStats>& groups) {
  std::string md =
      "# tango evaluation summary\n\nCells: success % [95 % Wilson interval] (successes/episodes), mean SPL, mean "
      "soft-SPL (docs/results_format.md).\n";
  if (groups.empty()) return md + "\nNo results yet.\n";
  const std::vector<sim::Difficulty> difficulties = presentValues(groups, [](const auto& g) { return g.difficulty; });
  int main_steps = 0;
  for (const auto& g : groups) main_steps = std::max(main_steps, g.max_steps);

  auto header = [&](const std::string& first, const std::vector<std::string>& cols) {
    std::string h = "| " + first + " |";
    std::string sep = "|---|";
    for (const auto& c : cols) {
      h += " " + c + " |";
      sep += "---|";
    }
    return h + "\n" + sep + "\n";
  };

  md += fmt::format("\n## Table I: success rate by controller and goal source ({} steps, teach goals)\n\n", main_steps);
  md += header("goal source / controller", names(difficulties));
  for (const auto source : presentValues(groups, [](const auto& g) { return g.goal_source; }))
    for (const auto controller : presentValues(groups, [](const auto& g) { return g.controller; })) {
      std::string row = fmt::format("| {} / {} |", enumName(source), enumName(controller));
      bool any = false;
      for (const auto d : difficulties) {
        const GroupStats* g = find(groups, controller, source, d, GoalKind::kTeach, main_steps);
        any |= g != nullptr;
        row += " " + cell(g) + " |";
      }
      if (any) md += row + "\n";
    }

  // Table III: auto-switch ablation (paper: GT-metric, hard, 250 steps).
  std::string t3;
  for (const auto source : presentValues(groups, [](const auto& g) { return g.goal_source; }))
    for (const auto controller : {nav::ControllerKind::kTangoNoSwitch, nav::ControllerKind::kTango})
      if (const GroupStats* g = find(groups, controller, source, sim::Difficulty::kHard, GoalKind::kTeach, 250))
        t3 += fmt::format("| {} / {} | {} |\n", enumName(source), enumName(controller), cell(g));
  if (!t3.empty())
    md += "\n## Table III: auto-switch (hard, 250 steps)\n\n" +
          header("goal source / controller", {enumName(sim::Difficulty::kHard)}) + t3;

  // Table IV: teach vs alt goals.
  std::string t4;
  for (const auto source : presentValues(groups, [](const auto& g) { return g.goal_source; }))
    for (const auto controller : presentValues(groups, [](const auto& g) { return g.controller; }))
      for (const auto goals : {GoalKind::kTeach, GoalKind::kAlt}) {
        std::string row = fmt::format("| {} / {} / {} |", enumName(source), enumName(controller), enumName(goals));
        bool any_alt = false;
        for (const auto d : difficulties) {
          const GroupStats* g = find(groups, controller, source, d, goals, main_steps);
          row += " " + cell(g) + " |";
          any_alt |= find(groups, controller, source, d, GoalKind::kAlt, main_steps) != nullptr;
        }
        if (any_alt) t4 += row + "\n";
      }
  if (!t4.empty())
    md += "\n## Table IV: teach vs alt (seen-but-unvisited) goals\n\n" +
          header("goal source / controller / goals", names(difficulties)) + t4;

  md += "\n## All groups\n\n| controller | goal source | difficulty | goals | max steps | episodes | success % | "
        "95 % CI | SPL | soft-SPL | num steps | distance to goal (m) | collisions | fallback % | lost % | tracked % | "
        "loc ±2 % | errors |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& g : groups)
    md += fmt::format(
        "| {} | {} | {} | {} | {} | {} | {:.1f} | {:.1f}–{:.1f} | {:.3f} | {:.3f} | {:.1f} | {:.2f} | {:.1f} | {:.1f} | "
        "{:.1f} | {:.1f} | {} | {} |\n",
        enumName(g.controller), enumName(g.goal_source), enumName(g.difficulty), enumName(g.goals), g.max_steps,
        g.episodes, g.success_pct,
        100.0 * g.success_ci.low, 100.0 * g.success_ci.high, g.mean_spl, g.mean_soft_spl, g.mean_num_steps,
        g.mean_distance_to_goal, g.mean_collisions, 100.0 * g.mean_fallback_fraction, 100.0 * g.mean_lost_fraction,
        100.0 * g.mean_tracked_fraction, localizedPercent(g), g.errors);
  return md;
}

std::string summaryCsv(const std::vector<GroupStats>& groups) {
  std::string csv =
      "controller,goal_source,difficulty,goals,max_steps,episodes,successes,errors,success,success_ci_low,"
      "success_ci_high,spl,soft_spl,num_steps,distance_to_goal,collisions,fallback_fraction,lost_fraction,"
      "tracked_fraction,localized_fraction\n";
  for (const auto& g : groups)
    csv += fmt::format("{},{},{},{},{},{},{},{},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.2f},{:.3f},{:.2f},{:.4f},{:.4f},{:.4f},{}\n",
                       enumName(g.controller), enumName(g.goal_source), enumName(g.difficulty), enumName(g.goals),
                       g.max_steps, g.episodes, g.successes,
                       g.errors, g.success_pct / 100.0, g.success_ci.low, g.success_ci.high, g.mean_spl,
                       g.mean_soft_spl, g.mean_num_steps, g.mean_distance_to_goal, g.mean_collisions,
                       g.mean_fallback_fraction, g.mean_lost_fraction, g.mean_tracked_fraction,
                       noGt(g) ? fmt::format("{:.4f}", g.mean_localized_fraction) : std::string());
  return csv;
}

void writeReport(const std::filesystem::path& dir) {
  const auto path = dir / "results.jsonl";
  require(std::filesystem::exists(path), "no results in '{}': expected {}", dir.string(), path.string());
  requireOneProvenance(path);
  const auto groups = groupResults(readResults(path));
  writeFileAtomic(dir / "summary.md", summaryMarkdown(groups));
  writeFileAtomic(dir / "summary.csv", summaryCsv(groups));
  writeImageAtomic(dir / "summary.png", drawSummaryFigure(groups));
}

}  // namespace tango::eval
