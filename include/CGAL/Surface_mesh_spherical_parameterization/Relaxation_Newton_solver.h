// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_RELAXATION_NEWTON_SOLVER_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_RELAXATION_NEWTON_SOLVER_H

/// \file Relaxation_Newton_solver.h

#include <CGAL/Surface_mesh_spherical_parameterization/Block_LDLT.h>
#include <CGAL/Surface_mesh_spherical_parameterization/Eigen_pattern_reusing_solver_traits.h>
#include <CGAL/Surface_mesh_spherical_parameterization/Solver_report.h>
#include <CGAL/Surface_mesh_spherical_parameterization/internal/Spherical_system.h>
#include <CGAL/Surface_mesh_spherical_parameterization/internal/Stop_condition.h>
#include <CGAL/Surface_mesh_spherical_parameterization/internal/concurrency.h>
#include <CGAL/Surface_mesh_spherical_parameterization/internal/tangent_newton.h>

#include <CGAL/Default.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {

namespace internal {
struct Solver_access;
}

/// \ingroup PkgSphericalParameterizationSolvers
/// \brief solves the 4n equations of Gotsman, Gu and Sheffer by centred relaxation, then Newton.
///
/// The globalization is a damped, projected Gauss-Seidel relaxation
/// x_i <- normalize(x_i/2 + sum_j w_ij x_j / (2 d_i)), each sweep followed by a Mobius
/// transformation that moves the alpha-weighted centroid back to the origin (which every
/// solution satisfies; without it the relaxation collapses). When the residual is small,
/// Riemannian Newton steps on the tangent planes (alpha eliminated, rotation gauge fixed) are
/// tried whenever the embedding has no inverted face; a step is accepted only if it lowers the
/// residual and keeps every face positively oriented (exact test), so Newton never leaves the
/// set of valid embeddings. If Newton stalls, relaxation resumes, and Newton is tried again
/// when relaxation has reduced the residual tenfold.
///
/// For non-uniform weights, relaxation from the initial embedding can converge to a solution
/// with inverted faces. The solver then solves with uniform weights and follows that solution
/// to the target weights along w(t) = (1 - t) + t w (a weight homotopy, Newton steps that keep
/// every face positive, step in t halved on failure), and relaxes with the target weights from
/// the last point of the path it reached. Relaxation converges linearly and may stall or reach
/// a degenerate solution on meshes with long protrusions: always certify the result.
///
/// \tparam SparseLinearAlgebraTraits_d a model of `SparseLinearAlgebraWithFactorTraits_d` for
///         the symmetric indefinite Newton systems; `%Default` is
///         `Eigen_pattern_reusing_solver_traits<Block_LDLT>`, which skips the symbolic analysis
///         when a matrix has the pattern of the one before
///
/// \tparam ConcurrencyTag `CGAL::Parallel_tag` (default): `Block_LDLT` factors large matrices
///         on the threads that `Thread_limit` allows; `CGAL::Sequential_tag`: on one. The map is
///         the same either way.
///
/// \cgalModels `SphericalNonlinearSolver`
template <typename SparseLinearAlgebraTraits_d = CGAL::Default, typename ConcurrencyTag = CGAL::Parallel_tag>
class Relaxation_Newton_solver
{
public:
#ifndef DOXYGEN_RUNNING
  typedef typename CGAL::Default::Get<
    SparseLinearAlgebraTraits_d,
    Eigen_pattern_reusing_solver_traits<Block_LDLT> >::type Linear_solver;
#else
  /// the sparse linear solver
  typedef SparseLinearAlgebraTraits_d Linear_solver;
#endif

  /// creates a solver with the given limits and linear solver.
  explicit Relaxation_Newton_solver(const Solver_options& options = Solver_options(),
                                    const Linear_solver& linear_solver = Linear_solver())
    : m_options(options), m_linear_solver(linear_solver)
  {
    if(!internal::is_parallel<ConcurrencyTag>()) internal::make_sequential(m_linear_solver);
  }

  /// the limits and tolerance, to read or change.
  Solver_options& options() { return m_options; }

