#include "topomap/place_index.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "perception/perception_config.hpp"

namespace tango::topomap {
namespace {

perception::PerceptionContext contextOf(const TopoMap& map) { return {map.meta.camera, nullptr}; }

}  // namespace

PlaceData describeMapPlaces(const TopoMap& map,
                            const std::vector<std::shared_ptr<const perception::FrameFeatures>>& features,
                            const std::vector<cv::Mat>& rgb) {
  const perception::PerceptionConfig& pc = map.meta.perception;
  require(static_cast<int>(features.size()) == map.imageCount(), "place descriptors: {} features for {} map images",
          features.size(), map.imageCount());
  for (const auto& f : features) require(f != nullptr, "place descriptors: missing map image features");
  PlaceData out;
  if (features.empty() || !perception::placeRecognitionAvailable(pc, features)) return out;
  require(pc.place != perception::PlaceBackend::kDnn || static_cast<int>(rgb.size()) == map.imageCount(),
          "place descriptors: perception.place = dnn needs the {} map images, has {}", map.imageCount(), rgb.size());
  out.kind = pc.place;
  out.vocabulary = perception::trainPlaceVocabulary(pc, features);
  const auto describer = perception::makePlaceDescriber(pc, contextOf(map), out.vocabulary);
  std::vector<std::vector<float>> rows(features.size());
  parallelFor(rows.size(), [&](std::size_t i) {
    Observation obs;
    if (!rgb.empty()) obs.rgb = rgb[i];
    rows[i] = describer->describe(obs, *features[i]);
  });
  out.descriptors.create(map.imageCount(), static_cast<int>(rows.front().size()), CV_32F);
  for (int i = 0; i < map.imageCount(); ++i) {
    require(static_cast<int>(rows[i].size()) == out.descriptors.cols,
            "place descriptors: image {} has {} values, image 0 {}", i, rows[i].size(), out.descriptors.cols);
    std::copy(rows[i].begin(), rows[i].end(), out.descriptors.ptr<float>(i));
  }
  return out;
}

PlaceIndex::PlaceIndex(PlaceData data, std::unique_ptr<perception::PlaceDescriber> describer)
    : places_(std::move(data)), describer_(std::move(describer)) {
  require(!places_.empty() && describer_ != nullptr, "place index: no place descriptors");
}

PlaceIndex::~PlaceIndex() = default;

std::vector<float> PlaceIndex::describe(const Observation& obs, const perception::FrameFeatures& features) const {
  return describer_->describe(obs, features);
}

std::vector<PlaceCandidate> PlaceIndex::rank(const std::vector<float>& query, int k, int end) const {
  const cv::Mat& d = places_.descriptors;
  require(static_cast<int>(query.size()) == d.cols, "place index: query descriptor has {} values: the map's have {}",
          query.size(), d.cols);
  end = std::clamp(end, 0, d.rows);
  std::vector<PlaceCandidate> all;
  all.reserve(static_cast<std::size_t>(end));
  for (int i = 0; i < end; ++i) {
    const float* row = d.ptr<float>(i);
    double dot = 0;
    for (int j = 0; j < d.cols; ++j) dot += static_cast<double>(row[j]) * query[j];
    all.push_back({i, static_cast<float>(dot)});
  }
  const auto better = [](const PlaceCandidate& a, const PlaceCandidate& b) {
    return a.similarity > b.similarity || (a.similarity == b.similarity && a.image < b.image);
  };
  const std::size_t n = std::min<std::size_t>(all.size(), static_cast<std::size_t>(std::max(k, 0)));
  std::partial_sort(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(n), all.end(), better);
  all.resize(n);
  return all;
}

std::shared_ptr<const PlaceIndex> makePlaceIndex(
    const TopoMap& map, const std::vector<std::shared_ptr<const perception::FrameFeatures>>& features) {
  PlaceData data = map.places.empty() ? describeMapPlaces(map, features, map.images) : map.places;
  if (data.empty()) return nullptr;
  perception::PerceptionConfig pc = map.meta.perception;
  pc.place = data.kind;  // the kind the descriptors were made with
  auto describer = perception::makePlaceDescriber(pc, contextOf(map), data.vocabulary);
  return std::make_shared<PlaceIndex>(std::move(data), std::move(describer));
}

}  // namespace tango::topomap
