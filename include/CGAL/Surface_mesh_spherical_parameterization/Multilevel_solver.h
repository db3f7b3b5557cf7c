// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_MULTILEVEL_SOLVER_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_MULTILEVEL_SOLVER_H

/// \file Multilevel_solver.h

#include <CGAL/Surface_mesh_spherical_parameterization/Block_LDLT.h>
#include <CGAL/Surface_mesh_spherical_parameterization/Eigen_pattern_reusing_solver_traits.h>
#include <CGAL/Surface_mesh_spherical_parameterization/Relaxation_Newton_solver.h>
#include <CGAL/Surface_mesh_spherical_parameterization/Solver_report.h>
#include <CGAL/Surface_mesh_spherical_parameterization/internal/Collapse_hierarchy.h>
#include <CGAL/Surface_mesh_spherical_parameterization/internal/Hierarchy_race.h>
#include <CGAL/Surface_mesh_spherical_parameterization/internal/Spherical_system.h>
#include <CGAL/Surface_mesh_spherical_parameterization/internal/Stop_condition.h>
#include <CGAL/Surface_mesh_spherical_parameterization/internal/inverse_iteration.h>
#include <CGAL/Surface_mesh_spherical_parameterization/internal/reinsertion.h>
#include <CGAL/Surface_mesh_spherical_parameterization/internal/tangent_newton.h>

#include <CGAL/Default.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <functional>
#include <limits>
#include <thread>
#include <vector>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {

/// \ingroup PkgSphericalParameterizationSolvers
/// \brief solves the 4n equations of Gotsman, Gu and Sheffer coarse to fine, never leaving the
/// set of valid embeddings.
///
/// The mesh is simplified by rounds of half-edge collapses (an independent set of low-degree
/// vertices per round, each collapsed into the neighbour that keeps the link condition and
/// gets the smallest degree; the new edges inherit the weights of the removed ones) down to
/// the tetrahedron, whose regular embedding is valid. The collapses are then undone in
/// reverse order. Each re-inserted vertex is placed at the normalized weighted average of its
/// ring if that keeps its faces positively oriented (exact test), otherwise beside the vertex
/// it was collapsed into, on the bisector of the wedge its faces occupy, closer and closer
/// until its faces are positive; then it is relaxed toward that average while its faces stay
/// positive. Whenever the number of vertices has grown by the factor `growth()` and on the
/// input mesh, optionally inverse iterations with the level's Laplacian (`inverse_iterations()`)
/// and then Riemannian Newton steps on the level's equations (tangent planes, alpha
/// eliminated, rotation gauge fixed, steps accepted only if they lower the residual and keep
/// every face positive) bring the level close to its solution, so every level starts valid.
/// On the input mesh, a Levenberg-Marquardt shift whose step lengths all fail freezes the
/// vertices of the faces that turn over at an eighth of the step and is solved again, up to
/// three times, before the shift grows.
/// The part of a Newton step that is a Mobius boost of the sphere is taken as that exact
/// conformal map, its length searched apart from the rest of the step; if such steps stop
/// short of the level's tolerance, the level is solved again from the same start with plain
/// steps, and the lower residual is kept. Wherever these guarded steps stop short, up to 40
/// unguarded Newton steps (faces may turn over on the way) continue from there; their result
/// is kept only if its residual is lower, every face is positive (exact test) and the map has
/// not collapsed (`Level_report::unguarded_finishes` counts them). If the solve ends short of
/// the tolerance before the time limit, it is run once more without unguarded finishes, and
/// that result is kept if it converges.
/// Level weights blend uniform weights into the inherited ones with the logarithm of the
/// level size (uniform on the tetrahedron, the given weights on the input mesh): coarse levels
/// with non-uniform weights may have only degenerate solutions; a level that ends short of its
/// tolerance is solved again from the same start with the blend of the level below, kept if it
/// converges. If Newton stalls, a weight
/// homotopy (on the input mesh) and then `Relaxation_Newton_solver` (on the input mesh and on
/// levels of at most 5,000 vertices) continue; a relaxation result is kept only if every face
/// is positive, the map has not collapsed and the residual is lower.
///
/// The equations may have several valid solutions, and where the steps toward one crawl, those
/// of a hierarchy with other levels often do not. So a second hierarchy, of growth
/// `second_growth()`, is solved at the same time on a second thread; the converged one of least
/// work is kept, the same map whatever the timing (see `second_growth()`).
///
/// The initial positions in the vertex sphere map are not used.
///
/// \tparam SparseLinearAlgebraTraits_d a model of `SparseLinearAlgebraWithFactorTraits_d` for
///         the symmetric indefinite Newton systems (a few negative eigenvalues near a solution);
///         `%Default` is `Eigen_pattern_reusing_solver_traits<Block_LDLT>`, which skips the
///         symbolic analysis when a matrix has the pattern of the one before
///
/// \tparam ConcurrencyTag `CGAL::Parallel_tag` (default): the two hierarchies of
///         `second_growth()` are solved at once, each factoring with half the threads that
///         `Thread_limit` allows; `CGAL::Sequential_tag`: everything on one thread, the two
///         hierarchies one after the other. The map is the same either way.
///
/// \cgalModels `SphericalNonlinearSolver`
template <typename SparseLinearAlgebraTraits_d = CGAL::Default, typename ConcurrencyTag = CGAL::Parallel_tag>
class Multilevel_solver
{
public:
#ifndef DOXYGEN_RUNNING
  typedef typename CGAL::Default::Get<
    SparseLinearAlgebraTraits_d,
    Eigen_pattern_reusing_solver_traits<Block_LDLT> >::type
    Linear_solver;
#else
  /// the sparse linear solver
  typedef SparseLinearAlgebraTraits_d Linear_solver;
#endif

