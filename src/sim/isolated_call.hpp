#pragma once
// Internal to sim: runs a third-party parser that may hang or abort on corrupt input
// (Debian's assimp 5.2 loops forever on a bad Collada index list and aborts on some
// truncated PLY files) in a forked child process, so such a file becomes a tango::Error
// instead of a hung or killed caller.
#include <functional>
#include <string>

namespace tango::sim::detail {

// Runs `work` in a child process and returns the bytes it returned. A tango::Error (or
// other std::exception) thrown by `work` is rethrown here as tango::Error with its
// message. tango::Error "<what>: ..." if the child dies (signal, abort) or runs longer
// than `timeout_s` (it is killed). `work` must not touch state it expects to see
// changed in the parent: only its return value comes back.
std::string runIsolated(const std::function<std::string()>& work, double timeout_s, const std::string& what);

}  // namespace tango::sim::detail
