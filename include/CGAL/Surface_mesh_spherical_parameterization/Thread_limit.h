// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_THREAD_LIMIT_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_THREAD_LIMIT_H

/// \file Thread_limit.h

#include <CGAL/Surface_mesh_spherical_parameterization/internal/parallel_tasks.h>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {

/// \ingroup PkgSphericalParameterizationMainFunction
/// \brief While an object of this class lives, the package's parallel code (the solvers and
/// optimizers with `CGAL::Parallel_tag`, and `Block_LDLT`) uses at most the given number of
/// threads in the whole process; without one, as many as the machine has cores
/// (`std::thread::hardware_concurrency()`).
///
/// As with `tbb::global_control`, the object created last sets the limit and its destruction
/// restores the one before. The work is cut into pieces whose results are combined in a fixed
/// order, so the map is the same to the bit on any number of threads.
class Thread_limit
{
public:
  /// limits the threads to `threads` (at least 1).
  explicit Thread_limit(int threads) : m_saved(internal::global_thread_limit().exchange((std::max)(threads, 1))) {}
  Thread_limit(const Thread_limit&) = delete;
  Thread_limit& operator=(const Thread_limit&) = delete;
  /// restores the limit that was set before.
  ~Thread_limit() { internal::global_thread_limit() = m_saved; }

  /// the number of threads that parallel code started now may use.
  static int available() { return internal::available_threads(); }

private:
  int m_saved;
};

} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_THREAD_LIMIT_H
