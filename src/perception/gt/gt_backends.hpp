#pragma once
// Ground-truth perception from the simulator's instance ids (Observation::instances):
// a segment per visible instance above the area threshold; two segments correspond iff
// they show the same instance; traversable = instance of a traversable category;
// depth = the sensor's.
#include <memory>

#include "perception/depth_source.hpp"
#include "perception/gt/gt_config.hpp"
#include "perception/perception_config.hpp"
#include "perception/segment_matcher.hpp"
#include "perception/segmenter.hpp"
#include "perception/traversability.hpp"

namespace tango::perception {

std::unique_ptr<Segmenter> makeGtSegmenter(const GtConfig& config, const PerceptionContext& context);
std::unique_ptr<SegmentMatcher> makeGtSegmentMatcher();
// Needs context.categories (tango::Error without it): the table is read once.
std::unique_ptr<Traversability> makeGtTraversability(const PerceptionContext& context);
// Observation::depth as it is (tango::Error if the observation has none).
std::unique_ptr<DepthSource> makeSensorDepth();

}  // namespace tango::perception
