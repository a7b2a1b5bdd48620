#include "sim/reference_episodes.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>

#include "core/error.hpp"
#include "core/npy.hpp"
#include "sim/pickle_reader.hpp"
#include "sim/zip_archive.hpp"

namespace tango::sim {
namespace {

using Kind = PickleValue::Kind;

constexpr const char* kReconstruct = "numpy.core.multiarray _reconstruct";
constexpr const char* kNdarray = "numpy ndarray";
constexpr const char* kDtype = "numpy dtype";
constexpr const char* kAgentState = "habitat_sim.agent.agent AgentState";
constexpr const char* kQuaternion = "quaternion quaternion";
constexpr std::size_t kMaxStates = 100000;  // teach steps per episode (the reference has at most 140)

bool allDigits(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
}

bool isObjectOf(PickleRef v, const char* global) {
  return v && v->kind == Kind::kObject && v->callable->text == global;
}

// The checks on a value's shape, one message format: "<origin>: <what> is <found>: expected <want>".
struct Expect {
  const std::string& origin;
  void that(bool ok, const std::string& what, PickleRef found, const char* want) const {
    require(ok, "{}: {} is {}: expected {}", origin, what, found ? found->describe() : "missing", want);
  }
};

// A numpy dtype object's (type string, byte order) from dtype(type, False, True) + BUILD state.
std::pair<std::string, std::string> dtypeOf(PickleRef d, const Expect& expect, const std::string& what) {
  expect.that(isObjectOf(d, kDtype) && d->args->items.size() == 3 && d->args->items[0]->kind == Kind::kString,
              what + " dtype", d, "numpy dtype('<type>', False, True)");
  const PickleRef state = d->state;
  expect.that(state && state->kind == Kind::kTuple && state->items.size() >= 2 && state->items[1]->kind == Kind::kString,
              what + " dtype state", state, "(version, byte order, ...)");
  return {d->args->items[0]->text, state->items[1]->text};
}

// The (shape, dtype, data) state of ndarray(...) made by _reconstruct + BUILD.
const std::vector<PickleRef>& arrayState(PickleRef a, const Expect& expect, const std::string& what) {
  expect.that(isObjectOf(a, kReconstruct) && !a->args->items.empty() && a->args->items[0]->kind == Kind::kGlobal &&
                  a->args->items[0]->text == kNdarray,
              what, a, "a numpy array (_reconstruct of ndarray)");
  const PickleRef state = a->state;
  expect.that(state && state->kind == Kind::kTuple && state->items.size() == 5, what + " state", state,
              "(version, shape, dtype, fortran, data)");
  expect.that(state->items[3]->kind == Kind::kBool && !state->items[3]->boolean, what + " order", state->items[3],
              "False (C order)");
  return state->items;
}

std::size_t oneDimension(PickleRef shape, const Expect& expect, const std::string& what) {
  expect.that(shape->kind == Kind::kTuple && shape->items.size() == 1 && shape->items[0]->kind == Kind::kInt &&
                  shape->items[0]->integer >= 0,
              what + " shape", shape, "(n,)");
  return static_cast<std::size_t>(shape->items[0]->integer);
}

Vec3f positionOf(PickleRef a, const Expect& expect, const std::string& what) {
  const auto& st = arrayState(a, expect, what);
  expect.that(oneDimension(st[1], expect, what) == 3, what + " shape", st[1], "(3,)");
  const auto [type, order] = dtypeOf(st[2], expect, what);
  expect.that(type == "f4" && (order == "<" || order == "|" || order == "="), what + " dtype " + order + type, st[2],
              "little-endian float32 (<f4)");
  expect.that(st[4]->kind == Kind::kBytes && st[4]->text.size() == 12, what + " data", st[4], "12 bytes");
  float xyz[3];
  std::memcpy(xyz, st[4]->text.data(), 12);  // little-endian hosts only (as every build target)
  return {xyz[0], xyz[1], xyz[2]};
}

std::array<double, 4> rotationOf(PickleRef q, const Expect& expect, const std::string& what) {
  expect.that(isObjectOf(q, kQuaternion) && q->args->items.size() == 4 && !q->state, what, q,
              "quaternion(w, x, y, z)");
  std::array<double, 4> wxyz{};
  for (int k = 0; k < 4; ++k) {
    const PickleRef c = q->args->items[k];
    expect.that(c->kind == Kind::kFloat || c->kind == Kind::kInt, what + " component", c, "a number");
    wxyz[k] = c->kind == Kind::kFloat ? c->real : static_cast<double>(c->integer);
  }
  return wxyz;
}

}  // namespace

ReferenceEpisode parseReferenceFolderName(const std::string& folder) {
  std::vector<std::string> parts(1);
  for (char c : folder) {
    if (c == '_')
      parts.emplace_back();
    else
      parts.back().push_back(c);
  }
  // "<scene>", "<7 digits>", category words..., "<id>", "" (the trailing '_').
  const bool ok = parts.size() >= 5 && parts.back().empty() && !parts[0].empty() && parts[1].size() == 7 &&
                  allDigits(parts[1]) && allDigits(parts[parts.size() - 2]) && parts[parts.size() - 2].size() <= 9;
  require(ok, "reference episode folder '{}': expected <scene>_<7-digit episode>_<category>_<instance id>_", folder);
  ReferenceEpisode e;
  e.name = folder.substr(0, folder.size() - 1);
  e.scene = parts[0];
  e.index = std::stoi(parts[1]);
  for (std::size_t k = 2; k + 2 < parts.size(); ++k) e.category += (k > 2 ? "_" : "") + parts[k];
  require(!e.category.empty(), "reference episode folder '{}' has an empty goal category", folder);
  e.goal_instance_id = static_cast<std::uint32_t>(std::stoul(parts[parts.size() - 2]));
  require(e.goal_instance_id >= 1, "reference episode folder '{}': goal instance id 0: expected >= 1", folder);
  return e;
}

double yawOfQuaternion(const std::array<double, 4>& q) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  const double norm = std::sqrt(w * w + x * x + y * y + z * z);
  require(std::isfinite(norm) && std::abs(norm - 1.0) <= 1e-3,
          "agent rotation ({}, {}, {}, {}) (w, x, y, z) has norm {}: expected a unit quaternion", w, x, y, z, norm);
  // R(q) applied to (0, 0, -1): minus the third column of the rotation matrix.
  const double fx = -2.0 * (x * z + w * y), fy = -2.0 * (y * z - w * x), fz = -(1.0 - 2.0 * (x * x + y * y));
  require(std::hypot(fx, fz) >= 0.5 * norm * norm,
          "agent rotation ({}, {}, {}, {}) (w, x, y, z) looks {} degrees up or down: expected a heading", w, x, y, z,
          std::asin(std::clamp(fy / (norm * norm), -1.0, 1.0)) * 180.0 / 3.14159265358979);
  if (std::abs(x) < 1e-12 && std::abs(z) < 1e-12) return wrapAngle(2.0 * std::atan2(y, w));  // exact for pure yaw
  return std::atan2(-fx, -fz);
}

