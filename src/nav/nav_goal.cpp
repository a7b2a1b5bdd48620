#include "nav/nav_goal.hpp"

#include <charconv>
#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "topomap/global_planner.hpp"

namespace tango::nav {

NavGoal NavGoal::stored() { return NavGoal{}; }

NavGoal NavGoal::mapNode(int node) {
  NavGoal g;
  g.kind = Kind::kNode;
  g.node = node;
  return g;
}

NavGoal NavGoal::imageMask(int image, cv::Mat mask) {
  NavGoal g;
  g.kind = Kind::kImageMask;
  g.image = image;
  g.mask = std::move(mask);
  return g;
}

NavGoal NavGoal::imagePixel(int image, int row, int col) {
  NavGoal g;
  g.kind = Kind::kImagePixel;
  g.image = image;
  g.row = row;
  g.col = col;
  return g;
}

NavGoal NavGoal::lastImageCategory(std::string category) {
  NavGoal g;
  g.kind = Kind::kCategory;
  g.category = std::move(category);
  return g;
}

NavGoal NavGoal::instance(std::uint32_t id) {
  NavGoal g;
  g.kind = Kind::kInstance;
  g.instance_id = id;
  return g;
}

std::string NavGoal::describe() const {
  switch (kind) {
    case Kind::kStored: return "map";
    case Kind::kNode: return fmt::format("node:{}", node);
    case Kind::kImageMask: return fmt::format("image:{},mask", image);
    case Kind::kImagePixel: return fmt::format("image:{},pixel:{},{}", image, row, col);
    case Kind::kCategory: return "category:" + category;
    case Kind::kInstance: return fmt::format("instance:{}", instance_id);
  }
  return "?";
}

namespace {

int checkedNode(const topomap::TopoMap& map, int node, const NavGoal& goal) {
  require(node >= 0 && node < map.graph.nodeCount(), "goal {}: node {} outside the map's 0..{}", goal.describe(),
          node, map.graph.nodeCount() - 1);
  return node;
}

void requireImage(const topomap::TopoMap& map, const NavGoal& goal) {
  require(goal.image >= 0 && goal.image < map.imageCount(), "goal {}: teach image {} outside the map's 0..{}",
          goal.describe(), goal.image, map.imageCount() - 1);
}

int pixelNode(const topomap::TopoMap& map, const NavGoal& goal) {
  requireImage(map, goal);
  const perception::Segments& segs = map.segments[goal.image];
  require(goal.row >= 0 && goal.row < segs.height && goal.col >= 0 && goal.col < segs.width,
          "goal {}: pixel (row {}, col {}) outside the {}x{} teach image", goal.describe(), goal.row, goal.col,
          segs.width, segs.height);
  // The smallest segment covering the pixel, as the goal mask paints them.
  int best = -1;
  for (std::size_t j = 0; j < segs.size(); ++j)
    if (segs.items[j].contains(goal.row, goal.col) && (best < 0 || segs.items[j].area <= segs.items[best].area))
      best = static_cast<int>(j);
  require(best >= 0, "goal {}: no segment of teach image {} covers that pixel", goal.describe(), goal.image);
  return map.graph.nodeOf(goal.image, best);
}

int categoryNode(const topomap::TopoMap& map, const NavGoal& goal, const InstanceCategories* categories) {
  require(categories != nullptr && !categories->empty(),
          "goal {}: category goals need an instance id -> category table (simulator scenes)", goal.describe());
  const int last = map.imageCount() - 1;
  const int first = map.graph.firstNode(last);
  std::string seen;
  for (int n = first; n < first + map.graph.nodeCountOf(last); ++n) {  // area-descending: the largest first
    const std::uint32_t id = map.graph.node(n).instance_id;
    const std::string* category = id != 0 ? categories->categoryOf(id) : nullptr;
    if (category && *category == goal.category) return n;
    if (category && seen.find(*category) == std::string::npos) seen += (seen.empty() ? "" : ", ") + *category;
  }
  fail("goal {}: no object of category '{}' in the last teach image ({}; categories need a map built with gt "
       "perception)",
       goal.describe(), goal.category, seen.empty() ? "no categorised object" : "it shows " + seen);
}

}  // namespace

ResolvedGoal resolveGoal(const topomap::TopoMap& map, const NavGoal& goal, const InstanceCategories* categories) {
  require(map.graph.nodeCount() > 0, "goal {}: the map has no nodes", goal.describe());
  int node = -1;
  switch (goal.kind) {
    case NavGoal::Kind::kStored:
      require(map.meta.goal_node.has_value(), "goal map: the map stores no goal node (give one: node:N, image:I,...)");
      node = checkedNode(map, *map.meta.goal_node, goal);
      break;
    case NavGoal::Kind::kNode: node = checkedNode(map, goal.node, goal); break;
    case NavGoal::Kind::kImageMask: {
      requireImage(map, goal);
      const auto found = topomap::selectGoalNode(map, goal.image, goal.mask);
      require(found.has_value(), "goal {}: no segment of teach image {} overlaps the goal mask", goal.describe(),
              goal.image);
      node = found->node;
      break;
    }
    case NavGoal::Kind::kImagePixel: node = pixelNode(map, goal); break;
    case NavGoal::Kind::kCategory: node = categoryNode(map, goal, categories); break;
    case NavGoal::Kind::kInstance: {
      const auto found = topomap::lastNodeOfInstance(map.graph, goal.instance_id);
      require(found.has_value(), "goal {}: no map node shows instance {}", goal.describe(), goal.instance_id);
      node = *found;
      break;
    }
  }
  const topomap::MapNode& n = map.graph.node(node);
  return {node, n.image, n.instance_id};
}

namespace {

int parseInt(std::string_view s, std::string_view text) {
  int v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  require(ec == std::errc() && end == s.data() + s.size(), "goal '{}': '{}' is not an integer", text, s);
  return v;
}

// "key:value" → value, or tango::Error.
std::string_view valueOf(std::string_view part, std::string_view key, std::string_view text) {
  require(part.substr(0, key.size() + 1) == std::string(key) + ":", "goal '{}': expected '{}:...' in '{}'", text, key,
          part);
  return part.substr(key.size() + 1);
}

}  // namespace

NavGoal parseNavGoal(std::string_view text) {
  const std::string_view usage =
      "expected map, node:N, image:I,pixel:ROW,COL, image:I,mask:PNG, category:NAME or instance:ID";
  if (text == "map") return NavGoal::stored();
  if (text.starts_with("node:")) return NavGoal::mapNode(parseInt(valueOf(text, "node", text), text));
  if (text.starts_with("category:")) {
    const std::string_view name = valueOf(text, "category", text);
    require(!name.empty(), "goal '{}': empty category", text);
    return NavGoal::lastImageCategory(std::string(name));
  }
  if (text.starts_with("instance:")) {
    const int id = parseInt(valueOf(text, "instance", text), text);
    require(id > 0, "goal '{}': instance ids are >= 1", text);
    return NavGoal::instance(static_cast<std::uint32_t>(id));
  }
  if (text.starts_with("image:")) {
    const auto comma = text.find(',');
    require(comma != std::string_view::npos, "goal '{}': {}", text, usage);
    const int image = parseInt(valueOf(text.substr(0, comma), "image", text), text);
    const std::string_view rest = text.substr(comma + 1);
    if (rest.starts_with("pixel:")) {
      const std::string_view rc = valueOf(rest, "pixel", text);
      const auto c2 = rc.find(',');
      require(c2 != std::string_view::npos, "goal '{}': expected pixel:ROW,COL", text);
      return NavGoal::imagePixel(image, parseInt(rc.substr(0, c2), text), parseInt(rc.substr(c2 + 1), text));
    }
    if (rest.starts_with("mask:")) {
      const std::string path(valueOf(rest, "mask", text));
      cv::Mat mask = readImage(path);
      if (mask.channels() > 1) cv::cvtColor(mask, mask, mask.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
      mask = mask != 0;  // any nonzero pixel, of any bit depth, is the goal
      require(cv::countNonZero(mask) > 0, "goal '{}': the mask '{}' is empty", text, path);
      return NavGoal::imageMask(image, mask);
    }
  }
  fail("goal '{}': {}", text, usage);
}

}  // namespace tango::nav
