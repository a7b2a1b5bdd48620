#pragma once
// Output folders tango owns, and paths inside them.
//
// Marker rule: every folder tango writes as a whole (a map, an episode, a dataset, an
// eval results folder, a recording) holds a file `.tango-output` whose first line names
// its kind ("topomap", "episode", ...). tango replaces or writes into an existing path
// only when it is an empty folder or a folder with the marker of the same kind, so a
// mistyped --out never deletes or mixes into a folder (or file) of the user's.
#include <filesystem>
#include <string>

namespace tango {

inline constexpr const char* kOutputMarker = ".tango-output";

// True if `dir` is a folder holding the marker of `kind`.
bool isOutputDir(const std::filesystem::path& dir, const std::string& kind);

// tango::Error unless `dir` is absent, an empty folder or a folder with the marker of
// `kind`; the message says what `dir` is (a file, a folder of another kind, a folder
// without marker) and what to do.
void requireReplaceable(const std::filesystem::path& dir, const std::string& kind);

// Writes the marker of `kind` into the folder `dir`.
void writeOutputMarker(const std::filesystem::path& dir, const std::string& kind);

// For folders written in place (eval results): requireReplaceable, then creates `dir`
// and its marker if it has none yet.
void claimOutputDir(const std::filesystem::path& dir, const std::string& kind);

// `dir / relative`, after checking that every component of `relative` is a plain name
// (not empty, ".", "..", nor containing '/' or NUL), so names from input files (episode
// ids, run names) cannot point outside `dir`. tango::Error naming `relative` otherwise.
std::filesystem::path pathInside(const std::filesystem::path& dir, const std::filesystem::path& relative);

// tango::Error unless `name` can be one component of pathInside: `what` names it in the
// message (e.g. "episode id").
void requirePlainName(const std::string& name, const std::string& what);

}  // namespace tango
