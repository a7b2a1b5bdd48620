#pragma once
// Reading members of a zip archive (libzip, hidden in the .cpp). Read-only; every
// member read is bounded in size, so a crafted archive cannot exhaust memory.
#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace tango::sim {

class ZipArchive {
 public:
  static constexpr std::size_t kMaxMemberBytes = std::size_t{64} << 20;  // largest member read

  // tango::Error naming the file if it is missing or not a readable zip archive.
  explicit ZipArchive(const std::filesystem::path& file);
  ~ZipArchive();
  ZipArchive(ZipArchive&&) noexcept;

  // Member names as stored ("dir/", "dir/file"), in archive order.
  const std::vector<std::string>& names() const { return names_; }
  // The member's uncompressed bytes. tango::Error naming archive and member if it is
  // absent, larger than kMaxMemberBytes, or fails to decompress (corrupt, bad CRC).
  std::string read(const std::string& name) const;
  const std::filesystem::path& path() const { return path_; }

 private:
  struct Handle;
  std::filesystem::path path_;
  std::unique_ptr<Handle> handle_;
  std::vector<std::string> names_;
};

}  // namespace tango::sim
