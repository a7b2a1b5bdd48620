#pragma once
// CPU-feature dispatch for hot loops. The default build stays baseline x86-64; where GCC
// function multi-versioning is available (x86-64 Linux), selected functions get an AVX2
// clone chosen at load time. No FMA in the clones: both versions round identically, so
// results do not depend on the CPU. Clang (the sanitizer build) gets the baseline code
// only: clang 14 cannot clone function templates.
#if defined(__x86_64__) && defined(__linux__) && defined(__GNUC__) && !defined(__clang__)
#define TANGO_SIMD_CLONES __attribute__((target_clones("avx2", "default")))
#define TANGO_HAVE_X86_DISPATCH 1
#else
#define TANGO_SIMD_CLONES
#define TANGO_HAVE_X86_DISPATCH 0
#endif
