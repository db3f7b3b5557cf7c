// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_OPTIMIZE_SPHERICAL_MAP_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_OPTIMIZE_SPHERICAL_MAP_H

#include <CGAL/Surface_mesh_spherical_parameterization/Block_LDLT.h>
#include <CGAL/Surface_mesh_spherical_parameterization/Eigen_pattern_reusing_solver_traits.h>
#include <CGAL/Surface_mesh_spherical_parameterization/Optimization_report.h>
#include <CGAL/Surface_mesh_spherical_parameterization/distortion.h>
#include <CGAL/Surface_mesh_spherical_parameterization/internal/Collapse_hierarchy.h>
#include <CGAL/Surface_mesh_spherical_parameterization/internal/Stop_condition.h>
#include <CGAL/Surface_mesh_spherical_parameterization/internal/coarse_to_fine_optimization.h>
#include <CGAL/Surface_mesh_spherical_parameterization/internal/concurrency.h>
#include <CGAL/Surface_mesh_spherical_parameterization/internal/linear_conformal_map.h>
#include <CGAL/Surface_mesh_spherical_parameterization/verify.h>

#include <CGAL/Default.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {
namespace internal {

// The energy of the levels of a build (see optimize_coarse_to_fine()): an area-preserving
// optimizer's own, with its conformal weight; the default area energy for the others.
inline const Area_terms& level_energy(const Area_terms& energy) { return energy; }
inline Area_terms level_energy(const Symmetric_dirichlet_terms&) { return Area_terms(); }
inline Area_terms level_energy(const Conformal_terms&) { return Area_terms(); }

// A negative conformal weight makes the area energy unbounded below (slivers of any shear).
inline bool is_valid_energy(const Area_terms& energy)
{
  return energy.conformal >= 0 && energy.conformal < std::numeric_limits<double>::infinity();
}
inline bool is_valid_energy(const Symmetric_dirichlet_terms&) { return true; }
inline bool is_valid_energy(const Conformal_terms& energy)
{
  return energy.area_weight > 0 && energy.area_weight < std::numeric_limits<double>::infinity();
}

// Limits an optimizer can honour: tolerances that are numbers, levels that grow.
inline bool is_valid_options(const Optimizer_options& o)
{
  const double infinity = std::numeric_limits<double>::infinity();
  return o.level_tolerance >= 0 && o.level_tolerance < infinity && o.growth >= 1 && o.growth < infinity
         && o.max_seconds >= 0 && o.progress_interval >= 0;
}

// The positions of the input mesh in index order and the distortion problem of its faces;
// false for invalid parameters or a mesh with faces of no area.
template <typename Energy, typename TriangleMesh, typename VertexIndexMap, typename VertexPointMap>
bool make_mesh_problem(const Energy& energy, const Optimizer_options& options, const TriangleMesh& tm,
                       VertexIndexMap vim, VertexPointMap vpm, Positions& mesh, Distortion_problem& problem)
{
  if(!is_valid_energy(energy) || !is_valid_options(options)) return false;
  mesh = read_positions(tm, vim, vpm);
  std::vector<std::array<std::size_t, 3>> faces;
  for(auto f : CGAL::faces(tm))
  {
    const auto h = halfedge(f, tm);
    faces.push_back({std::size_t(get(vim, source(h, tm))), std::size_t(get(vim, target(h, tm))),
                     std::size_t(get(vim, target(next(h, tm), tm)))});
  }
  return make_distortion_problem(mesh, faces, problem);
}

// The report of one operation of an optimizer, with its clock and the stop condition of the
// optimizer's limits (time and progress callback), checked between the Newton steps.
class Optimizer_run
{
public:
  explicit Optimizer_run(const Optimizer_options& options) : m_limits(limits(options)), m_stop(m_limits)
  {
    m_stop.start();
  }

  // Whether to stop, on a level of `level_vertices` after `steps` Newton steps there.
  bool stop(std::size_t level_vertices, std::size_t steps, double energy)
  {
    m_progress.newton_iterations = steps;
    m_stop.set_level_vertices(level_vertices);
    return m_stop(m_progress, 0., energy);
  }
  bool cancelled() const { return m_progress.cancelled; }
  double seconds() { return m_stop.seconds(); }

  // The report with `status`, the time spent and whether the limits stopped the operation.
  Optimization_report finish(Error_code status)
  {
    report.status = status;
    report.seconds = m_stop.seconds();
    report.cancelled = m_progress.cancelled;
    return report;
  }

  Optimization_report report;

private:
  static Solver_options limits(const Optimizer_options& options)
  {
    Solver_options limits;
    limits.max_seconds = options.max_seconds;
    limits.progress = options.progress;
    limits.progress_interval = options.progress_interval;
    return limits;
  }

