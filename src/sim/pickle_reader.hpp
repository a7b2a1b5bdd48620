#pragma once
// A restricted reader of Python pickles (protocols 2 and 3) for the data files of the
// reference implementation (numpy object arrays of habitat-sim AgentState). It builds an
// inert tree of values and never imports or calls anything: a class reference (GLOBAL)
// is a name, and REDUCE / NEWOBJ / BUILD record "callable(args)" and its state as data
// for the caller to interpret.
//
// Accepted opcodes (those the reference files use): PROTO, STOP, MARK, NONE, NEWTRUE,
// NEWFALSE, BININT1, BININT, BINFLOAT, SHORT_BINBYTES, BINUNICODE, EMPTY_TUPLE, TUPLE1,
// TUPLE3, TUPLE, EMPTY_LIST, APPENDS, EMPTY_DICT, SETITEMS, GLOBAL, REDUCE, NEWOBJ,
// BUILD, BINPUT, LONG_BINPUT, BINGET, LONG_BINGET. Any other opcode, a GLOBAL outside
// the caller's list, a stack underflow, a missing mark or memo entry, a truncated
// argument or data after STOP is a tango::Error naming `origin` and the byte offset.
// Input is limited to kMaxPickleBytes; every opcode makes at most one value, so memory
// stays proportional to the input. Values live in the PickleDocument (references between
// them may form cycles, as pickles allow).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace tango::sim {

inline constexpr std::size_t kMaxPickleBytes = std::size_t{64} << 20;

struct PickleValue;
using PickleRef = const PickleValue*;  // owned by a PickleDocument

struct PickleValue {
  enum class Kind { kNone, kBool, kInt, kFloat, kString, kBytes, kTuple, kList, kDict, kGlobal, kObject };
  Kind kind = Kind::kNone;
  bool boolean = false;
  std::int64_t integer = 0;
  double real = 0.0;
  std::string text;                // kString (UTF-8), kBytes, kGlobal ("module name")
  std::vector<PickleRef> items;    // kTuple, kList; kDict: key, value, key, value, ...
  PickleRef callable, args, state; // kObject: callable(*args) (REDUCE) or cls.__new__(cls, *args)
                                   // (NEWOBJ); state: what BUILD gave it (null if none)

  // The dict value under a string key, or null.
  PickleRef get(const std::string& key) const;
  // "None", "int", "tuple", ..., "object numpy dtype": for messages.
  std::string describe() const;
};

struct PickleDocument {
  std::vector<std::unique_ptr<PickleValue>> values;  // every value made
  PickleRef root = nullptr;                          // what STOP returned
};

// Parses a whole pickle; `allowed_globals` lists "module name" pairs GLOBAL may name.
PickleDocument readPickle(const std::string& bytes, const std::vector<std::string>& allowed_globals,
                          const std::string& origin);

}  // namespace tango::sim
