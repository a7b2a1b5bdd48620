#pragma once
// Top-down picture of one run: the house, navigable area, teach path and markers
// (sim::drawTopDownMap), the executed trajectory coloured by the acting controller
// (TANGO magenta, RoboHop brown), the success radius, and a banner with the outcome and
// a legend of every mark (teach path, start markers, goal).
#include <opencv2/core/mat.hpp>

#include "eval/episode_runner.hpp"
#include "sim/top_down_map.hpp"

namespace tango::eval {

// The run-independent layers of an episode's picture (computed once per episode).
struct RunFigureBase {
  cv::Mat image;  // RGB
  sim::TopDownFrame frame;
  bool has_alt_goal = false;  // the legend lists the alt-goal ring
};
RunFigureBase makeRunFigureBase(const World& world, const sim::Episode& episode);

// BGR, ready for imwrite.
cv::Mat drawRunFigure(const RunFigureBase& base, const RunTrace& trace, const EpisodeResult& result);

}  // namespace tango::eval
