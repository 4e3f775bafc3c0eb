#pragma once
// glibc's malloc raises its mmap threshold to the size of each large block freed (up to
// 32 MiB), after which the particle arrays come from the heap and the blocks they outgrow
// stay resident as fragments: about a fifth of a 2D run's peak (docs/performance.md,
// "Memory"). Fixing the thresholds keeps every block of 1 MiB or more in a mapping of its own,
// returned to the system when freed. The solver keeps its large scratch arrays between
// steps, so the fixed threshold costs no fresh mappings per step.
#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace bsph {

inline void tune_malloc() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 1 << 20);
  mallopt(M_TRIM_THRESHOLD, 64 << 20);
#endif
}

}  // namespace bsph
