#pragma once
// Image segments: what every Segmenter returns and every SegmentMatcher, map and
// controller consumes. Masks may overlap (FastSAM); each is stored cropped to its box.
#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <vector>

#include "core/geometry.hpp"

namespace tango::perception {

struct Segment {
  cv::Rect bbox;                  // pixel box of the mask, inside the image
  cv::Mat mask;                   // CV_8UC1, bbox.size(), nonzero = inside
  int area = 0;                   // number of mask pixels
  Vec2f centroid{0.f, 0.f};       // mean pixel (x = col, y = row)
  std::uint32_t instance_id = 0;  // simulator instance (gt back-ends), else 0
  std::vector<float> descriptor;  // optional appearance embedding (may be empty)

  bool contains(int row, int col) const {
    return bbox.contains(cv::Point(col, row)) && mask.at<std::uint8_t>(row - bbox.y, col - bbox.x) != 0;
  }
};

struct Segments {
  int width = 0, height = 0;   // image size the masks live in
  std::vector<Segment> items;  // area-descending (the reference's order)

  std::size_t size() const { return items.size(); }
  bool empty() const { return items.empty(); }
  // Full-image CV_8UC1 mask (0/255) of segment i.
  cv::Mat fullMask(std::size_t i) const;
  // CV_32SC1 label image: index of the smallest segment covering each pixel, -1 where none
  // (smaller segments are painted last, as the reference paints its goal mask).
  cv::Mat labelImage() const;
  // tango::Error if sizes or boxes are inconsistent or areas/centroids do not match masks.
  void validate() const;
};

// Builds a Segment from a full-image binary mask (nonzero = inside); area 0 if empty.
Segment segmentFromMask(const cv::Mat& full_mask);
// Sorts by area descending (stable: equal areas keep their order).
void sortByAreaDescending(Segments& segments);

}  // namespace tango::perception
