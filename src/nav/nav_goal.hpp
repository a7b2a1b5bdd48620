#pragma once
// Where the Navigator should go, in terms of the map: a node, an object picked in a teach
// image (by mask or by pixel), the last teach image's object of a category, a simulator
// instance, or the goal node stored in the map.
#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <string>
#include <string_view>

#include "core/categories.hpp"
#include "topomap/topo_map.hpp"

namespace tango::nav {

struct NavGoal {
  enum class Kind { kStored, kNode, kImageMask, kImagePixel, kCategory, kInstance };
  Kind kind = Kind::kStored;
  int node = -1;                  // kNode
  int image = -1;                 // kImageMask, kImagePixel: teach image index
  cv::Mat mask;                   // kImageMask: CV_8UC1, nonzero = the goal object (any size: resized)
  int row = -1, col = -1;         // kImagePixel: a pixel of the goal object in `image`
  std::string category;           // kCategory
  std::uint32_t instance_id = 0;  // kInstance (maps built from simulator instance ids)

  static NavGoal stored();  // the map's meta.goal_node (tango map build stores it when known)
  static NavGoal mapNode(int node);
  static NavGoal imageMask(int image, cv::Mat mask);
  static NavGoal imagePixel(int image, int row, int col);
  static NavGoal lastImageCategory(std::string category);
  static NavGoal instance(std::uint32_t id);

  std::string describe() const;  // as parseNavGoal reads it ("image:3,mask" for masks)
};

// A goal placed in a map.
struct ResolvedGoal {
  int node = -1;
  int image = -1;                 // the node's teach image (caps the localisation window)
  std::uint32_t instance_id = 0;  // the simulator instance it shows (0: not known)
};

// tango::Error naming the goal and why when it is not in the map: node or image out of
// range, no segment overlapping the mask or covering the pixel, no stored goal, no object
// of that category in the last image (`categories` are needed, and a map whose nodes
// carry instance ids), no node showing the instance.
ResolvedGoal resolveGoal(const topomap::TopoMap& map, const NavGoal& goal, const InstanceCategories* categories);

// "map" | "node:N" | "image:I,pixel:ROW,COL" | "image:I,mask:PNG" | "category:NAME" |
// "instance:ID". A mask PNG is read here (nonzero = goal). tango::Error on anything else.
NavGoal parseNavGoal(std::string_view text);

}  // namespace tango::nav
