#pragma once
// Classical segmenter: Felzenszwalb-Huttenlocher graph segmentation (felzenszwalb.hpp) in
// CIE Lab, then region merging on the adjacency graph: adjacent regions of similar mean
// colour merge, regions below the minimum area or thinner than the minimum thickness (blurred
// edges between two regions) merge into their most similar neighbour,
// and only the largest `max_segments` regions are kept (the rest are not segments).
// Segments are disjoint, 4-connected and area-descending. No learned weights.
#include <memory>

#include "perception/classical/classical_config.hpp"
#include "perception/segmenter.hpp"

namespace tango::perception {

// Segments of an RGB (CV_8UC3, RGB order) image; tango::Error on an empty image or another type.
Segments graphSegment(const cv::Mat& rgb, const GraphSegmenterConfig& config);

// Merges regions of a CV_32SC1 label image (labels 0..n-1) with per-pixel colours `lab`
// (CV_32FC3, same size): adjacent regions closer than `merge_distance` in mean colour, then
// (smallest first, into the most similar neighbour) regions below `min_area_px` or thinner
// than `min_thickness_px` (mean width 2·area/perimeter). Returns the new label image
// (labels 0..m-1, relabelled by descending area).
cv::Mat mergeRegions(const cv::Mat& labels, const cv::Mat& lab, double merge_distance, int min_area_px,
                     double min_thickness_px = 0.0);

// Validates `config` (tango::Error) and returns the segmenter.
std::unique_ptr<Segmenter> makeGraphSegmenter(const GraphSegmenterConfig& config);

}  // namespace tango::perception
