// Process tuning of the programs (the tool and the benchmarks), not part of the package: it
// changes the whole program's allocator, so a library must not do it for its users.
#ifndef SMSP_PROGRAMS_KEEP_FREED_MEMORY_H
#define SMSP_PROGRAMS_KEEP_FREED_MEMORY_H

#ifdef __GLIBC__
#include <malloc.h>
#endif

// Called once at the start: makes glibc's malloc keep the memory that the solvers free, for
// reuse, instead of returning it to the system; false where it cannot (not glibc).
//
// Each Newton step allocates and frees buffers of megabytes (the Newton matrix, trial
// positions, tangent bases). glibc serves large blocks with fresh pages and returns them when
// freed, so each new block costs a page fault for each 4 KB page written first; on a virtual
// machine that is a large part of a factorization's time. Memory no longer in use then stays
// in the process for later allocations, and the peak can grow.
inline bool keep_freed_memory()
{
#ifdef __GLIBC__
  const int limit = 1 << 30;  // blocks below 1 GiB come from the heap, which is never trimmed
  return mallopt(M_MMAP_THRESHOLD, limit) == 1 && mallopt(M_TRIM_THRESHOLD, limit) == 1;
#else
  return false;
#endif
}

#endif
