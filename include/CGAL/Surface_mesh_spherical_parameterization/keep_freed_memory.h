// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_KEEP_FREED_MEMORY_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_KEEP_FREED_MEMORY_H

/// \file keep_freed_memory.h

#ifdef __GLIBC__
#include <malloc.h>
#endif

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {

/// \ingroup PkgSphericalParameterizationSolvers
/// \brief for programs, called once at the start: makes the C library's `malloc` keep the
/// memory that the solvers free, for reuse, instead of returning it to the system. Returns
/// true where it could (glibc), false elsewhere, where it does nothing.
///
/// Each Newton step allocates and frees buffers of megabytes (the Newton matrix, trial
/// positions, tangent bases). glibc serves large blocks with fresh pages from the system and
/// returns them when freed, so each new block costs a page fault for each 4 KB page written
/// first. On the package's test machine, a virtual machine, writing 54 MB of fresh memory
/// (one Newton matrix of the 172,966-vertex armadillo_loop1) took 0.19 s, and 2 ms once the
/// pages were mapped; a factorization of that matrix takes 0.55 s. Memory no longer in use
/// then stays in the process for later allocations, and the peak can grow: the tool on the
/// 691,858-vertex Loop subdivision of armadillo took 145.8 s with a peak of 5.05 GB, against
/// 163.8 s and 4.64 GB without. The solvers do not call this function themselves: it changes
/// the whole program's allocator.
inline bool keep_freed_memory()
{
#ifdef __GLIBC__
  const int limit = 1 << 30;  // blocks below 1 GiB come from the heap, which is never trimmed
  return mallopt(M_MMAP_THRESHOLD, limit) == 1 && mallopt(M_TRIM_THRESHOLD, limit) == 1;
#else
  return false;
#endif
}

} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_KEEP_FREED_MEMORY_H
