#pragma once
// Shared by the libFuzzer harnesses: a scratch folder per fuzzing process and the input
// split into named parts. Each harness feeds one parser of outside data; tango::Error is
// the expected answer to garbage, anything else (a crash, a sanitizer report, another
// exception type, a hang, a leak) is a finding.
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

namespace tango::fuzz {

// <tmp>/tango_fuzz-<pid>, created on first use and removed at exit.
inline const std::filesystem::path& scratchDir() {
  struct Owned {
    std::filesystem::path path;
    Owned() {
      path = std::filesystem::temp_directory_path() / ("tango_fuzz-" + std::to_string(::getpid()));
      std::filesystem::remove_all(path);
      std::filesystem::create_directories(path);
    }
    ~Owned() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  };
  static Owned dir;
  return dir.path;
}

inline void writeFile(const std::filesystem::path& path, std::string_view bytes) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// Several files in one input, separated by kPartSeparator (fuzz_seeds writes seeds so).
inline constexpr std::string_view kPartSeparator = "\n#part#\n";
inline std::vector<std::string> splitParts(const std::uint8_t* data, std::size_t size) {
  const std::string_view all(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t at = all.find(kPartSeparator, start);
    parts.emplace_back(all.substr(start, at == std::string_view::npos ? std::string_view::npos : at - start));
    if (at == std::string_view::npos) break;
    start = at + kPartSeparator.size();
  }
  return parts;
}

}  // namespace tango::fuzz