  /// `false`: the solver builds its own start, `parameterize()` skips the initializer.
  static constexpr bool uses_initial_embedding = false;

  /// creates a solver with the given limits and linear solver.
  explicit Multilevel_solver(const Solver_options& options = Solver_options(),
                             const Linear_solver& linear_solver = Linear_solver())
    : m_options(options), m_linear_solver(linear_solver)
  {
    if(!internal::is_parallel<ConcurrencyTag>()) internal::make_sequential(m_linear_solver);
  }

  /// the limits and tolerance, to read or change.
  Solver_options& options() { return m_options; }

  /// the factor by which the number of vertices grows between two levels solved by Newton
  /// (default 2).
  double& growth() { return m_growth; }

  /// the growth of a second hierarchy solved at the same time, on a second thread (default 3;
  /// 0 for none; none either where its levels are those of `growth()`). The levels of the two
  /// are different meshes, and where the Newton steps of one crawl, those of the other often do
  /// not.
  /// Each solve counts its work (per level, its vertices times the factorizations, plus a
  /// thirtieth of them per trial step of a line search and per relaxation sweep) and stops
  /// once it has done more than the other needed to converge. The result is the converged
  /// solve of least work, that of `growth()` on a tie: the same on any number of cores and at
  /// any speed, unless a time limit or the progress callback stops the solves, when the one of
  /// lower residual is kept. The report is that of the solve kept. The second solve uses a
  /// default-constructed linear solver; while both run, each uses half the threads.
  double& second_growth() { return m_second_growth; }

  /// the largest number of Laplacian inverse iterations per solved level, before Newton
  /// (default 0: none). They make every level converge in fewer Newton steps on some meshes and
  /// weights and in more on others (see the manual), so they are off unless asked for.
  std::size_t& inverse_iterations() { return m_inverse_iterations; }

