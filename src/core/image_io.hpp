#pragma once
// Image files in and out. Reading is bounded twice: by file size (file_io.hpp) and by
// the pixel count the header declares, checked before OpenCV allocates anything, so a
// 100-byte PNG that claims 100000 x 100000 pixels is an error, not a 30 GB allocation.
// Only PNG, JPEG and TIFF are decoded; the other formats OpenCV knows are refused.
#include <opencv2/core/mat.hpp>

#include <filesystem>
#include <string>

namespace tango {

inline constexpr long long kMaxImagePixels = 1LL << 26;  // 67 M pixels, e.g. 8192 x 8192

// Decodes PNG, JPEG or TIFF bytes with cv::IMREAD_UNCHANGED (`flags` otherwise).
// tango::Error naming `what` if the format is another, the header declares more than
// kMaxImagePixels pixels, or the data is corrupt.
cv::Mat decodeImage(const std::string& bytes, const std::string& what, int flags = -1);

// Reads an image file (decodeImage); tango::Error naming the file if it is missing, not a
// regular file, larger than kMaxDataFileBytes or cannot be decoded.
cv::Mat readImage(const std::filesystem::path& path);

// Encodes `image` by the extension of `path` and writes it atomically. tango::Error, before
// anything is written, if the format cannot hold the image as it is: .png takes 8- or
// 16-bit, .jpg/.jpeg 8-bit, .tif/.tiff 8-, 16-bit or float32/float64 images, with 1, 3 or
// 4 channels (jpg: 1 or 3). No silent conversion (a float image is not rounded to bytes).
void writeImageAtomic(const std::filesystem::path& path, const cv::Mat& image);

}  // namespace tango
