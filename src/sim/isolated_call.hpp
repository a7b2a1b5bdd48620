#pragma once
// Internal to sim: runs a third-party parser that may hang, abort or allocate without
// end on corrupt input (Debian's assimp 5.2 loops forever on a bad Collada index list,
// grows by ~100 MB/s on some damaged Collada files and aborts on some truncated PLY
// files) in a forked child process, so such a file becomes a tango::Error instead of a
// hung, killed or swapping caller.
#include <cstddef>
#include <functional>
#include <string>

namespace tango::sim::detail {

struct IsolationLimits {
  double timeout_s = 60.0;          // the child is killed after this long
  std::size_t memory_bytes = 0;     // address space the child may add to what it inherits; 0 = no limit
};

// Runs `work` in a child process and returns the bytes it returned. A tango::Error (or
// other std::exception) thrown by `work` is rethrown here as tango::Error with its
// message. tango::Error "<what>: ..." if the child dies (signal, abort), runs out of its
// memory limit, or runs longer than the timeout (it is killed). `work` must not touch
// state it expects to see changed in the parent: only its return value comes back.
std::string runIsolated(const std::function<std::string()>& work, const IsolationLimits& limits,
                        const std::string& what);

}  // namespace tango::sim::detail
