#include "perception/segments.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"

namespace tango::perception {

cv::Mat Segments::fullMask(std::size_t i) const {
  require(i < items.size(), "segment index {} out of range ({} segments)", i, items.size());
  cv::Mat full(height, width, CV_8UC1, cv::Scalar(0));
  const Segment& s = items[i];
  cv::Mat roi = full(s.bbox);
  roi.setTo(255, s.mask);
  return full;
}

cv::Mat Segments::labelImage() const {
  cv::Mat labels(height, width, CV_32SC1, cv::Scalar(-1));
  std::vector<std::size_t> order(items.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return items[a].area > items[b].area; });
  for (auto i : order) {
    cv::Mat roi = labels(items[i].bbox);
    roi.setTo(static_cast<int>(i), items[i].mask);
  }
  return labels;
}

void Segments::validate() const {
  require((width > 0 && height > 0) || items.empty(), "segments: image size {}x{} is not positive", width, height);
  const cv::Rect image(0, 0, width, height);
  for (std::size_t i = 0; i < items.size(); ++i) {
    const Segment& s = items[i];
    require((s.bbox & image) == s.bbox && s.bbox.area() > 0, "segment {}: box ({}, {}, {}x{}) not inside {}x{} image",
            i, s.bbox.x, s.bbox.y, s.bbox.width, s.bbox.height, width, height);
    require(s.mask.type() == CV_8UC1 && s.mask.size() == s.bbox.size(), "segment {}: mask is not CV_8UC1 of its box",
            i);
    const int area = cv::countNonZero(s.mask);
    require(area == s.area && area > 0, "segment {}: area {} but mask has {} pixels", i, s.area, area);
    require(std::isfinite(s.centroid.x()) && std::isfinite(s.centroid.y()), "segment {}: centroid not finite", i);
  }
}

Segment segmentFromMask(const cv::Mat& full_mask) {
  require(full_mask.type() == CV_8UC1, "segmentFromMask: mask type {}: expected CV_8UC1", full_mask.type());
  Segment s;
  const cv::Rect box = cv::boundingRect(full_mask);
  if (box.area() == 0) return s;
  s.bbox = box;
  s.mask = (full_mask(box) != 0);
  double sx = 0, sy = 0;
  int n = 0;
  for (int r = 0; r < s.mask.rows; ++r) {
    const auto* row = s.mask.ptr<std::uint8_t>(r);
    for (int c = 0; c < s.mask.cols; ++c)
      if (row[c]) {
        sx += c;
        sy += r;
        ++n;
      }
  }
  s.area = n;
  s.centroid = Vec2f(static_cast<float>(box.x + sx / n), static_cast<float>(box.y + sy / n));
  return s;
}

void sortByAreaDescending(Segments& segments) {
  std::stable_sort(segments.items.begin(), segments.items.end(),
                   [](const Segment& a, const Segment& b) { return a.area > b.area; });
}

}  // namespace tango::perception