  /// solves for the embedding and writes it into `spm`.
  ///
  /// \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`
  /// \tparam VertexIndexMap a model of `ReadablePropertyMap` from vertices to indices 0..n-1
  /// \tparam EdgeWeightMap a model of `ReadablePropertyMap` from edges to positive `double`
  /// \tparam VertexSphereMap a model of `WritablePropertyMap` from vertices to `Point_3`
  template <typename TriangleMesh, typename VertexIndexMap, typename EdgeWeightMap, typename VertexSphereMap>
  Solver_report solve(const TriangleMesh& tm, VertexIndexMap vim, EdgeWeightMap wm, VertexSphereMap spm)
  {
    internal::Positions x;
    Solver_report r = solve_rings(internal::counterclockwise_rings(tm, vim, wm), x);
    if(x.size() == num_vertices(tm)) internal::write_positions(tm, vim, x, spm);
    return r;
  }

private:
  friend struct internal::Solver_access;

  // The hierarchy of growth() and, on a second thread, that of second_growth(): the
  // converged one of least work (see second_growth()).
  Solver_report solve_rings(std::vector<internal::Collapse_hierarchy::Ring> rings, internal::Positions& x)
  {
    const std::size_t n = rings.size();
    internal::Collapse_hierarchy hierarchy(std::move(rings));
    if(n < 4 || !hierarchy.simplify())
    {
      Solver_report r;
      r.status = ERROR_INVALID_PARAMETER;  // not a sphere triangulation
      return r;
    }
    // The same levels make the same solve (double cone: 4, 12, 40, 152, 602 and 1,202 vertices
    // with growth 2 and 3): then one thread suffices.
    if(!(m_second_growth > 0) || solved_levels(hierarchy, m_second_growth) == solved_levels(hierarchy, m_growth))
      return solve_alone(std::move(hierarchy), x);
    internal::Hierarchy_race race(m_options);
    Multilevel_solver first(*this), second(*this);
    second.m_growth = m_second_growth;
    second.m_linear_solver = Linear_solver();  // copies of a traits object may share its factorization
    if(!internal::is_parallel<ConcurrencyTag>()) internal::make_sequential(second.m_linear_solver);
    // While both run, each uses half the threads (at least one): with all each, they would compete
    // for the cores. The one left once the other has ended takes them all (see count_work()).
    const int threads = internal::available_threads();
    for(int k = 0; k < 2; ++k)
    {
      Multilevel_solver& solver = k == 0 ? first : second;
      solver.m_options = race.options(k);
      solver.m_race = &race;
      solver.m_race_index = k;
      solver.m_race_threads = threads;
    }
    internal::Positions y;
    Solver_report r[2];
    std::exception_ptr error[2];
    auto run = [&](int k, internal::Collapse_hierarchy hk, internal::Positions& xk) {
      internal::Local_thread_limit half((std::max)(1, threads / 2));
      try
      {
        r[k] = (k == 0 ? first : second).solve_alone(std::move(hk), xk);
        if(r[k].status == OK) race.converged(k);
      }
      catch(...)
      {
        error[k] = std::current_exception();
        race.cancel();
      }
      race.ended(k);
    };
    if(internal::is_parallel<ConcurrencyTag>() && threads > 1)
    {
      std::thread thread(run, 1, hierarchy, std::ref(y));
      run(0, std::move(hierarchy), x);
      thread.join();
    }
    else
    {
      // One after the other: the second stops once it has done the work with which the first
      // converged, as in the race, so the result is the same.
      run(0, hierarchy, x);
      run(1, std::move(hierarchy), y);
    }
    for(int k = 0; k < 2; ++k)
      if(error[k]) std::rethrow_exception(error[k]);
    // Converged before not; then least work, or else lower residual; ties to the first.
    const bool both = r[0].status == OK && r[1].status == OK;
    const bool take_second = both ? race.work(1) < race.work(0)
                                  : r[1].status == OK || (r[0].status != OK && r[1].residual < r[0].residual);
    if(!take_second) return r[0];
    x.swap(y);
    return r[1];
  }

