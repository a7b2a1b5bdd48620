#include "eval/report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>
#include <tuple>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "eval/provenance_check.hpp"
#include "eval/results_store.hpp"
#include "eval/summary_figure.hpp"

namespace tango::eval {
namespace {

// Orders rows and columns as the paper does.
int rank(const std::string& v) {
  static const std::vector<std::string> order{"robohop", "tango-noswitch", "tango", "gt-metric",
                                              "gt-topological", "no-gt", "topological", "easy",
                                              "hard", "full", "teach", "alt"};
  const auto it = std::find(order.begin(), order.end(), v);
  return it == order.end() ? static_cast<int>(order.size()) : static_cast<int>(it - order.begin());
}

std::string cell(const GroupStats* g) {
  if (g == nullptr) return "–";
  return fmt::format("{:.1f} [{:.0f}–{:.0f}] ({}/{}), SPL {:.2f}, soft {:.2f}", g->success_pct,
                     100.0 * g->success_ci.low, 100.0 * g->success_ci.high, g->successes, g->episodes, g->mean_spl,
                     g->mean_soft_spl);
}

const GroupStats* find(const std::vector<GroupStats>& groups, const std::string& controller,
                       const std::string& source, const std::string& difficulty, const std::string& goals,
                       int max_steps) {
  for (const auto& g : groups)
    if (g.controller == controller && g.goal_source == source && g.difficulty == difficulty && g.goals == goals &&
        g.max_steps == max_steps)
      return &g;
  return nullptr;
}

template <class F>
std::vector<std::string> distinct(const std::vector<GroupStats>& groups, F get) {
  std::set<std::string> s;
  for (const auto& g : groups) s.insert(get(g));
  std::vector<std::string> v(s.begin(), s.end());
  std::sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return std::make_pair(rank(a), a) < std::make_pair(rank(b), b); });
  return v;
}

}  // namespace

std::vector<GroupStats> groupResults(const std::vector<EpisodeResult>& results) {
  using Key = std::tuple<std::string, std::string, std::string, std::string, int>;
  std::map<Key, GroupStats> by_key;
  for (const auto& r : results) {
    const Key key{r.key.controller, r.key.goal_source, r.key.difficulty, r.key.goals, r.key.max_steps};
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
  }
  std::vector<GroupStats> out;
  for (auto& [key, g] : by_key) {
    const double n = g.episodes;
    g.success_pct = 100.0 * g.successes / n;
    g.success_ci = wilsonInterval(g.successes, g.episodes);
    for (double* mean : {&g.mean_spl, &g.mean_soft_spl, &g.mean_num_steps, &g.mean_distance_to_goal,
                         &g.mean_collisions, &g.mean_fallback_fraction, &g.mean_lost_fraction})
      *mean /= n;
    out.push_back(g);
  }
  std::sort(out.begin(), out.end(), [](const GroupStats& a, const GroupStats& b) {
    return std::make_tuple(rank(a.goal_source), rank(a.controller), rank(a.goals), -a.max_steps, rank(a.difficulty)) <
           std::make_tuple(rank(b.goal_source), rank(b.controller), rank(b.goals), -b.max_steps, rank(b.difficulty));
  });
  return out;
}

std::string summaryMarkdown(const std::vector<GroupStats>& groups) {
  std::string md =
      "# tango evaluation summary\n\nCells: success % [95 % Wilson interval] (successes/episodes), mean SPL, mean "
      "soft-SPL (docs/results_format.md).\n";
  if (groups.empty()) return md + "\nNo results yet.\n";
  const std::vector<std::string> difficulties = distinct(groups, [](const auto& g) { return g.difficulty; });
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
  md += header("goal source / controller", difficulties);
  for (const auto& source : distinct(groups, [](const auto& g) { return g.goal_source; }))
    for (const auto& controller : distinct(groups, [](const auto& g) { return g.controller; })) {
      std::string row = fmt::format("| {} / {} |", source, controller);
      bool any = false;
      for (const auto& d : difficulties) {
        const GroupStats* g = find(groups, controller, source, d, "teach", main_steps);
        any |= g != nullptr;
        row += " " + cell(g) + " |";
      }
      if (any) md += row + "\n";
    }

  // Table III: auto-switch ablation (paper: GT-metric, hard, 250 steps).
  std::string t3;
  for (const auto& source : distinct(groups, [](const auto& g) { return g.goal_source; }))
    for (const char* controller : {"tango-noswitch", "tango"})
      if (const GroupStats* g = find(groups, controller, source, "hard", "teach", 250))
        t3 += fmt::format("| {} / {} | {} |\n", source, controller, cell(g));
  if (!t3.empty()) md += "\n## Table III: auto-switch (hard, 250 steps)\n\n" + header("goal source / controller", {"hard"}) + t3;

  // Table IV: teach vs alt goals.
  std::string t4;
  for (const auto& source : distinct(groups, [](const auto& g) { return g.goal_source; }))
    for (const auto& controller : distinct(groups, [](const auto& g) { return g.controller; }))
      for (const char* goals : {"teach", "alt"}) {
        std::string row = fmt::format("| {} / {} / {} |", source, controller, goals);
        bool any_alt = false;
        for (const auto& d : difficulties) {
          const GroupStats* g = find(groups, controller, source, d, goals, main_steps);
          row += " " + cell(g) + " |";
          any_alt |= find(groups, controller, source, d, "alt", main_steps) != nullptr;
        }
        if (any_alt) t4 += row + "\n";
      }
  if (!t4.empty()) md += "\n## Table IV: teach vs alt (seen-but-unvisited) goals\n\n" + header("goal source / controller / goals", difficulties) + t4;

  md += "\n## All groups\n\n| controller | goal source | difficulty | goals | max steps | episodes | success % | "
        "95 % CI | SPL | soft-SPL | num steps | distance to goal (m) | collisions | fallback % | lost % | errors |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& g : groups)
    md += fmt::format(
        "| {} | {} | {} | {} | {} | {} | {:.1f} | {:.1f}–{:.1f} | {:.3f} | {:.3f} | {:.1f} | {:.2f} | {:.1f} | {:.1f} | "
        "{:.1f} | {} |\n",
        g.controller, g.goal_source, g.difficulty, g.goals, g.max_steps, g.episodes, g.success_pct,
        100.0 * g.success_ci.low, 100.0 * g.success_ci.high, g.mean_spl, g.mean_soft_spl, g.mean_num_steps,
        g.mean_distance_to_goal, g.mean_collisions, 100.0 * g.mean_fallback_fraction, 100.0 * g.mean_lost_fraction,
        g.errors);
  return md;
}

std::string summaryCsv(const std::vector<GroupStats>& groups) {
  std::string csv =
      "controller,goal_source,difficulty,goals,max_steps,episodes,successes,errors,success,success_ci_low,"
      "success_ci_high,spl,soft_spl,num_steps,distance_to_goal,collisions,fallback_fraction,lost_fraction\n";
  for (const auto& g : groups)
    csv += fmt::format("{},{},{},{},{},{},{},{},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.2f},{:.3f},{:.2f},{:.4f},{:.4f}\n",
                       g.controller, g.goal_source, g.difficulty, g.goals, g.max_steps, g.episodes, g.successes,
                       g.errors, g.success_pct / 100.0, g.success_ci.low, g.success_ci.high, g.mean_spl,
                       g.mean_soft_spl, g.mean_num_steps, g.mean_distance_to_goal, g.mean_collisions,
                       g.mean_fallback_fraction, g.mean_lost_fraction);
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
