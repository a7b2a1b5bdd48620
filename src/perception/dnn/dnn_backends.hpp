#pragma once
// The foundation-model back-ends (ONNX through OpenCV DNN), for the perception factory.
#include "perception/dnn/clip_traversability.hpp"
#include "perception/dnn/depth_anything.hpp"
#include "perception/dnn/dnn_config.hpp"
#include "perception/dnn/fastsam_segmenter.hpp"
#include "perception/dnn/global_descriptor.hpp"
#include "perception/dnn/superpoint_lightglue.hpp"
