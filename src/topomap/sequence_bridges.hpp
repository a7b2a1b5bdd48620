#pragma once
// Bridges across the gaps of a teach run. Where no correspondence joins two consecutive
// teach images (a close-up of a bare wall, a turn in place facing a corner: views the
// matcher finds nothing in), the graph falls apart and every node before the gap is
// unreachable from the goal: each of those views gets the same cost and the controller
// heads for the farthest point in view instead of along the run. Consecutive teach images
// are a step apart, so a segment of one overlaps the segment at about the same pixels in
// the next: a gap is bridged by joining each segment to its most-overlapping segment on the
// other side (kSequence edges, weight 1: an unverified step, not the same object).
#include <vector>

#include "perception/segments.hpp"
#include "topomap/object_graph.hpp"

namespace tango::topomap {

// The kSequence edges that join image k to image k+1 wherever no path of `edges` does,
// for every k, as node ids (image i's nodes start at the sum of the earlier images'
// segment counts). Empty when every pair of consecutive images is already joined.
std::vector<MapEdge> sequenceBridges(const std::vector<perception::Segments>& segments,
                                     const std::vector<MapEdge>& edges);

}  // namespace tango::topomap
