#pragma once
// Intra-image edges of the object graph (docs/reference.md §7.3): the Delaunay triangulation of the
// segment centroids, or the complete graph for <= 3 points.
#include <utility>
#include <vector>

#include "core/geometry.hpp"

namespace tango::topomap {

// Unordered neighbour pairs (i < j, sorted, unique) of the Delaunay triangulation of
// `points` (OpenCV Subdiv2D). Robust where Subdiv2D is not (docs/models_opencv.md §4):
// exact duplicates get a tiny deterministic jitter, triangles touching Subdiv2D's
// virtual outer vertices are dropped, collinear inputs give the chain along the line
// (the reference's Qhull raises there and skips the episode), and a point Subdiv2D
// refuses is joined to its nearest inserted neighbour. Never throws on finite input;
// tango::Error on non-finite coordinates.
std::vector<std::pair<int, int>> delaunayEdges(const std::vector<Vec2f>& points);

}  // namespace tango::topomap
