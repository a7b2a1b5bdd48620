#pragma once
// Place recognition: one unit-length descriptor per frame, so that a view can be compared
// with every map image by a dot product (cosine similarity). Back-ends (perception.place):
//   vlad  VLAD over the matcher's local descriptors (classical/vlad.hpp); its vocabulary is
//         trained on the map's own images when the map is built and stored with the map
//   dnn   an ONNX global-descriptor net, image -> vector (dnn/global_descriptor.hpp)
//   none  no place recognition (the localiser then searches the whole map when it must)
#include <memory>
#include <opencv2/core/mat.hpp>
#include <vector>

#include "core/observation.hpp"
#include "perception/segment_matcher.hpp"

namespace tango::perception {

struct PerceptionConfig;
struct PerceptionContext;

class PlaceDescriber {
 public:
  virtual ~PlaceDescriber() = default;
  // Descriptor of frame `obs`, whose matcher features are `features`: unit length, or all
  // zeros when the frame has nothing to describe (no local features). tango::Error when
  // the input does not suit the back-end (features of a matcher without local descriptors).
  virtual std::vector<float> describe(const Observation& obs, const FrameFeatures& features) const = 0;
};

// Whether config.place can describe the map images whose matcher features are `features`:
// vlad needs local descriptors (the gt matcher has none), at least as many as its words.
bool placeRecognitionAvailable(const PerceptionConfig& config,
                               const std::vector<std::shared_ptr<const FrameFeatures>>& features);

// What config.place learns from the map images before describing them: the VLAD vocabulary
// (words x descriptor size, CV_32F); an empty matrix for back-ends that learn nothing.
// `features` are the matcher's features of the map images. Deterministic given the seed.
cv::Mat trainPlaceVocabulary(const PerceptionConfig& config,
                             const std::vector<std::shared_ptr<const FrameFeatures>>& features);

// The describer of config.place ("none" is an error); `vocabulary` is what
// trainPlaceVocabulary returned for the same config.
std::unique_ptr<PlaceDescriber> makePlaceDescriber(const PerceptionConfig& config, const PerceptionContext& context,
                                                   const cv::Mat& vocabulary);

}  // namespace tango::perception