  // The hierarchy solved with unguarded finishes; if that ends short of the tolerance before
  // the limits, once more without them (dragknob with cotangent weights: residual 7.6e-3 with
  // them, certified without), the converged result kept. The limits cover both runs.
  Solver_report solve_alone(internal::Collapse_hierarchy hierarchy, internal::Positions& x)
  {
    internal::Stop_condition stop(m_options);
    if(m_race) stop.set_abort([this] { return m_race->lost(m_race_index); });
    stop.start();
    internal::Collapse_hierarchy copy = hierarchy;
    m_unguarded = true;
    Solver_report r = solve_hierarchy(std::move(hierarchy), x, stop, Solver_report());
    if(r.status != ERROR_NOT_CONVERGED || r.cancelled) return r;
    Solver_report counts;
    copy_counts(r, counts);
    internal::Positions y;
    m_unguarded = false;
    const Solver_report again = solve_hierarchy(std::move(copy), y, stop, counts);
    m_unguarded = true;
    if(again.status == OK)
    {
      x.swap(y);
      return again;
    }
    copy_counts(again, r);
    r.cancelled = again.cancelled;
    if(again.status == ERROR_LINEAR_SOLVER) r.status = ERROR_LINEAR_SOLVER;
    return r;
  }

  // Work in race units (see second_growth()) on a level of `vertices` vertices: factorizations,
  // trial steps and sweeps, weighted by their costs relative to a factorization (a trial step
  // or a sweep costs a few percent of one).
  void count_work(std::size_t vertices, double factorizations, double trials, double sweeps = 0)
  {
    if(!m_race) return;
    m_race->add_work(m_race_index, double(vertices) * (factorizations + (trials + sweeps) / 30));
    // Once the other solve has ended, this one uses every thread again: the same bits, in less
    // time where the loser finishes its work or the winner runs alone.
    if(m_race->has_ended(1 - m_race_index)) internal::local_thread_limit() = m_race_threads;
  }

