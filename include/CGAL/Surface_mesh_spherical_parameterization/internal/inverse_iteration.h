// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_INVERSE_ITERATION_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_INVERSE_ITERATION_H

#include <CGAL/Surface_mesh_spherical_parameterization/internal/Spherical_system.h>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {
namespace internal {

// Inverse iteration with the level's Laplacian, x <- normalize(L^+ diag(alpha) (x - c)), c the
// alpha-weighted centroid. A solution is a fixed point (L x = diag(alpha) x). Near one, the
// error along the other solutions y of L y = lambda diag(alpha) y shrinks by 1/lambda per
// iteration, and the collapse directions (lambda = 0) are removed by the centring. Every
// vertex moves at once (relaxation moves one ring at a time). One factorization of L (made
// definite by pinning vertex 0) serves all iterations; an iteration is accepted only if it
// lowers the sum of squared residuals and keeps every face positive (exact test); `stop()`
// returning true ends them. Returns the iterations accepted.
template <typename LinearSolverTraits, typename Stop>
std::size_t laplacian_inverse_iterations(const Spherical_system& s, Positions& x, std::size_t max_iterations,
                                         LinearSolverTraits solver, Stop stop)
{
  typedef typename LinearSolverTraits::Matrix Matrix;
  typedef typename LinearSolverTraits::Vector Vector;
  const std::size_t n = s.n;
  if(n < 4 || max_iterations == 0) return 0;
  Matrix L(static_cast<int>(n));  // the (rows, columns) constructor of CGAL 5.5.1 reads an uninitialized flag
  for(std::size_t i = 0; i < n; ++i)
  {
    L.set_coef(i, i, s.degree[i] + (i == 0 ? s.degree[0] : 0.), true);
    for(std::size_t k = s.offset[i]; k < s.offset[i + 1]; ++k) L.set_coef(i, s.neighbor[k], -s.weight[k], true);
  }
  double det = 1;
  if(!solver.factor(L, det)) return 0;
  double merit = residual_norms(s, x).second;
  std::vector<double> a(n);
  Vector B[3] = {Vector(n), Vector(n), Vector(n)}, Y[3] = {Vector(n), Vector(n), Vector(n)};
  Positions y(n);
  std::size_t accepted = 0;
  for(; accepted < max_iterations && !stop(); ++accepted)
  {
    double total = 0;
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for(std::size_t i = 0; i < n; ++i)
    {
      a[i] = alpha(s, x, i);
      total += a[i];
      c += a[i] * x[i];
    }
    if(!(total > 0)) break;
    c /= total;
    // The right-hand side sums to zero, so the pinned system solves L Y = B itself.
    for(int d = 0; d < 3; ++d)
    {
      for(std::size_t i = 0; i < n; ++i) B[d][i] = a[i] * (x[i][d] - c[d]);
      if(!solver.linear_solver(B[d], Y[d])) return accepted;
    }
    // Y is defined up to a constant; the alpha-weighted centroid of a solution is 0.
    Eigen::Vector3d cy = Eigen::Vector3d::Zero();
    for(std::size_t i = 0; i < n; ++i) cy += a[i] * Eigen::Vector3d(Y[0][i], Y[1][i], Y[2][i]);
    cy /= total;
    bool finite = true;
    for(std::size_t i = 0; i < n && finite; ++i)
    {
      y[i] = (Eigen::Vector3d(Y[0][i], Y[1][i], Y[2][i]) - cy).normalized();
      finite = y[i].allFinite();
    }
    if(!finite) break;
    const double next = residual_norms(s, y).second;
    if(!(next < merit) || !all_faces_positive(s, y)) break;
    x.swap(y);
    merit = next;
  }
  return accepted;
}

} // namespace internal
} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_INVERSE_ITERATION_H
