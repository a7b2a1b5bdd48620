#pragma once
// A folder of camera frames as one's own camera or a bag export writes them: PNG / JPEG
// files named in any scheme, ordered naturally (frame_9.png before frame_10.png), with an
// optional parallel folder of depth files of the same stems.
#include <filesystem>
#include <string_view>
#include <vector>

#include <opencv2/core/mat.hpp>

namespace tango {

// Natural order: runs of digits compare by value ("frame_9" < "frame_10"), the rest by
// character; equal values with more leading zeros sort first.
bool naturalLess(std::string_view a, std::string_view b);

// The .png / .jpg / .jpeg files (any case) of `dir` in natural order; other files are
// ignored. When every name is the same prefix + number + suffix, the numbers must step
// regularly: a gap (frame_3 between frame_2 and frame_4 missing) is a tango::Error naming
// the missing frame, never a silently shorter run. tango::Error on a missing folder or
// one with no image.
std::vector<std::filesystem::path> listFrameFiles(const std::filesystem::path& dir);

// DEPTH_DIR/<stem of frame>.{npy,png,tif,tiff}; tango::Error naming the names tried.
std::filesystem::path depthFileFor(const std::filesystem::path& depth_dir, const std::filesystem::path& frame);

// A colour frame as CV_8UC3 RGB (8-bit grey, BGR or BGRA files are converted).
// tango::Error naming the file if it is missing, undecodable or not 8-bit.
cv::Mat readRgbFile(const std::filesystem::path& path);

}  // namespace tango
