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
#include <CGAL/Surface_mesh_spherical_parameterization/verify.h>

#include <CGAL/Default.h>

#include <boost/property_map/property_map.hpp>

#include <chrono>
#include <limits>
#include <vector>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {
namespace internal {

// The energy of the levels of a build (see optimize_coarse_to_fine()): an area-preserving
// optimizer's own, with its conformal weight; the default area energy for the isometric one.
inline const Area_terms& level_energy(const Area_terms& energy) { return energy; }
inline Area_terms level_energy(const Symmetric_dirichlet_terms&) { return Area_terms(); }

// A negative conformal weight makes the area energy unbounded below (slivers of any shear).
inline bool is_valid_energy(const Area_terms& energy)
{
  return energy.conformal >= 0 && energy.conformal < std::numeric_limits<double>::infinity();
}
inline bool is_valid_energy(const Symmetric_dirichlet_terms&) { return true; }

// What `optimize()` of the optimizer models does, for the face energy `energy`:
// with `use_start`, the map in `spm` must be certified (else ERROR_NOT_BIJECTIVE, untouched);
// the map is built coarse to fine (optimize_coarse_to_fine()), and if the start has the lower
// energy, Newton steps continue from the start instead. Every accepted iterate keeps every face
// positive; the result is certified again before it is written. With `parallel`, the loops
// over the faces of the Newton steps run on two threads.
template <typename LinearSolver, typename Energy, typename TriangleMesh, typename VertexIndexMap,
          typename VertexPointMap, typename VertexSphereMap>
Optimization_report optimize_spherical_map(const TriangleMesh& tm, VertexIndexMap vim, VertexPointMap vpm,
                                           VertexSphereMap spm, bool use_start, const Energy& energy,
                                           const Optimizer_options& options, LinearSolver& solver, bool parallel)
{
  typedef typename boost::property_traits<VertexSphereMap>::value_type Point;
  const auto begin = std::chrono::steady_clock::now();
  Optimization_report report;
  auto finish = [&](Error_code status) {
    report.status = status;
    report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    return report;
  };
  if(!is_valid_energy(energy)) return finish(ERROR_INVALID_PARAMETER);
  const std::size_t n = num_vertices(tm);
  if(use_start)
  {
    if(!certify_spherical_embedding(tm, spm).is_bijective) return finish(ERROR_NOT_BIJECTIVE);
    report.start_distortion = measure_distortion(tm, spm, CGAL::parameters::vertex_point_map(vpm));
  }
  Positions mesh(n), start(n), x;
  for(auto v : vertices(tm))
  {
    mesh[get(vim, v)] = to_eigen3(get(vpm, v));
    if(use_start) start[get(vim, v)] = to_eigen3(get(spm, v)).normalized();
  }
  std::vector<std::array<std::size_t, 3>> faces;
  for(auto f : CGAL::faces(tm))
  {
    const auto h = halfedge(f, tm);
    faces.push_back({std::size_t(get(vim, source(h, tm))), std::size_t(get(vim, target(h, tm))),
                     std::size_t(get(vim, target(next(h, tm), tm)))});
  }
  Distortion_problem problem;
  if(!make_distortion_problem(mesh, faces, problem)) return finish(ERROR_INVALID_PARAMETER);

  Solver_options limits;
  limits.max_seconds = options.max_seconds;
  limits.progress = options.progress;
  limits.progress_interval = options.progress_interval;
  Stop_condition stop_condition(limits);
  stop_condition.start();
  Solver_report progress;  // the stop condition's record: cancelled or not
  auto stop = [&] { return stop_condition(progress, report.energy); };

  Coarse_to_fine_counts counts;
  const bool built = optimize_coarse_to_fine(
    counterclockwise_rings(tm, vim, boost::static_property_map<double>(1.)), mesh, energy, level_energy(energy), options.growth,
    options.max_level_iterations, options.max_iterations, 0.1 * options.level_tolerance, options.level_tolerance,
    solver, parallel, x, counts, stop);
  report.iterations = counts.iterations;
  report.level_iterations = counts.level_iterations;
  report.levels = counts.levels;
  double built_energy = built ? total_energy(problem, energy, x, parallel) : std::numeric_limits<double>::infinity();
  if(!(built_energy < std::numeric_limits<double>::infinity()) || !all_faces_positive(problem.faces, x, parallel))
    built_energy = std::numeric_limits<double>::infinity();
  report.energy = built_energy;
  if(use_start)
  {
    report.start_energy = total_energy(problem, energy, start, parallel);
    if(!(built_energy < report.start_energy))
    {
      // The start is the better map (or the build did not finish): Newton steps from it.
      report.kept_start = true;
      x = start;
      Sphere_map_newton<LinearSolver> newton(problem, n, solver, parallel);
      const auto r = newton.run(energy, x, built ? options.max_iterations : 0, 0.1 * options.level_tolerance, stop);
      report.iterations = r.iterations;
      report.energy = r.energy;
      counts.solver_failed = counts.solver_failed || r.solver_failed;
    }
  }
  report.cancelled = progress.cancelled;
  if(!(report.energy < std::numeric_limits<double>::infinity()))
  {
    if(!built) return finish(progress.cancelled ? ERROR_NOT_CONVERGED : ERROR_INVALID_PARAMETER);
    return finish(counts.solver_failed ? ERROR_LINEAR_SOLVER : ERROR_NOT_BIJECTIVE);
  }
  if(report.kept_start && report.iterations == 0)  // nothing better found: the start as it was
  {
    report.distortion = report.start_distortion;
    return finish(OK);
  }
  std::vector<Point> before;
  for(auto v : vertices(tm)) before.push_back(get(spm, v));
  write_positions(tm, vim, x, spm);
  if(!certify_spherical_embedding(tm, spm).is_bijective)  // every accepted iterate was tested; checked again
  {
    std::size_t k = 0;
    for(auto v : vertices(tm)) put(spm, v, before[k++]);
    return finish(ERROR_NOT_BIJECTIVE);
  }
  report.distortion = measure_distortion(tm, spm, CGAL::parameters::vertex_point_map(vpm));
  return finish(OK);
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
    return optimize_spherical_map(tm, vim, vpm, spm, true, m_energy, m_options, m_linear_solver,
                                  is_parallel<ConcurrencyTag>());
  }

  template <typename TriangleMesh, typename VertexIndexMap, typename VertexPointMap, typename VertexSphereMap>
  Optimization_report build(const TriangleMesh& tm, VertexIndexMap vim, VertexPointMap vpm, VertexSphereMap spm)
  {
    return optimize_spherical_map(tm, vim, vpm, spm, false, m_energy, m_options, m_linear_solver,
                                  is_parallel<ConcurrencyTag>());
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

