// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_EIGEN_PATTERN_REUSING_SOLVER_TRAITS_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_EIGEN_PATTERN_REUSING_SOLVER_TRAITS_H

/// \file Eigen_pattern_reusing_solver_traits.h

#include <CGAL/Eigen_matrix.h>
#include <CGAL/Eigen_vector.h>

#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cstddef>
#include <memory>
#include <vector>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {

/// \ingroup PkgSphericalParameterizationSolvers
/// \brief a model of `SparseLinearAlgebraWithFactorTraits_d` around an Eigen sparse direct
/// solver that keeps the symbolic analysis of the last matrix it factored (fill-reducing
/// ordering, elimination tree) and redoes it only when the sparsity pattern changes.
///
/// The Newton steps of a level often factor matrices of one pattern in a row, with other
/// values (the Levenberg-Marquardt shifts of a step, and steps with the same gauge and frozen
/// vertices). Eigen's `compute()`, which `CGAL::Eigen_solver_traits` calls, orders every one
/// anew, and on large meshes the analysis costs a fair part of a numeric factorization. Patterns are compared entry
/// by entry, so a matrix of another pattern is always analyzed. Copies share the solver and
/// its analysis, as copies of `CGAL::Eigen_solver_traits` do.
///
/// \tparam EigenSolverT an Eigen sparse direct solver with `analyzePattern()` and
///         `factorize()`, such as `Block_LDLT`, `Eigen::SimplicialLDLT`, `Eigen::SparseLU` or the
///         CHOLMOD and UMFPACK wrappers, on `Eigen::SparseMatrix<double>`
template <typename EigenSolverT = Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> > >
class Eigen_pattern_reusing_solver_traits
{
public:
  /// the number type
  typedef double NT;
  /// the sparse matrix type
  typedef CGAL::Eigen_sparse_matrix<NT> Matrix;
  /// the vector type
  typedef CGAL::Eigen_vector<NT> Vector;
  /// the Eigen solver
  typedef EigenSolverT Solver;

  /// creates the traits with a default-constructed solver.
  Eigen_pattern_reusing_solver_traits() : m_state(std::make_shared<State>()) {}

  /// the Eigen solver, to set its parameters.
  Solver& solver() { return m_state->solver; }

  /// the number of symbolic analyses so far, by this object and its copies.
  std::size_t number_of_analyses() const { return m_state->analyses; }

  /// the number of numeric factorizations so far, by this object and its copies.
  std::size_t number_of_factorizations() const { return m_state->factorizations; }

  /// factors `A`, analyzing it first unless the last matrix factored had the same pattern;
  /// `D` is set to 1. Returns `true` on success.
  bool factor(const Matrix& A, NT& D)
  {
    D = 1;
    State& s = *m_state;
    const typename Matrix::EigenType& M = A.eigen_object();
    if(!s.same_pattern(M))
    {
      s.solver.analyzePattern(M);
      ++s.analyses;
      s.store_pattern(M);
      if(s.solver.info() != Eigen::Success)
      {
        s.outer.clear();  // analyze again next time
        return false;
      }
    }
    s.solver.factorize(M);
    ++s.factorizations;
    return s.solver.info() == Eigen::Success;
  }

  /// solves `A X = B` with the matrix `A` of the last successful `factor()`.
  bool linear_solver(const Vector& B, Vector& X)
  {
    X = solver().solve(B);
    return solver().info() == Eigen::Success;
  }

  /// factors `A` and solves `A X = B`; `D` is set to 1.
  bool linear_solver(const Matrix& A, const Vector& B, Vector& X, NT& D)
  {
    return factor(A, D) && linear_solver(B, X);
  }

private:
  typedef typename Matrix::EigenType::StorageIndex Storage_index;

  struct State
  {
    Solver solver;
    // The pattern of the last matrix analyzed (outer empty: none). `eigen_object()` of
    // CGAL::Eigen_sparse_matrix returns compressed storage, whose index arrays are the pattern.
    Eigen::Index rows = 0;
    std::vector<Storage_index> outer, inner;
    std::size_t analyses = 0, factorizations = 0;

    bool same_pattern(const typename Matrix::EigenType& M) const
    {
      if(M.rows() != rows || outer.size() != std::size_t(M.outerSize()) + 1
         || inner.size() != std::size_t(M.nonZeros()))
        return false;
      return std::equal(outer.begin(), outer.end(), M.outerIndexPtr())
             && std::equal(inner.begin(), inner.end(), M.innerIndexPtr());
    }

    void store_pattern(const typename Matrix::EigenType& M)
    {
      rows = M.rows();
      outer.assign(M.outerIndexPtr(), M.outerIndexPtr() + M.outerSize() + 1);
      inner.assign(M.innerIndexPtr(), M.innerIndexPtr() + M.nonZeros());
    }
  };

  std::shared_ptr<State> m_state;
};

} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_EIGEN_PATTERN_REUSING_SOLVER_TRAITS_H