  // One coarse-to-fine solve; `r` holds the counts of an earlier run, for the limits.
  Solver_report solve_hierarchy(internal::Collapse_hierarchy hierarchy, internal::Positions& x,
                                internal::Stop_condition& stop, Solver_report r)
  {
    typedef std::chrono::steady_clock Clock;
    const std::size_t n = hierarchy.number_of_rings();
    x.assign(n, Eigen::Vector3d::Zero());
    std::vector<Index> level_vertices, level_index;
    // Level weights blend uniform weights (t = 0, on the tetrahedron) into the given ones
    // (t = 1, on the input mesh) with the logarithm of the number of vertices: with other
    // than uniform weights, coarse levels may have only degenerate solutions (the tetrahedron
    // has a valid one only for weights w_ij = v_i v_j), so the hierarchy is also a homotopy.
    double t = 0, solved_t = 0;
    auto level_system = [&]() {
      t = n > 4 ? (std::min)(1., std::log(double(hierarchy.number_of_vertices()) / 4.) / std::log(double(n) / 4.)) : 1.;
      return internal::blend_weights(hierarchy.system(level_vertices, level_index), t);
    };
    internal::Spherical_system s = level_system();
    internal::Positions xl = internal::regular_tetrahedron(s);
    Level_report base;
    base.vertices = 4;
    double res = solve_level(s, xl, m_options.tolerance, nullptr, 0, base, r, stop);
    scatter(level_vertices, xl, x);
    r.levels.push_back(base);

    std::size_t solved = 4;
    auto level_start = Clock::now();
    Level_report level;
    for(std::size_t k = hierarchy.number_of_rounds(); k-- > 0;)
    {
      level.failed_insertions += internal::undo_round(hierarchy, k, x);
      const bool finest = k == 0;
      if(r.cancelled || !is_solved_level(m_growth, hierarchy.number_of_vertices(), solved, finest)) continue;
      s = level_system();
      gather(level_vertices, x, xl);
      level.vertices = s.n;
      const internal::Positions start = finest ? internal::Positions() : xl;  // for a second try
      res = solve_level(s, xl, finest ? m_options.tolerance : m_level_tolerance, finest ? &s : nullptr, solved_t,
                        level, r, stop);
      if(!finest && res > m_level_tolerance && !r.cancelled)
      {
        // The level's blend may have no valid solution near its start (double cone, cotangent
        // weights, level of 152 vertices: guarded steps stall at 1.5e-5, unguarded ones converge
        // with 165 of its 300 faces turned over): solved again from the same start with the
        // blend of the level below, which is kept if it converges. (The inherited system is
        // built again rather than kept for every level, which would double their memory.)
        const internal::Spherical_system inherited = hierarchy.system(level_vertices, level_index);
        if(!internal::has_uniform_weights(inherited))
        {
          internal::Spherical_system below = internal::blend_weights(inherited, solved_t);
          internal::Positions y = start;
          const double res_below = solve_level(below, y, m_level_tolerance, nullptr, solved_t, level, r, stop);
          if(res_below <= m_level_tolerance)
          {
            xl.swap(y);
            s = std::move(below);
            res = res_below;
            t = solved_t;
          }
        }
      }
      scatter(level_vertices, xl, x);
      level.residual = res;
      level.seconds = std::chrono::duration<double>(Clock::now() - level_start).count();
      r.levels.push_back(level);
      level = Level_report();
      level_start = Clock::now();
      solved = s.n;
      solved_t = t;
    }
    if(s.n != n)
    {
      // Stopped before the input mesh: report on the output map, all vertices placed.
      s = level_system();
      gather(level_vertices, x, xl);
      res = internal::residual(s, xl);
    }
    r.residual = res;
    r.min_alpha = std::numeric_limits<double>::infinity();
    for(std::size_t i = 0; i < s.n; ++i) r.min_alpha = (std::min)(r.min_alpha, internal::alpha(s, xl, i));
    if(r.status != ERROR_LINEAR_SOLVER)
      r.status = res <= m_options.tolerance && !r.cancelled ? OK : ERROR_NOT_CONVERGED;
    return r;
  }

  typedef internal::Collapse_hierarchy::Index Index;

  // A level of a hierarchy of growth `growth` is solved by Newton if it has grown by that factor
  // since the last one solved (`solved` vertices), and on the input mesh.
  static bool is_solved_level(double growth, std::size_t vertices, std::size_t solved, bool finest)
  {
    return finest || double(vertices) >= growth * double(solved);
  }

  // The sizes of the levels that a hierarchy of growth `growth` solves, from the simplified
  // `hierarchy` (the tetrahedron).
  static std::vector<std::size_t> solved_levels(const internal::Collapse_hierarchy& hierarchy, double growth)
  {
    std::vector<std::size_t> sizes(1, hierarchy.number_of_vertices());
    std::size_t vertices = sizes.back();
    for(std::size_t k = hierarchy.number_of_rounds(); k-- > 0;)
    {
      const auto records = hierarchy.round_records(k);
      vertices += records.second - records.first;
      if(is_solved_level(growth, vertices, sizes.back(), k == 0)) sizes.push_back(vertices);
    }
    return sizes;
  }

  static void copy_counts(const Solver_report& from, Solver_report& to)
  {
    to.sweeps = from.sweeps;
    to.newton_iterations = from.newton_iterations;
    to.inverse_iterations = from.inverse_iterations;
    to.factorizations = from.factorizations;
    to.back_solves = from.back_solves;
  }

  // The level needs no more Newton steps: converged, cancelled, or the linear solver failed.
  static bool level_done(double res, double tolerance, const Solver_report& r)
  {
    return res <= tolerance || r.cancelled || r.status == ERROR_LINEAR_SOLVER;
  }