  /// solves for the embedding; `spm` holds the start on input and the result on output.
  ///
  /// \tparam TriangleMesh a model of `FaceListGraph` and `EdgeListGraph`
  /// \tparam VertexIndexMap a model of `ReadablePropertyMap` from vertices to indices 0..n-1
  /// \tparam EdgeWeightMap a model of `ReadablePropertyMap` from edges to positive `double`
  /// \tparam VertexSphereMap a model of `ReadWritePropertyMap` from vertices to `Point_3`
  template <typename TriangleMesh, typename VertexIndexMap, typename EdgeWeightMap, typename VertexSphereMap>
  Solver_report solve(const TriangleMesh& tm, VertexIndexMap vim, EdgeWeightMap wm, VertexSphereMap spm)
  {
    const internal::Spherical_system s = internal::make_spherical_system(tm, vim, wm);
    internal::Positions x = internal::read_positions(tm, vim, spm);
    Solver_report r = solve_system(s, x);
    internal::write_positions(tm, vim, x, spm);
    return r;
  }

private:
  friend struct internal::Solver_access;

  Solver_report solve_system(const internal::Spherical_system& s, internal::Positions& x)
  {
    internal::Stop_condition stop(m_options);
    stop.start();
    m_stop = &stop;
    Solver_report r;
    for(auto& p : x)
    {
      const double norm = p.norm();
      if(!(norm > 0) || !std::isfinite(norm)) { r.status = ERROR_INVALID_PARAMETER; return r; }
      p /= norm;
    }
    const internal::Positions start = x;
    double res = relax_then_newton(s, x, r);
    if(!r.cancelled && r.status != ERROR_LINEAR_SOLVER && !internal::has_uniform_weights(s)
       && (res > m_options.tolerance || !internal::all_faces_positive(s, x)))
    {
      // Weight homotopy (Theorem 2 of the paper read both ways): solve with uniform weights,
      // then follow the solution to the target weights by Newton steps that keep every face
      // positive, shortening the weight step when Newton fails.
      internal::Positions y = start;
      const internal::Spherical_system u = internal::blend_weights(s, 0.);
      if(relax_then_newton(u, y, r) <= m_options.tolerance && internal::all_faces_positive(u, y))
      {
        const double t = internal::follow_weight_path(0., 0.25, y, [&](double next, internal::Positions& z) {
          const internal::Spherical_system st = internal::blend_weights(s, next);
          double rz = internal::residual(st, z);
          return newton(st, z, rz, true, r) && rz <= m_options.tolerance;
        }, [&] { return must_stop(r, res); });
        // Where the path could not be followed to the end, relax from its last valid point.
        const double ry = t == 1 || r.cancelled ? internal::residual(s, y) : relax_then_newton(s, y, r);
        if(ry <= m_options.tolerance && internal::all_faces_positive(s, y))
        {
          x.swap(y);
          res = ry;
        }
      }
    }
    r.residual = res;
    r.min_alpha = std::numeric_limits<double>::infinity();
    for(std::size_t i = 0; i < s.n; ++i) r.min_alpha = (std::min)(r.min_alpha, internal::alpha(s, x, i));
    if(r.status != ERROR_LINEAR_SOLVER)
      r.status = res <= m_options.tolerance ? OK : ERROR_NOT_CONVERGED;
    return r;
  }

  // The time limit and the progress callback, checked between sweeps and between Newton steps.
  bool must_stop(Solver_report& r, double res) { return (*m_stop)(r, res); }

  // At most `max_steps` Newton steps, until the residual is well below the tolerance or Newton
  // stops descending; returns false if the linear solver failed.
  bool newton(const internal::Spherical_system& s, internal::Positions& x, double& res, bool keep_positive,
              Solver_report& r, std::size_t max_steps = (std::numeric_limits<std::size_t>::max)())
  {
    typedef internal::Tangent_newton<Linear_solver> Newton;
    Newton step(m_linear_solver);
    for(std::size_t k = 0; k < max_steps && r.newton_iterations < m_options.max_newton_iterations
                           && res > 1e-2 * m_options.tolerance && !must_stop(r, res); ++k)
    {
      const std::size_t factorizations = step.factorizations(), back_solves = step.back_solves();
      const auto outcome = step.step(s, x, res, keep_positive, [&] { return must_stop(r, res); });
      r.factorizations += step.factorizations() - factorizations;
      r.back_solves += step.back_solves() - back_solves;
      if(outcome == Newton::SOLVER_FAILED) return res <= m_options.tolerance;
      if(outcome != Newton::STEP_TAKEN) break;
      ++r.newton_iterations;
    }
    return true;
  }

