#include "topomap/object_graph.hpp"

#include <algorithm>
#include <deque>

#include "core/error.hpp"

namespace tango::topomap {

ObjectGraph::ObjectGraph(int image_count, std::vector<MapNode> nodes, std::vector<MapEdge> edges)
    : image_count_(image_count), nodes_(std::move(nodes)) {
  require(image_count >= 0, "object graph: image count {}: expected >= 0", image_count);
  const int n = static_cast<int>(nodes_.size());
  image_first_.assign(static_cast<std::size_t>(image_count) + 1, 0);
  int expected_segment = 0, last_image = -1;
  for (int i = 0; i < n; ++i) {
    const MapNode& nd = nodes_[i];
    require(nd.image >= 0 && nd.image < image_count, "object graph: node {} image {}: expected 0..{}", i, nd.image,
            image_count - 1);
    require(nd.image >= last_image, "object graph: node {} image {} after image {}: nodes must be ordered by image",
            i, nd.image, last_image);
    if (nd.image != last_image) expected_segment = 0;
    require(nd.segment == expected_segment, "object graph: node {} (image {}) segment {}: expected {}", i, nd.image,
            nd.segment, expected_segment);
    ++expected_segment;
    last_image = nd.image;
    ++image_first_[static_cast<std::size_t>(nd.image) + 1];
  }
  for (int im = 0; im < image_count; ++im) image_first_[im + 1] += image_first_[im];

  for (MapEdge& e : edges) {
    require(e.a >= 0 && e.a < n && e.b >= 0 && e.b < n, "object graph: edge ({}, {}) outside nodes 0..{}", e.a, e.b,
            n - 1);
    require(e.a != e.b, "object graph: self-loop on node {}", e.a);
    require(e.kind == EdgeKind::kIntra || e.kind == EdgeKind::kInter || e.kind == EdgeKind::kSequence,
            "object graph: edge ({}, {}) has kind {}", e.a, e.b, static_cast<int>(e.kind));
    if (e.a > e.b) std::swap(e.a, e.b);
  }
  // Sort by pair, lighter kind (inter, weight 0) first, then keep one edge per pair.
  std::sort(edges.begin(), edges.end(), [](const MapEdge& x, const MapEdge& y) {
    if (x.a != y.a) return x.a < y.a;
    if (x.b != y.b) return x.b < y.b;
    return edgeWeight(x.kind) < edgeWeight(y.kind);
  });
  edges.erase(std::unique(edges.begin(), edges.end(),
                          [](const MapEdge& x, const MapEdge& y) { return x.a == y.a && x.b == y.b; }),
              edges.end());
  edges_ = std::move(edges);

  adj_offset_.assign(static_cast<std::size_t>(n) + 1, 0);
  for (const MapEdge& e : edges_) ++adj_offset_[e.a + 1], ++adj_offset_[e.b + 1];
  for (int i = 0; i < n; ++i) adj_offset_[i + 1] += adj_offset_[i];
  adj_.resize(static_cast<std::size_t>(adj_offset_[n]));
  std::vector<int> fill(adj_offset_.begin(), adj_offset_.end() - 1);
  for (const MapEdge& e : edges_) {
    const int w = edgeWeight(e.kind);
    adj_[fill[e.a]++] = {e.b, w};
    adj_[fill[e.b]++] = {e.a, w};
  }
}

std::span<const ObjectGraph::Neighbour> ObjectGraph::neighbours(int node) const {
  require(node >= 0 && node < nodeCount(), "object graph: node {} outside 0..{}", node, nodeCount() - 1);
  return {adj_.data() + adj_offset_[node], adj_.data() + adj_offset_[node + 1]};
}

int ObjectGraph::nodeCountOf(int image) const {
  require(image >= 0 && image < image_count_, "object graph: image {} outside 0..{}", image, image_count_ - 1);
  return image_first_[image + 1] - image_first_[image];
}

int ObjectGraph::nodeOf(int image, int segment) const {
  if (image < 0 || image >= image_count_) return -1;
  if (segment < 0 || segment >= nodeCountOf(image)) return -1;
  return image_first_[image] + segment;
}

std::size_t ObjectGraph::memoryBytes() const {
  return sizeof(*this) + nodes_.capacity() * sizeof(MapNode) + edges_.capacity() * sizeof(MapEdge) +
         (image_first_.capacity() + adj_offset_.capacity()) * sizeof(int) + adj_.capacity() * sizeof(Neighbour);
}

void graphDistances(const ObjectGraph& graph, std::span<const int> targets, std::vector<int>& out) {
  const int n = graph.nodeCount();
  out.assign(static_cast<std::size_t>(n), kUnreachable);
  std::deque<int> queue;
  for (int t : targets) {
    require(t >= 0 && t < n, "graph distances: target node {} outside 0..{}", t, n - 1);
    if (out[t] != 0) queue.push_back(t);
    out[t] = 0;
  }
  // 0-1 BFS: weight-0 relaxations go to the front, weight-1 to the back; a node may be
  // popped more than once, the stale pops are skipped by the distance check.
  while (!queue.empty()) {
    const int u = queue.front();
    queue.pop_front();
    const int du = out[u];
    for (const auto& nb : graph.neighbours(u)) {
      const int dv = du + nb.weight;
      if (dv < out[nb.node]) {
        out[nb.node] = dv;
        if (nb.weight == 0)
          queue.push_front(nb.node);
        else
          queue.push_back(nb.node);
      }
    }
  }
}

std::vector<int> graphDistances(const ObjectGraph& graph, std::span<const int> targets) {
  std::vector<int> out;
  graphDistances(graph, targets, out);
  return out;
}

}  // namespace tango::topomap
