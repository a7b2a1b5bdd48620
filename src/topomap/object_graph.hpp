#pragma once
// The object-level topological graph (docs/reference.md §7): one node per segment of every teach
// image, intra-image edges (Delaunay neighbours, weight 1), inter-image edges (segment
// correspondences, weight 0) and sequence edges across the teach run's gaps (weight 1,
// sequence_bridges.hpp). Stored as a CSR adjacency for fast searches.
#include <cstdint>
#include <opencv2/core/types.hpp>
#include <span>
#include <vector>

#include "core/geometry.hpp"

namespace tango::topomap {

struct MapNode {
  int image = 0;                  // teach image index
  int segment = 0;                // segment index within that image (area-descending order)
  int area = 0;                   // mask pixels
  Vec2f centroid{0.f, 0.f};       // mean pixel (x = col, y = row)
  cv::Rect bbox;                  // pixel box of the mask
  std::uint32_t instance_id = 0;  // simulator instance (gt maps), else 0
};

enum class EdgeKind : std::uint8_t {
  kIntra = 0,  // Delaunay neighbours within one image: weight 1
  kInter = 1,     // data association between images: weight 0
  kSequence = 2,  // consecutive teach images that nothing else joins: weight 1 (sequence_bridges.hpp)
};

// Path-length weight of an edge (docs/reference.md §9.3: `margin` weights, intra 1, inter 0;
// a sequence edge is an unverified step, as far as an intra one).
inline int edgeWeight(EdgeKind kind) { return kind == EdgeKind::kInter ? 0 : 1; }

struct MapEdge {
  int a = 0, b = 0;  // node ids, a != b
  EdgeKind kind = EdgeKind::kIntra;
  bool operator==(const MapEdge&) const = default;
};

class ObjectGraph {
 public:
  struct Neighbour {
    int node;
    int weight;
  };

  ObjectGraph() = default;
  // Nodes must be ordered by image, then segment 0, 1, ... within each image; images
  // may have no nodes. Edges are undirected; duplicates are merged (the lighter kind
  // wins). tango::Error on out-of-range or inconsistent input.
  ObjectGraph(int image_count, std::vector<MapNode> nodes, std::vector<MapEdge> edges);

  int imageCount() const { return image_count_; }
  int nodeCount() const { return static_cast<int>(nodes_.size()); }
  const std::vector<MapNode>& nodes() const { return nodes_; }
  const MapNode& node(int id) const { return nodes_[static_cast<std::size_t>(id)]; }
  const std::vector<MapEdge>& edges() const { return edges_; }  // a < b, sorted
  std::span<const Neighbour> neighbours(int node) const;
  // Node ids of `image` are [firstNode(image), firstNode(image) + nodeCountOf(image)).
  int firstNode(int image) const { return image_first_[static_cast<std::size_t>(image)]; }
  int nodeCountOf(int image) const;
  // Node id of (image, segment); -1 if out of range.
  int nodeOf(int image, int segment) const;
  std::size_t memoryBytes() const;

 private:
  int image_count_ = 0;
  std::vector<MapNode> nodes_;
  std::vector<MapEdge> edges_;
  std::vector<int> image_first_;  // image_count + 1 offsets into nodes_
  std::vector<int> adj_offset_;   // node_count + 1 offsets into adj_
  std::vector<Neighbour> adj_;
};

// Path length treated as "no path" (docs/reference.md §9.3 uses 1e6).
inline constexpr int kUnreachable = 1'000'000;

// Shortest path length from every node to the nearest of `targets` with 0/1 edge
// weights (0-1 BFS, O(V + E)); kUnreachable where no path exists. tango::Error if a
// target is out of range. Reuses `out` (resized to nodeCount()).
void graphDistances(const ObjectGraph& graph, std::span<const int> targets, std::vector<int>& out);
std::vector<int> graphDistances(const ObjectGraph& graph, std::span<const int> targets);

}  // namespace tango::topomap