  // Centred relaxation, with Newton from every untangled state (from tangled states Newton
  // finds solutions with inverted faces; from untangled ones its steps keep every face
  // positive), from tangled states on a copy that is kept only if it ends valid, and from any
  // state once relaxation has stalled.
  double relax_then_newton(const internal::Spherical_system& s, internal::Positions& x, Solver_report& r)
  {
    const double tol = m_options.tolerance;
    double res = internal::residual(s, x);
    // Newton is tried first from any state; after a failed try, again only once relaxation
    // has gained a factor of 10.
    double newton_threshold = std::numeric_limits<double>::infinity();
    double window_start_residual = res;
    std::size_t window_start = r.sweeps, stalled_windows = 0;
    const std::size_t window = 10000, batch = 20;
    // While `guard` holds, a relaxation batch that tangles an untangled embedding is undone
    // and Newton continues instead; the guard is dropped when Newton cannot go on either.
    bool guard = true, reverted = false;
    internal::Positions before;
    while(true)
    {
      const bool positive = internal::all_faces_positive(s, x);
      const bool near = res <= newton_threshold || res <= tol || reverted;
      if((near && positive) || (near && stalled_windows > 0))
      {
        const double res_before = res;
        if(!newton(s, x, res, positive, r)) { r.status = ERROR_LINEAR_SOLVER; break; }
        if(res <= tol) break;
        if(reverted && res >= res_before) guard = false;
        newton_threshold = 0.1 * res;
      }
      else if(near)
      {
        // Relaxation may converge to a valid solution through tangled states whose faces are
        // too small for the residual to fix their orientation, for many thousands of sweeps.
        // Unguarded Newton steps from such a state reach the solution in a
        // few steps; they are kept only if they end converged with every face positive (a
        // failed factorization ends the try, not the solve).
        internal::Positions y = x;
        double ry = res;
        if(newton(s, y, ry, false, r, m_tangled_newton_steps) && ry <= tol && internal::untangled_uncollapsed(s, y))
        {
          x.swap(y);
          res = ry;
          break;
        }
        newton_threshold = 0.1 * res;
      }
      reverted = false;
      if(r.sweeps >= m_options.max_sweeps || must_stop(r, res)) break;
      if(guard && positive) before = x;
      for(std::size_t k = 0; k < batch; ++k)
      {
        internal::relaxation_sweep(s, x);
        internal::mobius_center(s, x);
      }
      r.sweeps += batch;
      if(guard && positive && !internal::all_faces_positive(s, x))
      {
        x.swap(before);
        reverted = true;
      }
      res = internal::residual(s, x);
      if(!std::isfinite(res)) break;
      if(r.sweeps - window_start >= window)
      {
        // A window without a 10% gain: let Newton try from here, and give up after three.
        if(res > 0.9 * window_start_residual)
        {
          newton_threshold = (std::max)(newton_threshold, res * 1.01);
          if(++stalled_windows >= 3) break;
        }
        else
          stalled_windows = 0;
        window_start = r.sweeps;
        window_start_residual = res;
      }
    }
    return res;
  }

  internal::Stop_condition* m_stop = nullptr;  // of the running solve_system()
  std::size_t m_tangled_newton_steps = 40;     // per try from a tangled state
  Solver_options m_options;
  Linear_solver m_linear_solver;
};

namespace internal {

// The solvers' entry points on the package's internal types, for the multilevel solver and
// the tests; not part of the public interface.
struct Solver_access
{
  template <typename Solver>
  static Solver_report solve_system(Solver& solver, const Spherical_system& s, Positions& x)
  {
    return solver.solve_system(s, x);
  }

  template <typename Solver, typename Rings>
  static Solver_report solve_rings(Solver& solver, Rings rings, Positions& x)
  {
    return solver.solve_rings(std::move(rings), x);
  }
};

} // namespace internal

} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_RELAXATION_NEWTON_SOLVER_H