  static void gather(const std::vector<Index>& vertices, const internal::Positions& x, internal::Positions& xl)
  {
    xl.resize(vertices.size());
    for(std::size_t i = 0; i < vertices.size(); ++i) xl[i] = x[vertices[i]];
  }

  static void scatter(const std::vector<Index>& vertices, const internal::Positions& xl, internal::Positions& x)
  {
    for(std::size_t i = 0; i < vertices.size(); ++i) x[vertices[i]] = xl[i];
  }

  // One Gauss-Seidel sweep of the damped relaxation in which a vertex moves only if its faces
  // stay positive (the neighbours of a level system are in ring order).
  static void guarded_sweep(const internal::Spherical_system& s, internal::Positions& x)
  {
    for(std::size_t i = 0; i < s.n; ++i)
    {
      const Eigen::Vector3d y = (0.5 * x[i] + (0.5 / s.degree[i]) * internal::neighbor_sum(s, x, i)).normalized();
      bool positive = y.allFinite();
      for(std::size_t k = s.offset[i]; positive && k < s.offset[i + 1]; ++k)
        positive = internal::is_positive(y, x[s.neighbor[k]], x[s.neighbor[k + 1 < s.offset[i + 1] ? k + 1 : s.offset[i]]]);
      if(positive) x[i] = y;
    }
  }

  // Weight homotopy on the input mesh when its level solve failed: from the blend t0 of the
  // last solved level to the given weights, Newton steps that keep every face positive, the
  // step in t halved on failure and doubled on success.
  double continuation(const internal::Spherical_system& target, double t0, internal::Positions& x, Level_report& level,
                      Solver_report& r, internal::Stop_condition& stop)
  {
    internal::Positions y = x;
    double res = newton_level(internal::blend_weights(target, t0), y, m_level_tolerance, level, r, stop);
    if(res > m_level_tolerance) return internal::residual(target, x);
    const double t = internal::follow_weight_path(t0, (1 - t0) / 4, y, [&](double next, internal::Positions& z) {
      const double tolerance = next == 1 ? m_options.tolerance : m_level_tolerance;
      return newton_level(internal::blend_weights(target, next), z, tolerance, level, r, stop) <= tolerance;
    }, [&] { return stop(r, res); });
    if(t == 1) x.swap(y);
    return internal::residual(target, x);
  }

  // Newton steps until the residual is at most `tolerance` or Newton stops descending.
  // Guarded steps, which keep every face positive, find the way; near a solution they often
  // stop, blocked by thin faces that the linearized step turns over although the solution keeps
  // them positive (the linearization is poor on thin faces). Where guarded steps
  // stop short, unguarded steps continue (unguarded_finish()). The order: Mobius steps until they
  // crawl, a finish; Mobius steps on until they stop, a finish; then plain steps from the same
  // start and a finish, keeping the lower residual. No kind of step converges on every level
  // that another does (see the manual).
  double newton_level(const internal::Spherical_system& s, internal::Positions& x, double tolerance,
                      Level_report& level, Solver_report& r, internal::Stop_condition& stop)
  {
    internal::Positions plain = x;
    double res = newton_steps(s, x, tolerance, true, true, m_unguarded ? m_crawl_steps : 0, level, r, stop);
    if(m_unguarded)
    {
      res = unguarded_finish(s, x, res, tolerance, true, level, r, stop);
      if(level_done(res, tolerance, r)) return res;
      const std::size_t taken = level.newton_iterations;
      res = newton_steps(s, x, tolerance, true, true, 0, level, r, stop);
      if(level.newton_iterations > taken) res = unguarded_finish(s, x, res, tolerance, true, level, r, stop);
    }
    if(level_done(res, tolerance, r)) return res;
    double plain_res = newton_steps(s, plain, tolerance, false, true, 0, level, r, stop);
    if(m_unguarded) plain_res = unguarded_finish(s, plain, plain_res, tolerance, false, level, r, stop);
    if(plain_res < res)
    {
      x.swap(plain);
      res = plain_res;
    }
    return res;
  }

