#pragma once
// Fixtures in the reference implementation's formats, written byte by byte as Python's
// pickle (protocol 3) and numpy write them: agent_states.npy object arrays of habitat-sim
// AgentState, and zip archives of episode folders (libzip). Also where the real archive is.
#include <zip.h>

#include <array>
#include <bit>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry.hpp"

namespace tango::test {

// Opcode emitters (the subset the reference files use).
struct PickleWriter {
  std::string out;
  void op(char c) { out.push_back(c); }
  void u8(int v) { out.push_back(static_cast<char>(v)); }
  void u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
  }
  void global(const std::string& module, const std::string& name) { out += "c" + module + "\n" + name + "\n"; }
  void unicode(const std::string& s) {
    op('X');
    u32(static_cast<std::uint32_t>(s.size()));
    out += s;
  }
  void bytes(const std::string& s) {
    op('C');
    u8(static_cast<int>(s.size()));
    out += s;
  }
  void real(double d) {
    op('G');
    const auto bits = std::bit_cast<std::uint64_t>(d);
    for (int i = 7; i >= 0; --i) out.push_back(static_cast<char>((bits >> (8 * i)) & 0xFF));
  }
  void int1(int v) { op('K'), u8(v); }
  void put(std::uint32_t memo) { op('r'), u32(memo); }
  void get(std::uint32_t memo) { op('j'), u32(memo); }
  // dtype(type, False, True) with BUILD state (3, order, None, None, None, -1, -1, flags).
  void dtype(const std::string& type, const std::string& order, int flags) {
    global("numpy", "dtype");
    unicode(type);
    op('\x89'), op('\x88'), op('\x87'), op('R');
    op('('), int1(3), unicode(order), op('N'), op('N'), op('N');
    op('J'), u32(0xFFFFFFFF), op('J'), u32(0xFFFFFFFF), int1(flags), op('t'), op('b');
  }
  // _reconstruct(ndarray, (0,), b'b') then BUILD (1, (n,), <dtype>, False, <data>); the
  // caller emits the dtype and the data between begin and end.
  void arrayBegin(int n) {
    global("numpy.core.multiarray", "_reconstruct");
    global("numpy", "ndarray");
    int1(0), op('\x85'), bytes("b"), op('\x87'), op('R');
    op('('), int1(1), int1(n), op('\x85');
  }
  void arrayEnd() { op('t'), op('b'); }
};

// An agent_states.npy: positions as float32, rotations (w, x, y, z). A state whose
// position equals the previous one shares its array object (a memo GET), as in the files.
inline std::string agentStatesNpy(const std::vector<Vec3f>& positions, const std::vector<std::array<double, 4>>& rotations) {
  PickleWriter p;
  p.op('\x80'), p.u8(3);
  p.arrayBegin(static_cast<int>(positions.size()));
  p.dtype("O8", "|", 63);
  p.op('\x89'), p.op(']'), p.op('(');
  std::uint32_t memo = 0;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    p.global("habitat_sim.agent.agent", "AgentState");
    p.op(')'), p.op('\x81'), p.op('}'), p.op('(');
    p.unicode("position");
    if (i > 0 && positions[i] == positions[i - 1]) {
      p.get(memo);
    } else {
      p.arrayBegin(3);
      p.dtype("f4", "<", 0);
      p.op('\x89');
      std::string data(12, '\0');
      std::memcpy(data.data(), positions[i].data(), 12);
      p.bytes(data);
      p.arrayEnd();
      p.put(++memo);
    }
    p.unicode("rotation");
    p.global("quaternion", "quaternion");
    p.op('(');
    for (double c : rotations[i]) p.real(c);
    p.op('t'), p.op('R');
    p.unicode("sensor_states"), p.op('}'), p.op('u'), p.op('b');
  }
  p.op('e'), p.arrayEnd(), p.op('.');
  std::string header = "{'descr': '|O', 'fortran_order': False, 'shape': (" + std::to_string(positions.size()) + ",), }";
  while ((10 + header.size() + 1) % 64) header.push_back(' ');
  header.push_back('\n');
  std::string npy = "\x93NUMPY\x01";
  npy.push_back('\0');
  npy.push_back(static_cast<char>(header.size() & 0xFF));
  npy.push_back(static_cast<char>(header.size() >> 8));
  return npy + header + p.out;
}

// A zip archive of (name, bytes) members; names ending in '/' are folders.
inline void writeZip(const std::filesystem::path& path, const std::vector<std::pair<std::string, std::string>>& members) {
  int error = 0;
  zip_t* z = zip_open(path.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &error);
  if (!z) throw std::runtime_error("zip_open failed");
  std::vector<std::string> keep;  // libzip reads the buffers at zip_close
  keep.reserve(members.size());
  for (const auto& [name, bytes] : members) {
    if (!name.empty() && name.back() == '/') {
      zip_dir_add(z, name.c_str(), ZIP_FL_ENC_UTF_8);
      continue;
    }
    keep.push_back(bytes);
    zip_source_t* src = zip_source_buffer(z, keep.back().data(), keep.back().size(), 0);
    zip_file_add(z, name.c_str(), src, ZIP_FL_ENC_UTF_8 | ZIP_FL_OVERWRITE);
  }
  zip_close(z);
}

// The reference archive (hm3d_iin_val.zip) if this machine has it: $TANGO_REFERENCE_EPISODES,
// else a shared/data/reference/ folder one or two levels above the source tree (a
// development machine's data checkout; the tests that need it skip without it).
inline std::optional<std::filesystem::path> referenceArchive() {
  if (const char* env = std::getenv("TANGO_REFERENCE_EPISODES"); env && *env) return std::filesystem::path(env);
  for (const char* up : {"..", "../.."}) {
    const auto p = std::filesystem::path(TANGO_SOURCE_DIR) / up / "shared/data/reference/hm3d_iin_val.zip";
    if (std::filesystem::is_regular_file(p)) return p.lexically_normal();
  }
  return std::nullopt;
}

}  // namespace tango::test
