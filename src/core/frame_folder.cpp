#include "core/frame_folder.hpp"

#include <algorithm>
#include <cctype>
#include <numeric>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <string>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/image_type.hpp"

namespace fs = std::filesystem;

namespace tango {
namespace {

bool isDigit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// A name split as prefix + number + suffix around its last run of digits.
struct Numbered {
  std::string prefix, suffix;
  unsigned long long number = 0;
  std::size_t digits = 0;
};

std::optional<Numbered> numbered(const std::string& name) {
  std::size_t end = name.size();
  while (end > 0 && !isDigit(name[end - 1])) --end;
  if (end == 0) return std::nullopt;
  std::size_t begin = end;
  while (begin > 0 && isDigit(name[begin - 1])) --begin;
  if (end - begin > 18) return std::nullopt;  // not a frame counter (and would overflow)
  return Numbered{name.substr(0, begin), name.substr(end), std::stoull(name.substr(begin, end - begin)), end - begin};
}

// tango::Error naming the first missing frame when all names share one numbering scheme
// whose steps are all multiples of the smallest step.
void checkNoGap(const std::vector<fs::path>& files, const fs::path& dir) {
  if (files.size() < 3) return;
  std::vector<Numbered> n;
  for (const auto& f : files) {
    const auto parsed = numbered(f.filename().string());
    if (!parsed || (!n.empty() && (parsed->prefix != n[0].prefix || parsed->suffix != n[0].suffix))) return;
    n.push_back(*parsed);
  }
  unsigned long long step = 0;
  for (std::size_t i = 1; i < n.size(); ++i) {
    if (n[i].number == n[i - 1].number) return;  // "a1" and "a01": not one counter
    const unsigned long long d = n[i].number - n[i - 1].number;
    step = step == 0 ? d : std::min(step, d);
  }
  for (std::size_t i = 1; i < n.size(); ++i)
    if ((n[i].number - n[i - 1].number) % step != 0) return;  // irregular (timestamps): no numbering to check
  for (std::size_t i = 1; i < n.size(); ++i)
    if (n[i].number - n[i - 1].number != step) {
      const unsigned long long missing = n[i - 1].number + step;
      std::string digits = std::to_string(missing);
      if (digits.size() < n[i - 1].digits) digits.insert(0, n[i - 1].digits - digits.size(), '0');
      fail("frames '{}': {}{}{} is missing (between {} and {}); a frame folder must not have gaps", dir.string(),
           n[0].prefix, digits, n[0].suffix, files[i - 1].filename().string(), files[i].filename().string());
    }
}

}  // namespace

bool naturalLess(std::string_view a, std::string_view b) {
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (isDigit(a[i]) && isDigit(b[j])) {
      std::size_t ie = i, je = j;
      while (ie < a.size() && isDigit(a[ie])) ++ie;
      while (je < b.size() && isDigit(b[je])) ++je;
      std::size_t iz = i, jz = j;  // skip leading zeros, then the longer number is larger
      while (iz + 1 < ie && a[iz] == '0') ++iz;
      while (jz + 1 < je && b[jz] == '0') ++jz;
      const std::string_view na = a.substr(iz, ie - iz), nb = b.substr(jz, je - jz);
      if (na.size() != nb.size()) return na.size() < nb.size();
      if (na != nb) return na < nb;
      if (ie - i != je - j) return ie - i > je - j;  // more leading zeros first
      i = ie, j = je;
      continue;
    }
    if (a[i] != b[j]) return a[i] < b[j];
    ++i, ++j;
  }
  return a.size() - i < b.size() - j;
}

std::vector<fs::path> listFrameFiles(const fs::path& dir) {
  require(fs::is_directory(dir), "frames '{}': no such folder", dir.string());
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    const std::string ext = lower(entry.path().extension().string());
    if (ext == ".png" || ext == ".jpg" || ext == ".jpeg") files.push_back(entry.path());
  }
  require(!files.empty(), "frames '{}': no .png or .jpg image in the folder", dir.string());
  std::sort(files.begin(), files.end(),
            [](const fs::path& x, const fs::path& y) { return naturalLess(x.filename().string(), y.filename().string()); });
  checkNoGap(files, dir);
  return files;
}

fs::path depthFileFor(const fs::path& depth_dir, const fs::path& frame) {
  const std::string stem = frame.stem().string();
  for (const char* ext : {".npy", ".png", ".tif", ".tiff"}) {
    const fs::path p = depth_dir / (stem + ext);
    if (fs::is_regular_file(p)) return p;
  }
  fail("frame '{}': no depth file '{}/{}.{{npy,png,tif,tiff}}'", frame.filename().string(), depth_dir.string(), stem);
}

cv::Mat readRgbFile(const fs::path& path) {
  const cv::Mat image = readImage(path);
  require(image.depth() == CV_8U && (image.channels() == 1 || image.channels() == 3 || image.channels() == 4),
          "'{}' is {}: expected an 8-bit grey, RGB or RGBA image", path.string(), describeImage(image));
  cv::Mat rgb;
  const int code = image.channels() == 4   ? cv::COLOR_BGRA2RGB
                   : image.channels() == 3 ? cv::COLOR_BGR2RGB
                                           : cv::COLOR_GRAY2RGB;
  cv::cvtColor(image, rgb, code);
  return rgb;
}

}  // namespace tango
