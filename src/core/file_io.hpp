#pragma once
// The one way tango reads a file it did not just write: bounded, and only from regular
// files, so a path to /dev/zero, a FIFO, a folder or a runaway file is a tango::Error
// instead of a hang or an allocation that takes the machine down.
#include <cstddef>
#include <filesystem>
#include <string>

namespace tango {

inline constexpr std::size_t kMaxTextFileBytes = std::size_t{64} << 20;  // JSON, YAML, text tables: 64 MiB
inline constexpr std::size_t kMaxDataFileBytes = std::size_t{1} << 30;   // arrays and images: 1 GiB

// The bytes of the regular file at `path` (symlinks followed). tango::Error naming the path
// if it is missing, not a regular file (folder, device, FIFO, socket), a symlink loop,
// larger than `max_bytes` (also when it grows while being read) or unreadable.
std::string readFile(const std::filesystem::path& path, std::size_t max_bytes);

// readFile with the text bound (kMaxTextFileBytes).
std::string readTextFile(const std::string& path);

}  // namespace tango