void readAgentStates(const std::string& bytes, const std::string& origin, ReferenceEpisode& out) {
  const NpyHeader header = parseNpyHeader(bytes, origin);
  require(header.descr == "|O" && !header.fortran_order && header.shape.size() == 1,
          "{}: npy array of dtype '{}' with {} dimensions: expected a 1-D object array ('|O')", origin, header.descr,
          header.shape.size());
  const auto count = static_cast<std::size_t>(header.shape[0]);
  require(count >= 1 && count <= kMaxStates, "{}: {} agent states: expected 1 to {}", origin, count, kMaxStates);
  const PickleDocument doc =
      readPickle(bytes.substr(header.data_offset), {kReconstruct, kNdarray, kDtype, kAgentState, kQuaternion}, origin);
  const Expect expect{origin};
  const auto& st = arrayState(doc.root, expect, "the array");
  expect.that(oneDimension(st[1], expect, "the array") == count, "the array shape", st[1], "the npy header's shape");
  expect.that(dtypeOf(st[2], expect, "the array").first == "O8", "the array dtype", st[2], "object (O8)");
  const PickleRef list = st[4];
  expect.that(list->kind == Kind::kList && list->items.size() == count, "the array data", list,
              "a list of the npy header's length");
  out.positions.clear();
  out.rotations.clear();
  out.poses.clear();
  for (std::size_t i = 0; i < count; ++i) {
    const std::string what = fmt::format("agent state {}", i);
    const PickleRef s = list->items[i];
    expect.that(isObjectOf(s, kAgentState) && s->state && s->state->kind == Kind::kDict, what, s,
                "a habitat_sim AgentState with a state dict");
    out.positions.push_back(positionOf(s->state->get("position"), expect, what + " position"));
    out.rotations.push_back(rotationOf(s->state->get("rotation"), expect, what + " rotation"));
    try {
      out.poses.push_back({out.positions.back().cast<double>(), yawOfQuaternion(out.rotations.back())});
    } catch (const Error& e) {
      fail("{}: {}: {}", origin, what, e.what());
    }
  }
}

std::vector<ReferenceEpisode> readReferenceEpisodes(const std::filesystem::path& zip_file) {
  const ZipArchive zip(zip_file);
  std::map<std::string, ReferenceEpisode> by_name;  // by folder name
  for (const std::string& member : zip.names()) {
    const auto slash = member.rfind('/');
    if (slash == std::string::npos || member.substr(slash + 1) != "agent_states.npy") continue;
    const std::string dir = member.substr(0, slash);
    const std::string folder = dir.substr(dir.rfind('/') == std::string::npos ? 0 : dir.rfind('/') + 1);
    const std::string origin = fmt::format("'{}' member '{}'", zip_file.string(), member);
    ReferenceEpisode e;
    try {
      e = parseReferenceFolderName(folder);
    } catch (const Error& err) {
      fail("{}: {}", origin, err.what());
    }
    readAgentStates(zip.read(member), origin, e);
    // Keyed by folder name: the reference sorts folder names, trailing '_' included.
    require(by_name.emplace(folder, e).second, "{}: episode '{}' appears twice in the archive", origin, e.name);
  }
  require(!by_name.empty(), "'{}' holds no <scene>_<episode>_<category>_<id>_/agent_states.npy: expected the "
          "reference episode archive (hm3d_iin_val.zip)", zip_file.string());
  std::vector<ReferenceEpisode> out;
  for (auto& [folder, e] : by_name) out.push_back(std::move(e));
  return out;
}

}  // namespace tango::sim
