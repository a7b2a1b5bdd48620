#pragma once
// FNV-1a, 64 bit: a fast hash that is the same on every platform, for file checksums and
// scene fingerprints that are written to disk and compared later.
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace tango {

class Fnv1a64 {
 public:
  Fnv1a64& add(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h_ = (h_ ^ p[i]) * 1099511628211ull;
    return *this;
  }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 14695981039346656037ull;  // the FNV offset basis
};

inline std::uint64_t fnv1a64(std::string_view bytes) { return Fnv1a64().add(bytes.data(), bytes.size()).value(); }

}  // namespace tango