  // At most `m_unguarded_steps` Newton steps from the valid x (residual res) that may turn faces
  // over; their result replaces x only if its residual is lower, every face is positive (exact
  // test) and the map has not collapsed. Otherwise (they may converge to a solution with faces
  // turned over, or one on a great circle) x is kept. Returns the residual of x.
  double unguarded_finish(const internal::Spherical_system& s, internal::Positions& x, double res, double tolerance,
                          bool mobius_steps, Level_report& level, Solver_report& r, internal::Stop_condition& stop)
  {
    if(level_done(res, tolerance, r)) return res;
    internal::Positions y = x;
    const double finish = newton_steps(s, y, tolerance, mobius_steps, false, 0, level, r, stop);
    if(!(finish < res) || !internal::untangled_uncollapsed(s, y)) return res;
    x.swap(y);
    ++level.unguarded_finishes;
    return finish;
  }

  // Newton steps until the residual is at most `tolerance` or Newton stops descending; with
  // `keep_positive` every step keeps every face positive, otherwise at most
  // `m_unguarded_steps` are taken. With `crawl` > 0, the steps also stop once `crawl` steps
  // in a row have each lowered the residual by less than 10%.
  double newton_steps(const internal::Spherical_system& s, internal::Positions& x, double tolerance, bool mobius_steps,
                      bool keep_positive, int crawl, Level_report& level, Solver_report& r,
                      internal::Stop_condition& stop)
  {
    typedef internal::Tangent_newton<Linear_solver> Newton;
    Newton newton(m_linear_solver, mobius_steps, m_refreeze);
    double res = internal::residual(s, x);
    int slow = 0;
    for(std::size_t steps = 0; res > tolerance && r.newton_iterations < m_options.max_newton_iterations
                               && (keep_positive || steps < m_unguarded_steps) && !stop(r, res);
        ++steps)
    {
      const double before = res;
      const std::size_t factorizations = newton.factorizations(), back_solves = newton.back_solves(),
                        trials = newton.trials();
      const auto outcome = newton.step(s, x, res, keep_positive, [&] { return stop(r, res); });
      count_work(s.n, double(newton.factorizations() - factorizations), double(newton.trials() - trials));
      level.factorizations += newton.factorizations() - factorizations;
      r.factorizations += newton.factorizations() - factorizations;
      level.back_solves += newton.back_solves() - back_solves;
      r.back_solves += newton.back_solves() - back_solves;
      if(outcome == Newton::SOLVER_FAILED) { r.status = ERROR_LINEAR_SOLVER; break; }
      if(outcome != Newton::STEP_TAKEN) break;
      level.step_residuals.push_back(res);
      ++level.newton_iterations;
      ++r.newton_iterations;
      slow = res > 0.9 * before ? slow + 1 : 0;
      if(crawl > 0 && slow >= crawl) break;
    }
    return res;
  }

