#pragma once
// Bar chart of success % per controller and difficulty, one panel per goal source
// (main-table runs: teach goals, the largest step budget). BGR image for imwrite.
#include <opencv2/core/mat.hpp>
#include <vector>

#include "eval/report.hpp"

namespace tango::eval {

cv::Mat drawSummaryFigure(const std::vector<GroupStats>& groups);

}  // namespace tango::eval
