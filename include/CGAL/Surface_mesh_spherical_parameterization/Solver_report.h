// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_SOLVER_REPORT_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_SOLVER_REPORT_H

/// \file Solver_report.h

#include <CGAL/Surface_mesh_spherical_parameterization/Error_code.h>

#include <cstddef>
#include <functional>
#include <limits>
#include <vector>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {

/// \ingroup PkgSphericalParameterizationSolvers
/// \brief the state of a nonlinear solver, passed to the progress callback.
struct Solver_progress
{
  std::size_t sweeps = 0;             ///< relaxation sweeps done so far
  std::size_t newton_iterations = 0;  ///< Newton steps accepted so far
  double residual = 0;                ///< current max norm of the 4n equations
  double seconds = 0;                 ///< time spent so far
  std::size_t level_vertices = 0;     ///< vertices of the level being solved or optimized (0: not a multilevel solve)
  /// the energy of the level being optimized (a `SphericalMapOptimizer`; infinite otherwise)
  double energy = std::numeric_limits<double>::infinity();
};

/// \ingroup PkgSphericalParameterizationSolvers
/// \brief a progress callback; returning `false` cancels the solve.
typedef std::function<bool(const Solver_progress&)> Progress_callback;

/// \ingroup PkgSphericalParameterizationSolvers
/// \brief the limits and tolerance a model of `SphericalNonlinearSolver` works with.
struct Solver_options
{
  double tolerance = 1e-10;                 ///< success when the residual is at most this
  std::size_t max_sweeps = 500000;          ///< limit on relaxation sweeps
  std::size_t max_newton_iterations = 2000;  ///< limit on Newton steps
  double max_seconds = std::numeric_limits<double>::infinity(); ///< time limit
  Progress_callback progress;               ///< called about every `progress_interval` seconds, if set
  double progress_interval = 1.0;           ///< seconds between two calls of `progress`
};

/// \ingroup PkgSphericalParameterizationSolvers
/// \brief what a multilevel solver did on one level of its hierarchy.
struct Level_report
{
  std::size_t vertices = 0;           ///< vertices of the level
  std::size_t failed_insertions = 0;  ///< re-inserted vertices for which no position kept their faces positive
  std::size_t sweeps = 0;             ///< relaxation sweeps on the level
  std::size_t inverse_iterations = 0; ///< Laplacian inverse iterations accepted on the level
  std::size_t newton_iterations = 0;  ///< Newton steps accepted on the level
  std::size_t unguarded_finishes = 0; ///< runs of unguarded Newton steps kept on the level (see `Multilevel_solver`)
  std::size_t factorizations = 0;     ///< sparse factorizations on the level (Newton matrices and Laplacians)
  std::size_t back_solves = 0;        ///< solves with a factorization (one per Newton matrix, one per inverse iteration)
  std::vector<double> step_residuals; ///< the residual after each accepted Newton step of the level's own Newton runs
  double residual = 0;                ///< max norm of the level's equations when the level was left
  double seconds = 0;                 ///< time spent on the level, re-insertions included
};

/// \ingroup PkgSphericalParameterizationSolvers
/// \brief what a model of `SphericalNonlinearSolver` reports.
struct Solver_report
{
  Error_code status = ERROR_NOT_CONVERGED;  ///< `OK` if the residual reached the tolerance
  std::size_t sweeps = 0;                   ///< relaxation sweeps done
  std::size_t newton_iterations = 0;        ///< Newton steps accepted
  std::size_t inverse_iterations = 0;       ///< Laplacian inverse iterations accepted (multilevel solver)
  std::size_t factorizations = 0;           ///< sparse factorizations done
  std::size_t back_solves = 0;              ///< solves with a factorization
  double residual = std::numeric_limits<double>::infinity(); ///< final max norm of the 4n equations
  double min_alpha = 0;                     ///< smallest Lagrange multiplier alpha_i (a solution has all > 0)
  bool cancelled = false;                   ///< the progress callback or the time limit stopped the solve
  std::vector<Level_report> levels;         ///< the levels a multilevel solver solved, coarse to fine (empty otherwise)
};

} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_SOLVER_REPORT_H
