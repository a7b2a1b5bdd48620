#pragma once
// Place recognition over a whole map: every map image has a place descriptor
// (perception/place_describer.hpp: VLAD over the matcher's local descriptors with a
// vocabulary trained on the map's own images, or an ONNX global descriptor); a query
// view is ranked against all of them by cosine similarity. The localiser verifies the
// best candidates by segment matching when the start is unknown or the window search is
// lost (docs/topomap.md).
#include <memory>
#include <vector>

#include "perception/place_describer.hpp"
#include "perception/segment_matcher.hpp"
#include "topomap/topo_map.hpp"

namespace tango::topomap {

struct PlaceCandidate {
  int image = 0;          // map image
  float similarity = 0;   // cosine similarity with the query, in [-1, 1]
};

// The place data of `map` for map.meta.perception.place: the vocabulary trained on and the
// descriptors of the map images, from `features` (the matcher's features of every map
// image, in order) and `rgb` (the map images; needed by dnn only). Empty when place is
// none or the features have no local descriptors (vlad over the gt matcher). tango::Error
// if `features` or `rgb` do not match the map.
PlaceData describeMapPlaces(const TopoMap& map,
                            const std::vector<std::shared_ptr<const perception::FrameFeatures>>& features,
                            const std::vector<cv::Mat>& rgb);

class PlaceIndex {
 public:
  // `data` must be non-empty; `describer` describes queries the way data was made.
  PlaceIndex(PlaceData data, std::unique_ptr<perception::PlaceDescriber> describer);
  ~PlaceIndex();

  int imageCount() const { return places_.descriptors.rows; }
  const PlaceData& data() const { return places_; }
  std::vector<float> describe(const Observation& obs, const perception::FrameFeatures& features) const;
  // The `k` images of [0, end) most similar to `query` (a describe() result), best first;
  // ties go to the lower image. tango::Error if the query has another size.
  std::vector<PlaceCandidate> rank(const std::vector<float>& query, int k, int end) const;

 private:
  PlaceData places_;
  std::unique_ptr<perception::PlaceDescriber> describer_;
};

// The place index the localiser uses for `map`: the map's own descriptors (format 2), else
// those describeMapPlaces computes from `features` (a version-1 map, or one built without).
// nullptr when there is no place recognition for this map (place none, gt matcher).
std::shared_ptr<const PlaceIndex> makePlaceIndex(
    const TopoMap& map, const std::vector<std::shared_ptr<const perception::FrameFeatures>>& features);

}  // namespace tango::topomap
