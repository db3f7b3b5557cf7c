// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_TANGENT_NEWTON_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_TANGENT_NEWTON_H

#include <CGAL/Surface_mesh_spherical_parameterization/internal/Spherical_system.h>

#include <cmath>
#include <limits>
#include <vector>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {
namespace internal {

// Riemannian Newton on the product of unit spheres for the 4n equations with alpha eliminated:
// 2 tangent unknowns per vertex, Hessian blocks (d_i - alpha_i) I_2 on the diagonal and
// -w_ij T_i^T T_j off it. Rotations are a 3-dimensional null space; the gauge fixes vertex a
// and the component of vertex b along the rotation about x_a, and drops the matching three
// equations, which the identity sum_i x_i x (L x)_i = 0 makes redundant.
template <typename LinearSolverTraits>
class Tangent_newton
{
public:
  explicit Tangent_newton(const LinearSolverTraits& solver) : m_solver(solver) {}

  enum Outcome { STEP_TAKEN, NO_DESCENT, SOLVER_FAILED };

  // One Newton step with backtracking: accepted only if the sum of squared residuals decreases
  // and, when `keep_positive`, no face becomes non-positive (exact test). `must_stop()` (the
  // time limit and the progress callback) is asked before each shift but the first: on large
  // meshes one shift costs seconds.
  template <typename MustStop>
  Outcome step(const Spherical_system& s, Positions& x, double& res, bool keep_positive, MustStop must_stop)
  {
    const std::size_t n = s.n;
    std::vector<Eigen::Vector3d> t1(n), t2(n);
    const std::size_t a = 0;
    std::size_t b = 1;
    double best = -1;
    for(std::size_t i = 1; i < n; ++i)
    {
      const double c = x[a].cross(x[i]).squaredNorm();
      if(c > best) { best = c; b = i; }
    }
    for(std::size_t i = 0; i < n; ++i)
    {
      Eigen::Vector3d axis = Eigen::Vector3d::Zero();
      int k;
      x[i].cwiseAbs().minCoeff(&k);
      axis[k] = 1;
      t1[i] = (i == b ? x[a].cross(x[i]) : x[i].cross(axis)).normalized();
      t2[i] = x[i].cross(t1[i]).normalized();
    }
    // Levenberg-Marquardt: if the plain Newton step (shift 0) fails to factor or to descend
    // within a few halvings, the same system is solved again with a growing shift * d_i I_2
    // on the diagonal, which shortens the step and turns it toward the gradient.
    // Active set: a face nearly flat at the start can turn over for every step length and so
    // block every step. When positivity is kept, the vertices of the faces that turned over
    // even for the shortest step of one shift are frozen (their unknowns and equations
    // dropped) for the next shifts, so that the rest of the mesh still moves.
    std::vector<long> id1(n), id2(n);
    std::vector<char> frozen(n, 0);
    Vector B(1), D(1);
    Positions trial(n);
    auto make_trial = [&](double t) {
      for(std::size_t i = 0; i < n; ++i)
      {
        Eigen::Vector3d y = x[i];
        if(id1[i] >= 0) y += t * D[id1[i]] * t1[i];
        if(id2[i] >= 0) y += t * D[id2[i]] * t2[i];
        trial[i] = y.normalized();
      }
    };
    const double merit = residual_norms(s, x).second;
    const double collapse = collapse_ratio(s, x);
    bool factored = false;
    std::vector<double> shifts = {0., 1e-4, 1e-1, 10.};
    if(m_shift > 0)
    {
      shifts.clear();
      for(double shift = m_shift; shift < 11; shift *= 10) shifts.push_back(shift);
    }
    for(double shift : shifts)
    {
      if(shift != shifts.front() && must_stop()) break;
      // Unknown numbering: vertex a and frozen vertices have none, vertex b only its t2 component.
      long m = 0;
      for(std::size_t i = 0; i < n; ++i)
      {
        id1[i] = id2[i] = -1;
        if(i == a || frozen[i]) continue;
        if(i != b) id1[i] = m++;
        id2[i] = m++;
      }
      if(m == 0) break;  // every vertex frozen
      B.resize(m);
      D.resize(m);
      Matrix A(static_cast<int>(m));  // the (rows, columns) constructor of CGAL 5.5.1 reads an uninitialized flag
      assemble(s, x, t1, t2, id1, id2, shift, A, B);
      double det = 1;
      bool solved = m_solver.factor(A, det) && m_solver.linear_solver(B, D) && det == 1;
      for(long k = 0; solved && k < m; ++k)
        solved = std::isfinite(D[k]);
      if(!solved) continue;
      factored = true;
      const double t_min = shift == 0 ? 1e-4 : 0.1;
      for(double t = 1; t > t_min; t *= 0.5)
      {
        make_trial(t);
        const std::pair<double, double> r = residual_norms(s, trial);
        // Descent toward the collapsed state (the trivial zero of the residual) is refused.
        if(r.second < merit && (!keep_positive || non_positive_faces(s, trial) == 0)
           && collapse_ratio(s, trial) <= (std::max)(0.5, collapse))
        {
          x.swap(trial);
          res = r.first;
          m_shift = t < 1 ? shift : (shift >= 1e-3 ? shift / 10 : 0.);
          return STEP_TAKEN;
        }
      }
      if(!keep_positive) continue;
      make_trial(t_min);
      for(const auto& f : s.faces)
        if(!is_positive(trial[f[0]], trial[f[1]], trial[f[2]]) && is_positive(x[f[0]], x[f[1]], x[f[2]]))
          for(std::size_t v : f) frozen[v] = 1;
    }
    if(!factored) return SOLVER_FAILED;
    return NO_DESCENT;
  }

private:
  typedef typename LinearSolverTraits::Matrix Matrix;
  typedef typename LinearSolverTraits::Vector Vector;

  // Hessian blocks and right-hand side -g in the tangent bases; `shift` scales a d_i I_2 term.
  static void assemble(const Spherical_system& s, const Positions& x, const std::vector<Eigen::Vector3d>& t1,
                       const std::vector<Eigen::Vector3d>& t2, const std::vector<long>& id1,
                       const std::vector<long>& id2, double shift, Matrix& A, Vector& B)
  {
    for(std::size_t i = 0; i < s.n; ++i)
    {
      const Eigen::Vector3d sum = neighbor_sum(s, x, i);
      const double diag = x[i].dot(sum);  // d_i - alpha_i
      const long r[2] = {id1[i], id2[i]};
      const Eigen::Vector3d* ti[2] = {&t1[i], &t2[i]};
      for(int p = 0; p < 2; ++p)
      {
        if(r[p] < 0) continue;
        B[r[p]] = ti[p]->dot(sum);
        A.set_coef(r[p], r[p], diag + shift * s.degree[i], true);
        for(std::size_t k = s.offset[i]; k < s.offset[i + 1]; ++k)
        {
          const std::size_t j = s.neighbor[k];
          const long c[2] = {id1[j], id2[j]};
          const Eigen::Vector3d* tj[2] = {&t1[j], &t2[j]};
          for(int q = 0; q < 2; ++q)
            if(c[q] >= 0) A.set_coef(r[p], c[q], -s.weight[k] * ti[p]->dot(*tj[q]), true);
        }
      }
    }
  }

  LinearSolverTraits m_solver;
  // A step starts from the Levenberg-Marquardt shift of the last step taken (divided by ten if
  // that step was whole), not from 0: where plain Newton steps keep failing, this saves their
  // factorizations.
  double m_shift = 0;
};

} // namespace internal
} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_TANGENT_NEWTON_H
