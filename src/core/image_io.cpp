#include "core/image_io.hpp"

#include <algorithm>
#include <cstring>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <vector>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/file_io.hpp"

namespace tango {
namespace {

std::uint32_t be(const std::string& b, std::size_t at, int n) {
  std::uint32_t v = 0;
  for (int i = 0; i < n; ++i) v = (v << 8) | static_cast<unsigned char>(b[at + i]);
  return v;
}
std::uint32_t le(const std::string& b, std::size_t at, int n) {
  std::uint32_t v = 0;
  for (int i = n - 1; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(b[at + i]);
  return v;
}

struct HeaderSize {
  long long width = 0, height = 0;
};

// PNG: the IHDR chunk comes first (width, height big-endian at bytes 16 and 20).
std::optional<HeaderSize> pngSize(const std::string& b) {
  if (b.size() < 24 || b.compare(12, 4, "IHDR") != 0) return std::nullopt;
  return HeaderSize{be(b, 16, 4), be(b, 20, 4)};
}

// JPEG: the first start-of-frame marker (SOF0..SOF15 but DHT, JPG, DAC) holds height, width.
std::optional<HeaderSize> jpegSize(const std::string& b) {
  std::size_t at = 2;
  while (at + 4 <= b.size()) {
    if (static_cast<unsigned char>(b[at]) != 0xFF) return std::nullopt;
    const unsigned marker = static_cast<unsigned char>(b[at + 1]);
    if (marker == 0xFF) {  // fill byte
      ++at;
      continue;
    }
    const std::size_t len = be(b, at + 2, 2);
    if (marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC) {
      if (at + 9 > b.size()) return std::nullopt;
      return HeaderSize{be(b, at + 7, 2), be(b, at + 5, 2)};
    }
    if (len < 2) return std::nullopt;
    at += 2 + len;
  }
  return std::nullopt;
}

// TIFF: ImageWidth (256) and ImageLength (257) in the first IFD (classic TIFF; BigTIFF
// is refused by the format check).
std::optional<HeaderSize> tiffSize(const std::string& b) {
  const bool little = b[0] == 'I';
  auto u = [&](std::size_t at, int n) { return little ? le(b, at, n) : be(b, at, n); };
  const std::size_t ifd = u(4, 4);
  if (ifd + 2 > b.size() || ifd < 8) return std::nullopt;
  const std::size_t entries = u(ifd, 2);
  HeaderSize s;
  for (std::size_t i = 0; i < entries && ifd + 2 + 12 * (i + 1) <= b.size(); ++i) {
    const std::size_t e = ifd + 2 + 12 * i;
    const unsigned tag = u(e, 2), type = u(e + 2, 2);
    if (tag != 256 && tag != 257) continue;
    const long long v = type == 3 ? u(e + 8, 2) : type == 4 ? u(e + 8, 4) : -1;
    (tag == 256 ? s.width : s.height) = v;
  }
  return s;
}

}  // namespace

cv::Mat decodeImage(const std::string& bytes, const std::string& what, int flags) {
  std::optional<HeaderSize> size;
  if (bytes.size() >= 8 && bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0)
    size = pngSize(bytes);
  else if (bytes.size() >= 3 && bytes.compare(0, 3, "\xFF\xD8\xFF") == 0)
    size = jpegSize(bytes);
  else if (bytes.size() >= 8 && (bytes.compare(0, 4, "II*\0", 4) == 0 || bytes.compare(0, 4, "MM\0*", 4) == 0))
    size = tiffSize(bytes);
  else
    fail("cannot decode image {}: not a PNG, JPEG or TIFF file", what);
  require(size.has_value(), "cannot decode image {}: corrupt header", what);
  require(size->width > 0 && size->height > 0 && size->width <= kMaxImagePixels && size->height <= kMaxImagePixels &&
              size->width * size->height <= kMaxImagePixels,
          "cannot decode image {}: its header declares {} x {} pixels: expected 1 to {} pixels", what, size->width,
          size->height, kMaxImagePixels);
  cv::Mat image;
  try {
    image = cv::imdecode(cv::Mat(1, static_cast<int>(bytes.size()), CV_8UC1, const_cast<char*>(bytes.data())), flags);
  } catch (const cv::Exception& e) {
    fail("cannot decode image {}: {}", what, e.what());
  }
  require(!image.empty(), "cannot decode image {}: corrupt or unsupported variant", what);
  return image;
}

cv::Mat readImage(const std::filesystem::path& path) {
  return decodeImage(readFile(path, kMaxDataFileBytes), "'" + path.string() + "'");
}

void writeImageAtomic(const std::filesystem::path& path, const cv::Mat& image) {
  const std::string p = path.string();
  require(!image.empty(), "cannot write empty image to '{}'", p);
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  const int d = image.depth(), ch = image.channels();
  const char* depth_names[] = {"uint8", "int8", "uint16", "int16", "int32", "float32", "float64", "float16"};
  auto refuse = [&](const char* expected) {
    fail("cannot write a {} image with {} channel(s) to '{}': {} takes {}", depth_names[d], ch, p, ext, expected);
  };
  if (ext == ".png") {
    if ((d != CV_8U && d != CV_16U) || (ch != 1 && ch != 3 && ch != 4)) refuse("uint8 or uint16 with 1, 3 or 4 channels");
  } else if (ext == ".jpg" || ext == ".jpeg") {
    if (d != CV_8U || (ch != 1 && ch != 3)) refuse("uint8 with 1 or 3 channels");
  } else if (ext == ".tif" || ext == ".tiff") {
    if ((d != CV_8U && d != CV_16U && d != CV_32F && d != CV_64F) || (ch != 1 && ch != 3 && ch != 4))
      refuse("uint8, uint16, float32 or float64 with 1, 3 or 4 channels");
  } else {
    fail("cannot write image '{}': extension '{}': expected .png, .jpg, .jpeg, .tif or .tiff", p, ext);
  }
  std::vector<uchar> buffer;
  bool ok = false;
  try {
    ok = cv::imencode(ext, image, buffer);
  } catch (const cv::Exception& e) {
    fail("cannot encode image for '{}': {}", p, e.what());
  }
  require(ok, "cannot encode image for '{}' ({} with {} channels)", p, depth_names[d], ch);
  writeFileAtomic(path, std::string(buffer.begin(), buffer.end()));
}

}  // namespace tango
