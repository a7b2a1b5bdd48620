#pragma once
// Place recognition from an ONNX global-descriptor net (NetVLAD / CosPlace style): the RGB
// frame, resized to the net input and normalised with the ImageNet mean/std, gives one
// vector, which is L2-normalised here.
//   <input> [1,3,H,W] -> <output> [1,D] (or [1,D,1,1], as pooling exports give it)
#include <memory>
#include <vector>

#include "perception/dnn/dnn_config.hpp"
#include "perception/place_describer.hpp"

namespace tango::perception {

// [1,D] or [1,D,1,1] net output -> unit vector (zeros when the output is all zero).
// tango::Error naming the shape on anything else or on non-finite values.
std::vector<float> unitGlobalDescriptor(const cv::Mat& output);

// Loads the export and checks its signature with a warm-up frame. tango::Error naming the
// file on a missing model, wrong tensor names or an output of another shape.
std::unique_ptr<PlaceDescriber> makeOnnxGlobalDescriber(const GlobalDescriptorConfig& config);

}  // namespace tango::perception
