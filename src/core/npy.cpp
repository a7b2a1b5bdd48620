#include "core/npy.hpp"

#include <cstring>
#include <optional>
#include <vector>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/file_io.hpp"

namespace tango {
namespace {

constexpr std::size_t kMaxHeaderBytes = 65536;  // numpy itself refuses headers over 10000 bytes
constexpr long long kMaxDimension = (1 << 20) - 1;

// The header is a Python dict literal, e.g. {'descr': '<f4', 'fortran_order': False,
// 'shape': (240, 320), }. A hand-written scanner: linear in the header, no recursion, no
// regex (std::regex recurses per character and overflows the stack on long runs).
class HeaderParser {
 public:
  HeaderParser(const std::string& text, const std::string& path) : s_(text), path_(path) {}

  NpyHeader parse() {
    NpyHeader h;
    bool have_descr = false, have_order = false, have_shape = false;
    expect('{');
    while (!peekIs('}')) {
      const std::string key = quoted();
      expect(':');
      if (key == "descr") {
        require(!peekIs('['), "'{}': npy arrays of structured dtypes are not supported", path_);
        h.descr = quoted();
        have_descr = true;
      } else if (key == "fortran_order") {
        h.fortran_order = boolean();
        have_order = true;
      } else if (key == "shape") {
        h.shape = tuple();
        have_shape = true;
      } else {
        fail("'{}': npy header has an unknown key '{}' (expected descr, fortran_order, shape)", path_, key.substr(0, 40));
      }
      if (!peekIs(',')) break;
      expect(',');
    }
    expect('}');
    skipSpace();
    require(at_ == s_.size(), "'{}': npy header has text after its dict", path_);
    require(have_descr, "'{}': npy header lacks descr", path_);
    require(have_order, "'{}': npy header lacks fortran_order", path_);
    require(have_shape, "'{}': npy header lacks shape", path_);
    return h;
  }

 private:
  void skipSpace() {
    while (at_ < s_.size() && (s_[at_] == ' ' || s_[at_] == '\t' || s_[at_] == '\n' || s_[at_] == '\r')) ++at_;
  }
  bool peekIs(char c) {
    skipSpace();
    return at_ < s_.size() && s_[at_] == c;
  }
  [[noreturn]] void bad(const char* expected) {
    fail("'{}': malformed npy header at byte {}: expected {}", path_, at_, expected);
  }
  void expect(char c) {
    if (!peekIs(c)) fail("'{}': malformed npy header at byte {}: expected '{}'", path_, at_, c);
    ++at_;
  }
  std::string quoted() {
    skipSpace();
    if (at_ >= s_.size() || (s_[at_] != '\'' && s_[at_] != '"')) bad("a quoted string");
    const char q = s_[at_++];
    const std::size_t end = s_.find(q, at_);
    if (end == std::string::npos) bad("a closing quote");
    std::string out = s_.substr(at_, end - at_);
    at_ = end + 1;
    return out;
  }
  bool boolean() {
    skipSpace();
    for (const auto& [word, value] : {std::pair{"True", true}, std::pair{"False", false}})
      if (s_.compare(at_, std::strlen(word), word) == 0) {
        at_ += std::strlen(word);
        return value;
      }
    bad("True or False");
  }
  // (d0, d1, ...) with an optional trailing comma; each d a non-negative decimal.
  std::vector<long long> tuple() {
    expect('(');
    std::vector<long long> dims;
    while (!peekIs(')')) {
      if (at_ < s_.size() && s_[at_] == '-') fail("'{}': npy shape has a negative dimension", path_);
      long long d = 0;
      std::size_t digits = 0;
      while (at_ < s_.size() && s_[at_] >= '0' && s_[at_] <= '9') {
        d = std::min(d * 10 + (s_[at_++] - '0'), kMaxDimension + 1);  // saturates: no overflow
        ++digits;
      }
      if (digits == 0) bad("a dimension");
      // A trailing 'L' is how Python 2 numpy wrote longs.
      if (at_ < s_.size() && s_[at_] == 'L') ++at_;
      dims.push_back(d);
      require(dims.size() <= 8, "'{}': npy shape has more than 8 dimensions", path_);
      if (!peekIs(',')) break;
      expect(',');
    }
    expect(')');
    return dims;
  }

  const std::string& s_;
  const std::string& path_;
  std::size_t at_ = 0;
};

int cvDepthOf(const std::string& descr, const std::string& path) {
  // '|b1', '<f4', ... ; '=' is native (little-endian on every platform we build for).
  require(descr.size() == 3, "'{}': npy dtype '{}' is not supported (expected bool, u1, i1, u2, i2, i4, f4 or f8)",
          path, descr);
  const char order = descr[0];
  const std::string t = descr.substr(1);
  const bool one_byte = t == "b1" || t == "u1" || t == "i1";
  require(order == '<' || order == '=' || (one_byte && (order == '|' || order == '>')),
          "'{}': npy dtype '{}': expected little-endian ('<'); big-endian arrays are not supported", path, descr);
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
    for (int i = 0; i < 4; ++i) header_len |= static_cast<std::size_t>(static_cast<unsigned char>(bytes[8 + i])) << (8 * i);
    offset = 12;
  }
  require(header_len <= kMaxHeaderBytes, "'{}': npy header of {} bytes: expected at most {}", p, header_len,
          kMaxHeaderBytes);
  require(header_len <= bytes.size() - offset, "'{}': truncated npy header", p);
  NpyHeader h = HeaderParser(bytes.substr(offset, header_len), p).parse();
  h.data_offset = offset + header_len;
  return h;
}

cv::Mat readNpy(const std::filesystem::path& path) {
  return decodeNpy(readFile(path, kMaxDataFileBytes), path.string());
}

cv::Mat decodeNpy(const std::string& bytes, const std::string& p) {
  const NpyHeader h = parseNpyHeader(bytes, p);
  require(!h.fortran_order, "'{}': Fortran-ordered npy arrays are not supported; save with np.ascontiguousarray", p);
  require(h.shape.size() == 2 || h.shape.size() == 3, "'{}': npy shape has {} dimensions: expected (H, W) or (H, W, C)",
          p, h.shape.size());
  for (long long d : h.shape) require(d > 0 && d <= kMaxDimension, "'{}': npy dimension {} out of range 1..{}", p, d, kMaxDimension);
  const int channels = h.shape.size() == 3 ? static_cast<int>(h.shape[2]) : 1;
  require(channels >= 1 && channels <= 4, "'{}': npy array has {} channels: expected 1 to 4", p, channels);
  const int depth = cvDepthOf(h.descr, p);
  // Sizes are checked against the file before anything is allocated.
  const std::uint64_t data_bytes = static_cast<std::uint64_t>(h.shape[0]) * static_cast<std::uint64_t>(h.shape[1]) *
                                   static_cast<std::uint64_t>(channels) * CV_ELEM_SIZE1(depth);
  const std::size_t data_offset = h.data_offset;
  require(bytes.size() - data_offset == data_bytes, "'{}': npy data has {} bytes, its header says {}{}", p,
          bytes.size() - data_offset, data_bytes, bytes.size() - data_offset < data_bytes ? " (truncated)" : "");
  cv::Mat out(static_cast<int>(h.shape[0]), static_cast<int>(h.shape[1]), CV_MAKETYPE(depth, channels));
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