  // Guarded relaxation sweeps (smoothing the re-inserted vertices), optional Laplacian inverse
  // iterations (the whole level at once), then Newton steps that keep every face positive; on
  // the input mesh (`finest`, its system with the given weights), if Newton stalls, the weight
  // homotopy from the blend `t0`; then, on the input mesh and on small levels,
  // `Relaxation_Newton_solver`.
  double solve_level(const internal::Spherical_system& s, internal::Positions& x, double tolerance,
                     const internal::Spherical_system* finest, double t0, Level_report& level, Solver_report& r,
                     internal::Stop_condition& stop)
  {
    stop.set_level_vertices(s.n);
    for(int k = 0; k < m_sweeps; ++k) guarded_sweep(s, x);
    count_work(s.n, 0, 0, m_sweeps);
    level.sweeps += m_sweeps;
    r.sweeps += m_sweeps;
    if(m_inverse_iterations > 0)
    {
      const double entry = internal::residual(s, x);  // what the progress callback sees meanwhile
      const std::size_t inverse = internal::laplacian_inverse_iterations(
        s, x, m_inverse_iterations, m_linear_solver, [&] { return stop(r, entry); });
      count_work(s.n, 0, 0, double(inverse));
      level.inverse_iterations += inverse;
      r.inverse_iterations += inverse;
      ++level.factorizations;  // the level's Laplacian
      ++r.factorizations;
      level.back_solves += inverse;
      r.back_solves += inverse;
    }
    m_refreeze = finest != nullptr;
    double res = newton_level(s, x, tolerance, level, r, stop);
    if(finest && res > tolerance && !r.cancelled) res = continuation(*finest, t0, x, level, r, stop);
    m_refreeze = false;
    if(res <= tolerance || r.cancelled || (!finest && s.n > m_small_level)) return res;
    // Relaxation may end tangled, collapsed or farther from the solution; then the level keeps
    // its Newton iterate.
    const internal::Positions valid = x;
    Relaxation_Newton_solver<Linear_solver, ConcurrencyTag> fallback(m_options, m_linear_solver);
    fallback.options().tolerance = tolerance;
    fallback.options().max_seconds = m_options.max_seconds - stop.seconds();
    // A level below the input mesh is only a start for the next one, which often converges
    // from an unconverged level; unbounded, relaxation on a coarse level can take the time of
    // the input mesh.
    if(!finest) fallback.options().max_sweeps = (std::min)(fallback.options().max_sweeps, m_level_fallback_sweeps);
    const Solver_report f = internal::Solver_access::solve_system(fallback, s, x);
    count_work(s.n, double(f.newton_iterations), 0, double(f.sweeps));
    level.sweeps += f.sweeps;
    level.newton_iterations += f.newton_iterations;
    level.factorizations += f.factorizations;
    level.back_solves += f.back_solves;
    r.factorizations += f.factorizations;
    r.back_solves += f.back_solves;
    r.sweeps += f.sweeps;
    r.newton_iterations += f.newton_iterations;
    r.cancelled = r.cancelled || f.cancelled;
    if(f.status == ERROR_LINEAR_SOLVER) r.status = ERROR_LINEAR_SOLVER;
    if(f.residual < res && internal::untangled_uncollapsed(s, x))
      return f.residual;
    x = valid;
    return res;
  }

  Solver_options m_options;
  Linear_solver m_linear_solver;
  double m_growth = 2;
  double m_second_growth = 3;
  internal::Hierarchy_race* m_race = nullptr;  // set in the two copies that race
  int m_race_index = 0;
  int m_race_threads = 0;  // the threads of the whole race, see solve_rings()
  // The residual at which a level below the input mesh is solved. Looser ends the crawl of
  // some coarse levels, but gives the next level a start farther from its solution; the steps
  // of every level depend on it chaotically (see the manual's Implementation History); 1e-6 is
  // the value measured best there.
  double m_level_tolerance = 1e-6;
  std::size_t m_small_level = 5000;  // coarser levels fall back to relaxation when Newton stalls
  std::size_t m_level_fallback_sweeps = 20000;  // per fallback below the input mesh
  int m_sweeps = 5;
  std::size_t m_inverse_iterations = 0;
  bool m_unguarded = true;             // unguarded finishes in this run of solve_hierarchy()
  // Newton steps refreeze (see internal::Tangent_newton) on the input mesh only: on the levels
  // below it, refreezing changes the paths that the coarse levels' starts depend on.
  bool m_refreeze = false;
  int m_crawl_steps = 3;               // Mobius steps crawl after 3 steps in a row that lower the residual by < 10%
  std::size_t m_unguarded_steps = 40;  // per unguarded finish
};

} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_MULTILEVEL_SOLVER_H
