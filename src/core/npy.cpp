#include "core/npy.hpp"

#include <cstring>
#include <regex>

#include "core/atomic_file.hpp"
#include "core/config.hpp"
#include "core/error.hpp"

namespace tango {
namespace {

int cvDepthOf(const std::string& descr, const std::string& path) {
  // '|b1', '<f4', ... ; '=' is native (little-endian on every platform we build for).
  require(descr.size() >= 3, "'{}': bad npy dtype '{}'", path, descr);
  const char order = descr[0];
  require(order == '<' || order == '|' || order == '=', "'{}': big-endian npy dtype '{}' is not supported", path,
          descr);
  const std::string t = descr.substr(1);
  if (t == "b1" || t == "u1") return CV_8U;
  if (t == "i1") return CV_8S;
  if (t == "u2") return CV_16U;
  if (t == "i2") return CV_16S;
  if (t == "i4") return CV_32S;
  if (t == "f4") return CV_32F;
  if (t == "f8") return CV_64F;
  fail("'{}': npy dtype '{}' is not supported (expected bool, u1, i1, u2, i2, i4, f4 or f8)", path, descr);
}

const char* descrOf(int depth) {
  switch (depth) {
    case CV_8U: return "|u1";
    case CV_8S: return "|i1";
    case CV_16U: return "<u2";
    case CV_16S: return "<i2";
    case CV_32S: return "<i4";
    case CV_32F: return "<f4";
    case CV_64F: return "<f8";
    default: fail("cannot write cv::Mat of depth {} as npy", depth);
  }
}

}  // namespace

NpyHeader parseNpyHeader(const std::string& bytes, const std::string& p) {
  require(bytes.size() >= 10 && std::memcmp(bytes.data(), "\x93NUMPY", 6) == 0, "'{}': not an npy file (bad magic)",
          p);
  const int major = static_cast<unsigned char>(bytes[6]);
  std::size_t header_len = 0, offset = 0;
  if (major == 1) {
    header_len = static_cast<unsigned char>(bytes[8]) | (static_cast<unsigned char>(bytes[9]) << 8);
    offset = 10;
  } else {
    require(major == 2 || major == 3, "'{}': npy format version {} not supported", p, major);
    require(bytes.size() >= 12, "'{}': truncated npy header", p);
    header_len = 0;
    for (int i = 0; i < 4; ++i) header_len |= static_cast<std::size_t>(static_cast<unsigned char>(bytes[8 + i])) << (8 * i);
    offset = 12;
  }
  require(header_len <= bytes.size() - offset, "'{}': truncated npy header", p);
  const std::string header = bytes.substr(offset, header_len);

  NpyHeader out;
  std::smatch m;
  require(std::regex_search(header, m, std::regex(R"('descr'\s*:\s*'([^']+)')")), "'{}': npy header lacks descr", p);
  out.descr = m[1];
  require(std::regex_search(header, m, std::regex(R"('fortran_order'\s*:\s*(True|False))")),
          "'{}': npy header lacks fortran_order", p);
  out.fortran_order = m[1] == "True";
  require(std::regex_search(header, m, std::regex(R"('shape'\s*:\s*\(([^)]*)\))")), "'{}': npy header lacks shape", p);
  const std::string dims = m[1];
  const std::regex number(R"(\d+)");
  for (std::sregex_iterator it(dims.begin(), dims.end(), number), end; it != end; ++it) {
    require(it->str().size() <= 12, "'{}': npy dimension {} out of range", p, it->str());
    out.shape.push_back(std::stoll(it->str()));
  }
  out.data_offset = offset + header_len;
  return out;
}

cv::Mat readNpy(const std::filesystem::path& path) { return decodeNpy(readTextFile(path.string()), path.string()); }

cv::Mat decodeNpy(const std::string& bytes, const std::string& p) {
  const NpyHeader header = parseNpyHeader(bytes, p);
  const std::string& descr = header.descr;
  require(!header.fortran_order, "'{}': Fortran-ordered npy arrays are not supported; save with np.ascontiguousarray",
          p);
  std::vector<int> shape;
  for (const long long d : header.shape) {
    require(d > 0 && d < (1 << 20), "'{}': npy dimension {} out of range", p, d);
    shape.push_back(static_cast<int>(d));
  }
  require(shape.size() == 2 || shape.size() == 3, "'{}': npy shape has {} dimensions: expected (H, W) or (H, W, C)", p,
          shape.size());
  const int channels = shape.size() == 3 ? shape[2] : 1;
  require(channels >= 1 && channels <= 4, "'{}': npy array has {} channels: expected 1 to 4", p, channels);
  const int depth = cvDepthOf(descr, p);
  cv::Mat out(shape[0], shape[1], CV_MAKETYPE(depth, channels));
  const std::size_t data_bytes = out.total() * out.elemSize();
  const std::size_t data_offset = header.data_offset;
  require(bytes.size() - data_offset >= data_bytes, "'{}': truncated npy data ({} bytes, expected {})", p,
          bytes.size() - data_offset, data_bytes);
  std::memcpy(out.data, bytes.data() + data_offset, data_bytes);
  return out;
}

void writeNpy(const std::filesystem::path& path, const cv::Mat& array) {
  require(!array.empty(), "cannot write empty array to '{}'", path.string());
  writeFileAtomic(path, encodeNpy(array));
}

std::string encodeNpy(const cv::Mat& array) {
  require(!array.empty(), "npy: cannot encode an empty array");
  const cv::Mat a = array.isContinuous() ? array : array.clone();
  std::string shape = a.channels() == 1 ? fmt::format("({}, {})", a.rows, a.cols)
                                        : fmt::format("({}, {}, {})", a.rows, a.cols, a.channels());
  std::string header =
      fmt::format("{{'descr': '{}', 'fortran_order': False, 'shape': {}, }}", descrOf(a.depth()), shape);
  // Pad so the data starts on a 64-byte boundary, header ends with '\n'.
  const std::size_t total = 10 + header.size() + 1;
  header.append((64 - total % 64) % 64, ' ');
  header.push_back('\n');
  std::string bytes = "\x93NUMPY";
  bytes.push_back('\x01');
  bytes.push_back('\x00');
  bytes.push_back(static_cast<char>(header.size() & 0xff));
  bytes.push_back(static_cast<char>((header.size() >> 8) & 0xff));
  bytes += header;
  bytes.append(reinterpret_cast<const char*>(a.data), a.total() * a.elemSize());
  return bytes;
}

}  // namespace tango
