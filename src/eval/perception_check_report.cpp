// Table and JSON of a perception check (perception_check.hpp).
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "eval/perception_check.hpp"

namespace tango::eval {

namespace {

std::string row(const PerceptionCheck& c) {
  const auto& a = c.association;
  const auto& l = c.localization;
  return fmt::format("| {} | {:.3f} | {:.3f} | {} | {:.3f} | {:.3f} | {} | {:.3f} | {:.2f} | {:.2f} | {:.3f} |\n", c.name,
                     a.precision(), a.recall(), a.predicted, c.teach_traversability.iou(),
                     c.robot_traversability.iou(), l.steps, l.accuracy(), l.meanError(), l.meanAbsError(), l.lostFraction());
}

nlohmann::json toJson(const PerceptionCheck& c) {
  const auto& a = c.association;
  const auto& l = c.localization;
  nlohmann::json j{
      {"name", c.name},
      {"association",
       {{"precision", a.precision()}, {"recall", a.recall()}, {"predicted", a.predicted}, {"correct", a.correct},
        {"matchable", a.matchable}, {"recalled", a.recalled}}},
      {"traversability",
       {{"teach_iou", c.teach_traversability.iou()}, {"teach_images", c.teach_traversability.images},
        {"robot_iou", c.robot_traversability.iou()}, {"robot_images", c.robot_traversability.images}}},
      {"localization",
       {{"steps", l.steps}, {"within", l.within}, {"lost", l.lost}, {"accuracy", l.accuracy()},
        {"mean_error", l.meanError()}, {"mean_abs_error", l.meanAbsError()}, {"lost_fraction", l.lostFraction()}}},
  };
  if (!c.error.empty()) j["error"] = c.error;
  return j;
}

}  // namespace

std::string perceptionCheckTable(const PerceptionCheckReport& report) {
  std::string out = fmt::format("perception '{}'{}\n\n", report.perception,
                                report.matcher_feature.empty() ? "" : " (" + report.matcher_feature + ")");
  out += "| episode | precision | recall | matches | trav IoU teach | trav IoU robot | loc steps | loc ±tol | loc err | loc abs err | lost |\n";
  out += "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& e : report.episodes) out += row(e);
  out += row(report.total);
  for (const auto& e : report.episodes)
    if (!e.error.empty()) out += fmt::format("\n{}: {}", e.name, e.error);
  const LatencySamples& t = report.total.latency;
  out += "\n| median latency (ms) | segment | extract | match (pair) | traversability | no-gt step |\n";
  out += "|---|---|---|---|---|---|\n";
  out += fmt::format("| {} calls | {:.2f} | {:.2f} | {:.2f} | {:.2f} | {:.2f} |\n", t.segment_ms.size(),
                     medianOf(t.segment_ms), medianOf(t.extract_ms), medianOf(t.match_ms),
                     medianOf(t.traversability_ms), medianOf(t.step_ms));
  return out;
}

nlohmann::json perceptionCheckJson(const PerceptionCheckReport& report) {
  nlohmann::json episodes = nlohmann::json::array();
  for (const auto& e : report.episodes) episodes.push_back(toJson(e));
  const LatencySamples& t = report.total.latency;
  return {{"perception", report.perception},
          {"matcher_feature", report.matcher_feature},
          {"episodes", episodes},
          {"total", toJson(report.total)},
          {"median_latency_ms",
           {{"segment", medianOf(t.segment_ms)},
            {"extract", medianOf(t.extract_ms)},
            {"match", medianOf(t.match_ms)},
            {"traversability", medianOf(t.traversability_ms)},
            {"no_gt_step", medianOf(t.step_ms)}}}};
}

}  // namespace tango::eval
