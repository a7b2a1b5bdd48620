#pragma once
// NumPy .npy arrays (format 1.0/2.0/3.0, little-endian, C order) as cv::Mat, so users
// can hand tango the arrays their Python tooling saved. Supported dtypes: bool/u1/i1,
// u2, i2, i4, f4, f8; shapes (H, W) and (H, W, C) with C <= 4.
#include <opencv2/core/mat.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace tango {

// The header of an .npy file held in memory: dtype descr ('<f4', '|O', ...), order,
// shape and where the data starts. tango::Error naming `origin` on a bad magic, an
// unsupported format version, a truncated header or one lacking descr/fortran_order/shape.
struct NpyHeader {
  std::string descr;
  bool fortran_order = false;
  std::vector<long long> shape;  // () for a scalar
  std::size_t data_offset = 0;   // bytes from the start of the file
};
NpyHeader parseNpyHeader(const std::string& bytes, const std::string& origin);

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
