#pragma once
// The summary chart (summary.png) of the main-table runs (teach goals, the largest step
// budget): one column per goal source, success % bars with their 95 % Wilson interval
// above SPL bars, per controller and difficulty, and a legend row below. Every text is
// measured before it is placed, so labels, legend and axis titles never overlap. BGR
// image for imwrite.
#include <opencv2/core/mat.hpp>
#include <vector>

#include "eval/report.hpp"

namespace tango::eval {

cv::Mat drawSummaryFigure(const std::vector<GroupStats>& groups);

}  // namespace tango::eval
