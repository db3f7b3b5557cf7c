// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_CONCURRENCY_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_CONCURRENCY_H

#include <CGAL/Surface_mesh_spherical_parameterization/Block_LDLT.h>
#include <CGAL/Surface_mesh_spherical_parameterization/Eigen_pattern_reusing_solver_traits.h>
#include <CGAL/tags.h>

#include <limits>
#include <type_traits>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {
namespace internal {

template <typename ConcurrencyTag>
constexpr bool is_parallel()
{
  static_assert(std::is_same<ConcurrencyTag, CGAL::Parallel_tag>::value
                  || std::is_same<ConcurrencyTag, CGAL::Sequential_tag>::value,
                "the concurrency tag is CGAL::Parallel_tag or CGAL::Sequential_tag");
  return std::is_same<ConcurrencyTag, CGAL::Parallel_tag>::value;
}

// The threshold of a linear solver above which it factors on two threads: Block_LDLT has one,
// other solvers none (nullptr).
template <typename AnyLinearSolver>
int* parallel_blocks_of(AnyLinearSolver&) { return nullptr; }
inline int* parallel_blocks_of(Eigen_pattern_reusing_solver_traits<Block_LDLT>& solver)
{
  return &solver.solver().parallel_blocks();
}

template <typename AnyLinearSolver>
void make_sequential(AnyLinearSolver& solver)
{
  if(int* blocks = parallel_blocks_of(solver)) *blocks = (std::numeric_limits<int>::max)();
}

} // namespace internal
} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_CONCURRENCY_H
