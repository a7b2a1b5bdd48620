#pragma once
// NumPy .npy arrays (format 1.0/2.0/3.0, little-endian, C order) as cv::Mat, so users
// can hand tango the arrays their Python tooling saved. Supported dtypes: bool/u1/i1,
// u2, i2, i4, f4, f8; shapes (H, W) and (H, W, C) with C <= 4.
#include <opencv2/core/mat.hpp>

#include <filesystem>
#include <string>

namespace tango {

// tango::Error naming the file if it is missing, truncated, Fortran-ordered,
// big-endian, of an unsupported dtype or shape.
cv::Mat readNpy(const std::filesystem::path& path);

// Writes a continuous or non-continuous Mat of a supported depth atomically.
void writeNpy(const std::filesystem::path& path, const cv::Mat& array);

// The same in memory: the bytes of an .npy file, and the array in such bytes (`what`
// names the source in messages, as the path does for readNpy).
std::string encodeNpy(const cv::Mat& array);
cv::Mat decodeNpy(const std::string& bytes, const std::string& what);

}  // namespace tango