  Solver_options m_limits;
  Stop_condition m_stop;
  Solver_report m_progress;  // the stop condition's record: cancelled or not
};

// Writes `x` into `spm` and certifies it; if the certificate fails (every accepted iterate was
// tested, so it should not), `spm` is restored.
template <typename TriangleMesh, typename VertexIndexMap, typename VertexSphereMap>
bool write_certified(const TriangleMesh& tm, VertexIndexMap vim, const Positions& x, VertexSphereMap spm)
{
  typedef typename boost::property_traits<VertexSphereMap>::value_type Point;
  std::vector<Point> before;
  for(auto v : vertices(tm)) before.push_back(get(spm, v));
  write_positions(tm, vim, x, spm);
  if(certify_spherical_embedding(tm, spm).is_bijective) return true;
  std::size_t k = 0;
  for(auto v : vertices(tm)) put(spm, v, before[k++]);
  return false;
}

// What `build()` of the optimizer models does, for the face energy `energy`: the map built
// coarse to fine (optimize_coarse_to_fine()), certified, then written into `spm` (untouched on
// failure). With `parallel`, the loops over the faces of the Newton steps run on several threads.
template <typename LinearSolver, typename Energy, typename TriangleMesh, typename VertexIndexMap,
          typename VertexPointMap, typename VertexSphereMap>
Optimization_report build_spherical_map(const TriangleMesh& tm, VertexIndexMap vim, VertexPointMap vpm,
                                        VertexSphereMap spm, const Energy& energy, const Optimizer_options& options,
                                        LinearSolver& solver, bool parallel)
{
  Optimizer_run run(options);
  Optimization_report& report = run.report;
  Positions mesh, x;
  Distortion_problem problem;
  if(!make_mesh_problem(energy, options, tm, vim, vpm, mesh, problem)) return run.finish(ERROR_INVALID_PARAMETER);
  Coarse_to_fine_counts counts;
  const bool built = optimize_coarse_to_fine(
    counterclockwise_rings(tm, vim, boost::static_property_map<double>(1.)), mesh, energy, level_energy(energy), options.growth,
    options.max_level_iterations, options.max_iterations, 0.1 * options.level_tolerance, options.level_tolerance,
    solver, parallel, x, counts, [&run](std::size_t n, std::size_t steps, double e) { return run.stop(n, steps, e); });
  report.iterations = counts.iterations;
  report.level_iterations = counts.level_iterations;
  report.levels = counts.levels;
  report.level_reports = std::move(counts.profile);
  if(!built) return run.finish(run.cancelled() ? ERROR_NOT_CONVERGED : ERROR_INVALID_PARAMETER);
  report.energy = total_energy(problem, energy, x, parallel);
  if(!(report.energy < std::numeric_limits<double>::infinity()) || !all_faces_positive(problem.faces, x, parallel))
  {
    report.energy = std::numeric_limits<double>::infinity();
    return run.finish(counts.solver_failed ? ERROR_LINEAR_SOLVER : ERROR_NOT_BIJECTIVE);
  }
  if(!write_certified(tm, vim, x, spm)) return run.finish(ERROR_NOT_BIJECTIVE);
  report.distortion = measure_distortion(tm, spm, CGAL::parameters::vertex_point_map(vpm));
  return run.finish(OK);
}

// Newton steps from the map `x` of the mesh problem `problem` (every accepted iterate keeping
// every face positive), the result certified and written into `spm` (untouched on failure).
template <typename LinearSolver, typename Energy, typename TriangleMesh, typename VertexIndexMap,
          typename VertexPointMap, typename VertexSphereMap>
Optimization_report descend(Optimizer_run& run, const TriangleMesh& tm, VertexIndexMap vim, VertexPointMap vpm,
                            VertexSphereMap spm, const Distortion_problem& problem, const Energy& energy,
                            const Optimizer_options& options, LinearSolver& solver, bool parallel, Positions& x)
{
  Optimization_report& report = run.report;
  Sphere_map_newton<LinearSolver> newton(problem, x.size(), solver, parallel);
  const std::size_t n = x.size();
  const auto r = newton.run(energy, x, options.max_iterations, 0.1 * options.level_tolerance,
                            [&run, n](std::size_t steps, double e) { return run.stop(n, steps, e); });
  report.start_energy = r.start_energy;
  report.energy = r.energy;
  report.iterations = r.iterations;
  if(!(report.energy < std::numeric_limits<double>::infinity()))
    return run.finish(r.solver_failed ? ERROR_LINEAR_SOLVER : ERROR_NOT_BIJECTIVE);
  if(r.iterations == 0 && report.kept_start)  // nothing better found: the start as it was
  {
    report.distortion = report.start_distortion;
    return run.finish(OK);
  }
  if(!write_certified(tm, vim, x, spm)) return run.finish(ERROR_NOT_BIJECTIVE);
  report.distortion = measure_distortion(tm, spm, CGAL::parameters::vertex_point_map(vpm));
  return run.finish(OK);
}

// What `optimize()` of the optimizer models does: Newton steps from the certified map in `spm`
// (else ERROR_NOT_BIJECTIVE, untouched); the result is certified again before it is written.
template <typename LinearSolver, typename Energy, typename TriangleMesh, typename VertexIndexMap,
          typename VertexPointMap, typename VertexSphereMap>
Optimization_report optimize_spherical_map(const TriangleMesh& tm, VertexIndexMap vim, VertexPointMap vpm,
                                           VertexSphereMap spm, const Energy& energy,
                                           const Optimizer_options& options, LinearSolver& solver, bool parallel)
{
  Optimizer_run run(options);
  Positions mesh;
  Distortion_problem problem;
  if(!make_mesh_problem(energy, options, tm, vim, vpm, mesh, problem)) return run.finish(ERROR_INVALID_PARAMETER);
  if(!certify_spherical_embedding(tm, spm).is_bijective) return run.finish(ERROR_NOT_BIJECTIVE);
  run.report.start_distortion = measure_distortion(tm, spm, CGAL::parameters::vertex_point_map(vpm));
  run.report.kept_start = true;
  Positions x = read_positions(tm, vim, spm);
  for(Eigen::Vector3d& p : x) p.normalize();
  return descend(run, tm, vim, vpm, spm, problem, energy, options, solver, parallel, x);
}

// What `build()` of Conformal_optimizer does: Newton steps from the linear conformal map
// (linear_conformal_map()); where that map has a face that is not positive, or one the energy
// cannot take (an area that rounds to 0), the coarse-to-fine build of build_spherical_map() with
// the conformal energy on the input mesh, in the time left.
template <typename LinearSolver, typename TriangleMesh, typename VertexIndexMap, typename VertexPointMap,
          typename VertexSphereMap>
Optimization_report build_conformal_map(const TriangleMesh& tm, VertexIndexMap vim, VertexPointMap vpm,
                                        VertexSphereMap spm, const Conformal_terms& energy,
                                        const Optimizer_options& options, LinearSolver& solver, bool parallel)
{
  Optimizer_run run(options);
  Positions mesh, x;
  Distortion_problem problem;
  if(!make_mesh_problem(energy, options, tm, vim, vpm, mesh, problem)) return run.finish(ERROR_INVALID_PARAMETER);
  if(run.stop(mesh.size(), 0, std::numeric_limits<double>::infinity())) return run.finish(ERROR_NOT_CONVERGED);
  if(linear_conformal_map(tm, vim, vpm, mesh, parallel, x))
  {
    run.report.from_linear_conformal_map = true;
    const Optimization_report descended =
      descend(run, tm, vim, vpm, spm, problem, energy, options, solver, parallel, x);
    if(descended.is_valid() || descended.cancelled) return descended;
  }
  Optimizer_options rest = options;
  rest.max_seconds = (std::max)(0., options.max_seconds - run.seconds());
  return build_spherical_map(tm, vim, vpm, spm, energy, rest, solver, parallel);
}

// The members the optimizer models share: limits, linear solver, energy, optimize() and build()
// (documented by the concept SphericalMapOptimizer).
template <typename SparseLinearAlgebraTraits_d, typename Energy, typename ConcurrencyTag>
class Sphere_map_optimizer_base
{
public:
  typedef typename CGAL::Default::Get<SparseLinearAlgebraTraits_d,
                                      Eigen_pattern_reusing_solver_traits<Block_LDLT> >::type Linear_solver;

