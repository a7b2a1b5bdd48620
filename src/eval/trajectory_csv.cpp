#include "eval/trajectory_csv.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace tango::eval {
namespace {

void requireFinite(const Pose& p, std::size_t step) {
  require(p.position.allFinite() && std::isfinite(p.yaw_rad), "trajectory step {}: pose is not finite", step);
}

const std::string& plainName(const std::string& s, const char* what, std::size_t step) {
  require(s.find_first_of(",\"\n\r") == std::string::npos,
          "trajectory step {}: {} '{}' holds a comma, quote or newline", step, what, s);
  return s;
}

// 6 decimals: micrometres and microradians, far below the simulator's resolution.
std::string poseCells(const Pose& p) {
  return fmt::format("{:.6f},{:.6f},{:.6f},{:.6f}", p.position.x(), p.position.y(), p.position.z(), p.yaw_rad);
}

std::string optionalCell(const std::optional<int>& v) { return v ? std::to_string(*v) : ""; }

}  // namespace

std::string trajectoryCsv(const std::vector<TrajectoryStep>& steps, const Pose& final_pose) {
  std::string csv = std::string(kTrajectoryCsvHeader) + "\n";
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const TrajectoryStep& s = steps[i];
    requireFinite(s.pose, i);
    require(std::isfinite(s.forward_m) && std::isfinite(s.turn_rad), "trajectory step {}: action is not finite", i);
    require(!s.confidence || (*s.confidence >= 0.0 && *s.confidence <= 1.0),
            "trajectory step {}: confidence is not in [0, 1]", i);
    csv += fmt::format("{},{},{:.6f},{:.6f},{},{},{},{},{},{}\n", i, poseCells(s.pose), s.forward_m, s.turn_rad,
                       s.collided ? 1 : 0, plainName(s.controller, "controller", i),
                       plainName(s.localization, "localization", i), optionalCell(s.teach_image),
                       s.confidence ? fmt::format("{:.4f}", *s.confidence) : "", optionalCell(s.nearest_teach_image));
  }
  requireFinite(final_pose, steps.size());
  csv += fmt::format("{},{},,,,,,,,\n", steps.size(), poseCells(final_pose));
  return csv;
}

void writeTrajectoryCsv(const std::filesystem::path& path, const std::vector<TrajectoryStep>& steps,
                        const Pose& final_pose) {
  std::filesystem::create_directories(path.parent_path());
  writeFileAtomic(path, trajectoryCsv(steps, final_pose));
}

}  // namespace tango::eval
