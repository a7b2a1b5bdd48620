#pragma once
// VLAD (vector of locally aggregated descriptors) over a frame's local descriptors: each
// descriptor is assigned to its nearest vocabulary word and the residuals to the word are
// summed per word; every word's sum is L2-normalised (intra-normalisation), the vector is
// signed-square-rooted and L2-normalised. The vocabulary is k-means over descriptors of
// the map's own images. Works over any float descriptors (SIFT, SuperPoint: each row
// L2-normalised first) and binary ones (ORB: bits unpacked to 0/1 floats).
#include <memory>
#include <opencv2/core/mat.hpp>
#include <vector>

#include "perception/classical/classical_config.hpp"
#include "perception/place_describer.hpp"

namespace tango::perception {

// Local descriptors (one per row, CV_32FC1 or binary CV_8UC1) as the CV_32F rows VLAD
// works on. tango::Error on another type.
cv::Mat vladInput(const cv::Mat& local_descriptors);

// k-means vocabulary (config.words x D, CV_32F) from the rows of `inputs` (vladInput
// matrices, one per image, all of one width); at most config.max_training_descriptors
// rows, taken evenly. tango::Error if the widths differ or there are fewer rows than words.
cv::Mat trainVladVocabulary(const std::vector<cv::Mat>& inputs, const VladConfig& config);

// VLAD of one image's vladInput rows (words·D floats, unit length; zeros without rows).
// tango::Error if the widths of input and vocabulary differ.
std::vector<float> vladDescriptor(const cv::Mat& input, const cv::Mat& vocabulary);

// Describes frames by the local descriptors of their matcher features.
std::unique_ptr<PlaceDescriber> makeVladDescriber(const cv::Mat& vocabulary);

}  // namespace tango::perception
