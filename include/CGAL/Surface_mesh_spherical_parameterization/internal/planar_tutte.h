// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_PLANAR_TUTTE_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_PLANAR_TUTTE_H

#include <CGAL/Surface_mesh_spherical_parameterization/internal/Spherical_system.h>

#include <Eigen/Core>

#include <vector>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {
namespace internal {

// The planar Tutte (Floater) map: every vertex that is not `fixed` becomes the weighted average
// of its neighbours (one sparse symmetric positive definite solve, two right-hand sides); the
// fixed ones keep their `uv`. Returns false if the linear solver failed.
template <typename LinearSolver>
bool planar_tutte(const Spherical_system& s, const std::vector<char>& fixed, std::vector<Eigen::Vector2d>& uv,
                  LinearSolver& solver)
{
  typedef typename LinearSolver::Matrix Matrix;
  typedef typename LinearSolver::Vector Vector;
  std::vector<long> unknown(s.n, -1);
  long m = 0;
  for(std::size_t i = 0; i < s.n; ++i) if(!fixed[i]) unknown[i] = m++;
  if(m == 0) return true;
  Matrix A(static_cast<int>(m));  // the (rows, columns) constructor of CGAL 5.5.1 reads an uninitialized flag
  Vector bu(m), bv(m), xu(m), xv(m);
  for(std::size_t i = 0; i < s.n; ++i)
  {
    if(unknown[i] < 0) continue;
    bu[unknown[i]] = 0;
    bv[unknown[i]] = 0;
    A.set_coef(unknown[i], unknown[i], s.degree[i], true);
    for(std::size_t k = s.offset[i]; k < s.offset[i + 1]; ++k)
    {
      const std::size_t j = s.neighbor[k];
      if(unknown[j] >= 0)
        A.set_coef(unknown[i], unknown[j], -s.weight[k], true);
      else
      {
        bu[unknown[i]] += s.weight[k] * uv[j][0];
        bv[unknown[i]] += s.weight[k] * uv[j][1];
      }
    }
  }
  double d = 1;
  if(!solver.factor(A, d) || !solver.linear_solver(bu, xu) || !solver.linear_solver(bv, xv)) return false;
  for(std::size_t i = 0; i < s.n; ++i)
    if(unknown[i] >= 0) uv[i] = Eigen::Vector2d(xu[unknown[i]], xv[unknown[i]]) / d;
  return true;
}

} // namespace internal
} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_PLANAR_TUTTE_H
