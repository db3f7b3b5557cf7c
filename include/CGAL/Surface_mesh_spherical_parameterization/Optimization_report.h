// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_OPTIMIZATION_REPORT_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_OPTIMIZATION_REPORT_H

/// \file Optimization_report.h

#include <CGAL/Surface_mesh_spherical_parameterization/Error_code.h>
#include <CGAL/Surface_mesh_spherical_parameterization/Solver_report.h>
#include <CGAL/Surface_mesh_spherical_parameterization/distortion.h>

#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {

/// \ingroup PkgSphericalParameterizationOptimizers
/// \brief the limits of a model of `SphericalMapOptimizer`.
struct Optimizer_options
{
  /// Newton steps on the input mesh; each is one factorization of a 2n x 2n system. The steps
  /// past the first few tens polish the worst faces (the largest ln-area) more than the mean,
  /// at a cost that grows with the line search: raise it for that polish.
  std::size_t max_iterations = 40;
  /// Newton steps on each coarser level of the build.
  std::size_t max_level_iterations = 20;
  /// the optimization of a level stops once three steps in a row each lowered the energy by
  /// less than this fraction (on the input mesh: a tenth of it)
  double level_tolerance = 1e-3;
  /// the levels of the build optimized by Newton grow by this factor (every round of the
  /// collapse hierarchy moves its re-inserted vertices)
  double growth = 2;
  double max_seconds = std::numeric_limits<double>::infinity();  ///< time limit
  /// called about every `progress_interval` seconds with the time spent
  /// (`Solver_progress::seconds`); returning `false` stops the optimization with the best
  /// certified map so far
  Progress_callback progress;
  double progress_interval = 1.0;  ///< seconds between two calls of `progress`
};

/// \ingroup PkgSphericalParameterizationOptimizers
/// \brief what a build did on one level of the collapse hierarchy (the per-level profile).
struct Optimization_level_report
{
  std::size_t vertices = 0;    ///< vertices of the level
  std::size_t iterations = 0;  ///< Newton steps accepted on the level (0 on a level not optimized, see `Optimizer_options::growth`)
  double energy = std::numeric_limits<double>::infinity();  ///< the level's energy when it was left (infinite on a level not optimized)
  double seconds = 0;          ///< time on the level: re-insertion, local moves and Newton steps
};

/// \ingroup PkgSphericalParameterizationOptimizers
/// \brief what a model of `SphericalMapOptimizer` did.
struct Optimization_report
{
  /// `OK` if the sphere map holds a certified bijective map (never more distorted, in the
  /// optimizer's energy, than a given start); `ERROR_NOT_BIJECTIVE` if the given start was not
  /// certified or the build's map could not be certified (the map is then untouched);
  /// `ERROR_NOT_CONVERGED` if a build was stopped before it reached the input mesh; `ERROR_INVALID_PARAMETER` for a mesh that is not
  /// a closed genus-0 triangle mesh with faces of positive area, a negative or infinite
  /// conformal weight, or limits out of range (a negative or not finite `level_tolerance`,
  /// `growth` below 1 or not finite, a negative or NaN `max_seconds` or `progress_interval`;
  /// the map is then untouched); `ERROR_LINEAR_SOLVER` if no
  /// step could be solved
  Error_code status = ERROR_NOT_CONVERGED;
  std::size_t iterations = 0;        ///< Newton steps accepted on the input mesh
  std::size_t level_iterations = 0;  ///< Newton steps accepted on the coarser levels of the build
  std::size_t levels = 0;            ///< levels optimized by Newton in the build, the input mesh included
  std::vector<Optimization_level_report> level_reports;  ///< every level of the build, coarse to fine (empty for `optimize()`)
  double start_energy = std::numeric_limits<double>::infinity();  ///< the energy of the start (infinite if none was given)
  double energy = std::numeric_limits<double>::infinity();        ///< the energy of the result
  bool kept_start = false;  ///< the result descends from a given start (`optimize()`), not from a build
  /// `build()` of `Conformal_optimizer` started from the linear conformal map, not coarse to fine
  bool from_linear_conformal_map = false;
  bool cancelled = false;   ///< the time limit or the progress callback stopped the optimization
  double seconds = 0;       ///< time spent
  Distortion_measures start_distortion;  ///< the distortion of the start (if one was given)
  Distortion_measures distortion;        ///< the distortion of the result

  /// returns `true` if `status == OK`.
  bool is_valid() const { return status == OK; }
};

} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_OPTIMIZATION_REPORT_H
