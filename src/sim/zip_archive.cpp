#include "sim/zip_archive.hpp"

#include <zip.h>

#include "core/error.hpp"

namespace tango::sim {

struct ZipArchive::Handle {
  zip_t* zip = nullptr;
  ~Handle() {
    if (zip) zip_discard(zip);  // read-only: nothing to write back
  }
};

ZipArchive::ZipArchive(const std::filesystem::path& file) : path_(file), handle_(std::make_unique<Handle>()) {
  require(std::filesystem::is_regular_file(file), "zip archive '{}' does not exist", file.string());
  int code = 0;
  handle_->zip = zip_open(file.c_str(), ZIP_RDONLY | ZIP_CHECKCONS, &code);
  if (!handle_->zip) {
    zip_error_t error;
    zip_error_init_with_code(&error, code);
    const std::string message = zip_error_strerror(&error);
    zip_error_fini(&error);
    fail("'{}' is not a readable zip archive: {}", file.string(), message);
  }
  const zip_int64_t n = zip_get_num_entries(handle_->zip, 0);
  for (zip_int64_t i = 0; i < n; ++i) {
    const char* name = zip_get_name(handle_->zip, static_cast<zip_uint64_t>(i), ZIP_FL_ENC_GUESS);
    require(name != nullptr, "zip archive '{}': member {} has no name", file.string(), i);
    names_.emplace_back(name);
  }
}

ZipArchive::~ZipArchive() = default;
ZipArchive::ZipArchive(ZipArchive&&) noexcept = default;

std::string ZipArchive::read(const std::string& name) const {
  zip_stat_t st;
  zip_stat_init(&st);
  require(zip_stat(handle_->zip, name.c_str(), 0, &st) == 0 && (st.valid & ZIP_STAT_SIZE),
          "zip archive '{}' has no member '{}'", path_.string(), name);
  require(st.size <= kMaxMemberBytes, "zip archive '{}': member '{}' is {} bytes: expected at most {}",
          path_.string(), name, st.size, kMaxMemberBytes);
  zip_file_t* f = zip_fopen(handle_->zip, name.c_str(), 0);
  require(f != nullptr, "zip archive '{}': member '{}' cannot be opened: {}", path_.string(), name,
          zip_strerror(handle_->zip));
  std::string bytes(static_cast<std::size_t>(st.size), '\0');
  const zip_int64_t got = bytes.empty() ? 0 : zip_fread(f, bytes.data(), bytes.size());
  const std::string error = got < 0 ? zip_file_strerror(f) : "";
  zip_fclose(f);
  require(got == static_cast<zip_int64_t>(bytes.size()), "zip archive '{}': member '{}' cannot be read ({}): corrupt?",
          path_.string(), name, got < 0 ? error : fmt::format("{} of {} bytes", got, bytes.size()));
  return bytes;
}

}  // namespace tango::sim