  Sphere_map_optimizer_base(const Optimizer_options& options, const Linear_solver& linear_solver)
    : m_options(options), m_linear_solver(linear_solver)
  {
    if(!is_parallel<ConcurrencyTag>()) make_sequential(m_linear_solver);
  }

  Optimizer_options& options() { return m_options; }

  template <typename TriangleMesh, typename VertexIndexMap, typename VertexPointMap, typename VertexSphereMap>
  Optimization_report optimize(const TriangleMesh& tm, VertexIndexMap vim, VertexPointMap vpm, VertexSphereMap spm)
  {
    return optimize_spherical_map(tm, vim, vpm, spm, m_energy, m_options, m_linear_solver, is_parallel<ConcurrencyTag>());
  }

  template <typename TriangleMesh, typename VertexIndexMap, typename VertexPointMap, typename VertexSphereMap>
  Optimization_report build(const TriangleMesh& tm, VertexIndexMap vim, VertexPointMap vpm, VertexSphereMap spm)
  {
    return build_spherical_map(tm, vim, vpm, spm, m_energy, m_options, m_linear_solver, is_parallel<ConcurrencyTag>());
  }

protected:
  Optimizer_options m_options;
  Linear_solver m_linear_solver;
  Energy m_energy;
};

} // namespace internal
} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_OPTIMIZE_SPHERICAL_MAP_H

