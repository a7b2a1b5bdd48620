#include "topomap/map_places_io.hpp"

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "core/error.hpp"
#include "core/npy.hpp"

using nlohmann::json;

namespace tango::topomap {
namespace {

constexpr const char* kDescriptors = "places/descriptors.npy";
constexpr const char* kVocabulary = "places/vocabulary.npy";

cv::Mat readMatrix(const std::function<std::string(const std::string&)>& read, const char* rel) {
  const cv::Mat m = decodeNpy(read(rel), rel);
  require(m.type() == CV_32FC1, "'{}': expected a float32 [rows, cols] array", rel);
  require(cv::checkRange(m), "'{}' has non-finite values", rel);
  return m;
}

}  // namespace

json savePlaces(const PlaceData& places, const std::function<void(const std::string&, const std::string&)>& put) {
  if (places.empty()) return nullptr;
  json j = {{"kind", enumName(places.kind)}, {"dims", places.descriptors.cols}};
  put(kDescriptors, encodeNpy(places.descriptors));
  if (!places.vocabulary.empty()) {
    put(kVocabulary, encodeNpy(places.vocabulary));
    j["words"] = places.vocabulary.rows;
  }
  return j;
}

PlaceData loadPlaces(const json& j, const std::function<std::string(const std::string&)>& read, int image_count) {
  PlaceData places;
  if (j.is_null()) return places;
  require(j.is_object(), "map.json places: expected an object or null");
  const std::string kind = j.at("kind").get<std::string>();
  const auto parsed = enumNames(perception::PlaceBackend{}).tryParse(kind);
  require(parsed && *parsed != perception::PlaceBackend::kNone, "map.json places.kind = '{}': expected vlad or dnn",
          kind);
  places.kind = *parsed;
  const int dims = j.at("dims").get<int>();
  places.descriptors = readMatrix(read, kDescriptors);
  require(places.descriptors.rows == image_count && places.descriptors.cols == dims,
          "'{}' is {} x {}: map.json says {} images x {} dims", kDescriptors, places.descriptors.rows,
          places.descriptors.cols, image_count, dims);
  if (places.kind == perception::PlaceBackend::kVlad) {
    const int words = j.at("words").get<int>();
    places.vocabulary = readMatrix(read, kVocabulary);
    require(places.vocabulary.rows == words && words * places.vocabulary.cols == dims,
            "'{}' is {} x {}: map.json says {} words for {} dims", kVocabulary, places.vocabulary.rows,
            places.vocabulary.cols, words, dims);
  }
  return places;
}

}  // namespace tango::topomap
