#include "core/output_dir.hpp"

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/file_io.hpp"

namespace fs = std::filesystem;

namespace tango {
namespace {

constexpr std::size_t kMaxMarkerBytes = 4096;

std::string markerKind(const fs::path& dir) {
  const std::string text = readFile(dir / kOutputMarker, kMaxMarkerBytes);
  return text.substr(0, text.find('\n'));
}

}  // namespace

bool isOutputDir(const fs::path& dir, const std::string& kind) {
  std::error_code ec;
  if (!fs::is_regular_file(dir / kOutputMarker, ec)) return false;
  try {
    return markerKind(dir) == kind;
  } catch (const Error&) {
    return false;
  }
}

void requireReplaceable(const fs::path& dir, const std::string& kind) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(dir, ec);
  if (ec || st.type() == fs::file_type::not_found) {
    require(ec.value() == 0 || ec == std::errc::no_such_file_or_directory, "cannot use '{}' as output: {}",
            dir.string(), ec.message());
    return;
  }
  // A symlink is followed only to a folder; anything else there is the user's.
  const fs::file_status target = fs::status(dir, ec);
  require(!ec && fs::is_directory(target), "'{}' exists and is not a folder: expected a new or empty folder, or a {} "
          "folder tango wrote", dir.string(), kind);
  if (fs::is_empty(dir, ec) && !ec) return;
  if (isOutputDir(dir, kind)) return;
  if (fs::is_regular_file(dir / kOutputMarker, ec))
    fail("'{}' is a '{}' folder of tango: expected a new or empty folder, or a {} folder", dir.string(),
         markerKind(dir).substr(0, 40), kind);
  fail("'{}' is a non-empty folder tango did not write (no {} file): expected a new or empty folder, or a {} "
       "folder tango wrote; choose another output or empty it", dir.string(), kOutputMarker, kind);
}

void writeOutputMarker(const fs::path& dir, const std::string& kind) {
  writeFileAtomic(dir / kOutputMarker, kind + "\n");
}

void claimOutputDir(const fs::path& dir, const std::string& kind) {
  requireReplaceable(dir, kind);
  std::error_code ec;
  fs::create_directories(dir, ec);
  require(!ec, "cannot create folder '{}': {}", dir.string(), ec.message());
  if (!isOutputDir(dir, kind)) writeOutputMarker(dir, kind);
}

void requirePlainName(const std::string& name, const std::string& what) {
  require(!name.empty() && name != "." && name != ".." && name.find('/') == std::string::npos &&
              name.find('\0') == std::string::npos,
          "{} '{}': expected a plain name (no '/', not '.' or '..')", what, name.substr(0, 200));
}

fs::path pathInside(const fs::path& dir, const fs::path& relative) {
  require(relative.is_relative() && !relative.empty(), "output path '{}': expected a relative path inside '{}'",
          relative.string(), dir.string());
  for (const fs::path& part : relative) requirePlainName(part.string(), "output path component");
  return dir / relative;
}

}  // namespace tango
