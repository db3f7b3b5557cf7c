// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_PARAMETERIZE_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_PARAMETERIZE_H

/// \file parameterize.h

#include <CGAL/Surface_mesh_spherical_parameterization/Error_code.h>
#include <CGAL/Surface_mesh_spherical_parameterization/Multilevel_solver.h>
#include <CGAL/Surface_mesh_spherical_parameterization/Optimization_report.h>
#include <CGAL/Surface_mesh_spherical_parameterization/Relaxation_Newton_solver.h>
#include <CGAL/Surface_mesh_spherical_parameterization/Stereographic_initializer.h>
#include <CGAL/Surface_mesh_spherical_parameterization/internal/run_baseline.h>
#include <CGAL/Surface_mesh_spherical_parameterization/named_parameters.h>
#include <CGAL/Surface_mesh_spherical_parameterization/validate.h>
#include <CGAL/Surface_mesh_spherical_parameterization/verify.h>
#include <CGAL/Surface_mesh_spherical_parameterization/weights.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Dynamic_property_map.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>
#include <string>
#include <type_traits>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {

namespace internal {
// `Solver::uses_initial_embedding`, true if the solver does not say.
template <typename Solver, typename = void>
struct uses_initial_embedding : std::true_type {};
template <typename Solver>
struct uses_initial_embedding<Solver, std::void_t<decltype(Solver::uses_initial_embedding)> >
  : std::integral_constant<bool, Solver::uses_initial_embedding> {};

inline std::string format_double(double x)
{
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.3g", x);
  return buffer;
}
} // namespace internal

/// \ingroup PkgSphericalParameterizationMainFunction
/// \brief wall-clock seconds spent in each stage of `parameterize()`.
struct Stage_timings
{
  double validate = 0;  ///< `validate_triangle_mesh()`
  double weights = 0;   ///< computing or checking the edge weights
  double initial = 0;   ///< the initializer
  double solve = 0;     ///< the nonlinear solver, if it ran
  double certify = 0;   ///< `certify_spherical_embedding()`
  double optimize = 0;  ///< the `distortion_optimizer` (its build, and its optimization of the solver's map if it ran), if one was given
};

/// \ingroup PkgSphericalParameterizationMainFunction
/// \brief which map `parameterize()` left in the sphere map.
enum class Returned_map
{
  NONE,                ///< none: the input, the weights or the initializer were refused, or the run was stopped before any map was made (the sphere map is untouched)
  NULLSPACE,           ///< the nonlinear solver's map (its last iterate if it did not converge)
  OPTIMIZER_BUILD,     ///< the `distortion_optimizer`'s map, built coarse to fine; the nullspace system was not solved
  OPTIMIZED_NULLSPACE, ///< the solver's map lowered by the `distortion_optimizer` (whose build failed)
  BASELINE             ///< the map of a baseline `method`
};

/// \ingroup PkgSphericalParameterizationMainFunction
/// \brief everything `parameterize()` did and found.
struct Parameterization_result
{
  Error_code status = OK;        ///< `OK` only if the solver converged *and* the certificate says bijective (a baseline `method`: if the certificate says so)
  std::string message;           ///< one line explaining the status
  Validation_report validation;  ///< the input check
  Weights_report weights;        ///< the weights used
  Returned_map returned_map = Returned_map::NONE;  ///< which map the sphere map holds; `message` says why
  bool solved = false;           ///< the nonlinear solver ran (`solver` is then its report)
  Solver_report solver;          ///< iterations and residual of the solve, if it ran
  Certificate certificate;       ///< the exact certificate of the output
  Optimization_report optimization;  ///< what the `distortion_optimizer` did, if one was given
  Stage_timings timings;         ///< time per stage

  /// returns `true` if `status == OK`.
  bool is_valid() const { return status == OK; }
};

namespace internal {

typedef std::chrono::steady_clock Pipeline_clock;

inline double seconds_since(Pipeline_clock::time_point t)
{
  return std::chrono::duration<double>(Pipeline_clock::now() - t).count();
}

// The time limit of the whole run of parameterize().
struct Run_budget
{
  Pipeline_clock::time_point begin = Pipeline_clock::now();
  double max_seconds = std::numeric_limits<double>::infinity();
  double remaining() const { return max_seconds - seconds_since(begin); }
};

inline Parameterization_result& finish(Parameterization_result& r, Error_code code, const std::string& message)
{
  r.status = code;
  r.message = message;
  return r;
}

// The weights of parameterize(): the user's, checked, or computed; into `wm`.
template <typename TriangleMesh, typename VertexPointMap, typename EdgeWeightMap, typename NamedParameters>
void pipeline_weights(const TriangleMesh& tm, VertexPointMap vpm, EdgeWeightMap wm, const NamedParameters& np,
                      Parameterization_result& r)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  if constexpr(!CGAL::parameters::is_default_parameter<NamedParameters, smsp_np::user_edge_weights_t>::value)
  {
    auto user = get_parameter(np, smsp_np::user_edge_weights);
    r.weights = check_edge_weights(tm, user);
    if(r.weights.status == OK)
      for(auto e : edges(tm)) put(wm, e, get(user, e));
  }
  else
  {
    const Weight_type type = choose_parameter(get_parameter(np, smsp_np::weight_type), Weight_type::TUTTE);
    r.weights = compute_edge_weights(tm, vpm, wm, type);
  }
}

// The nullspace solve of parameterize(): the initializer if the solver uses one, the solve
// within the budget, the certificate of its map. False if the initializer failed (`r` says why).
template <typename TriangleMesh, typename VertexIndexMap, typename VertexPointMap, typename EdgeWeightMap,
          typename VertexSphereMap, typename NamedParameters>
bool solve_nullspace(TriangleMesh& tm, VertexIndexMap vim, VertexPointMap vpm, EdgeWeightMap wm, VertexSphereMap spm,
                     const NamedParameters& np, const Run_budget& budget, Parameterization_result& r)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  auto solver = choose_parameter(get_parameter(np, smsp_np::nonlinear_solver), Multilevel_solver<>());
  if constexpr(uses_initial_embedding<decltype(solver)>::value)
  {
    const auto t = Pipeline_clock::now();
    auto init = choose_parameter(get_parameter(np, smsp_np::initializer), Stereographic_initializer<>());
    const Error_code init_status = init.initialize(tm, vim, vpm, wm, spm);
    r.timings.initial = seconds_since(t);
    if(init_status != OK)
    {
      finish(r, init_status, std::string(get_error_message(init_status)) + " (initial embedding)");
      return false;
    }
  }
  auto t = Pipeline_clock::now();
  Solver_options& options = solver.options();
  options.tolerance = choose_parameter(get_parameter(np, smsp_np::tolerance), options.tolerance);
  options.max_sweeps = choose_parameter(get_parameter(np, internal_np::number_of_iterations), options.max_sweeps);
  options.max_seconds = (std::min)(options.max_seconds, budget.remaining());
  options.progress = choose_parameter(get_parameter(np, smsp_np::progress_callback), options.progress);
  r.solver = solver.solve(tm, vim, wm, spm);
  r.solved = true;
  r.returned_map = Returned_map::NULLSPACE;
  r.timings.solve = seconds_since(t);
  t = Pipeline_clock::now();
  r.certificate = certify_spherical_embedding(tm, spm);
  r.timings.certify = seconds_since(t);
  return true;
}

// The status and message of the solver's map; `note` says why it is not the optimizer's.
inline Parameterization_result finish_solved(Parameterization_result& r, const std::string& note)
{
  const std::string state = "residual " + format_double(r.solver.residual) + ", certificate: "
                            + r.certificate.verdict() + note;
  if(r.solver.status != OK)
    return finish(r, r.solver.status, std::string(get_error_message(r.solver.status))
                                      + (r.solver.cancelled ? " (stopped by the time limit or the callback)" : "")
                                      + "; " + state);
  if(!r.certificate.is_bijective)
    return finish(r, ERROR_NOT_BIJECTIVE, std::string(get_error_message(ERROR_NOT_BIJECTIVE)) + "; " + state
                                          + (r.solver.min_alpha <= 0 ? "; degenerate solution (some alpha_i <= 0)" : ""));
  return finish(r, OK, "certified bijective; " + state);
}

// parameterize() with a distortion optimizer: its build is the map; only if the build fails,
// the nullspace solve, then optimize() from the solver's map.
template <typename Optimizer, typename TriangleMesh, typename VertexIndexMap, typename VertexPointMap,
          typename EdgeWeightMap, typename VertexSphereMap, typename NamedParameters>
Parameterization_result build_or_solve(Optimizer optimizer, TriangleMesh& tm, VertexIndexMap vim, VertexPointMap vpm,
                                       EdgeWeightMap wm, VertexSphereMap spm, const NamedParameters& np,
                                       const Run_budget& budget, Parameterization_result& r)
{
  const Optimizer_options own = optimizer.options();
  bool stopped = false;  // the optimizer's progress callback said stop: no solve after it
  if(own.progress)
    optimizer.options().progress = [&stopped, &own](const Solver_progress& p) { return own.progress(p) || !(stopped = true); };
  // Runs `operation` of the optimizer within what is left of both time limits.
  auto run_optimizer = [&](auto operation) {
    optimizer.options().max_seconds = (std::max)(0., (std::min)(own.max_seconds - r.timings.optimize, budget.remaining()));
    const auto t = Pipeline_clock::now();
    r.optimization = operation();
    r.timings.optimize += seconds_since(t);
    if(!r.optimization.is_valid()) return false;
    const auto c = Pipeline_clock::now();
    r.certificate = certify_spherical_embedding(tm, spm);
    r.timings.certify += seconds_since(c);
    return r.certificate.is_bijective;
  };
  auto energy = [&r] {
    return "energy " + format_double(r.optimization.energy) + ", certificate: " + r.certificate.verdict();
  };
  if(run_optimizer([&] { return optimizer.build(tm, vim, vpm, spm); }))
  {
    r.returned_map = Returned_map::OPTIMIZER_BUILD;
    return finish(r, OK, "certified bijective; built by the distortion optimizer (no nullspace solve needed), " + energy());
  }
  const std::string build_failed = std::string("the optimizer's build failed: ")
                                   + (r.optimization.is_valid() ? "its map is not certified" : get_error_message(r.optimization.status))
                                   + (r.optimization.cancelled ? " (stopped by the time limit or the callback)" : "");
  if(stopped || !(budget.remaining() > 0))
    return finish(r, ERROR_NOT_CONVERGED, build_failed + "; no time left for the nullspace solve, no map");
  if(!solve_nullspace(tm, vim, vpm, wm, spm, np, budget, r)) return r;
  if(!r.certificate.is_bijective) return finish_solved(r, "; " + build_failed);
  if(run_optimizer([&] { return optimizer.optimize(tm, vim, vpm, spm); }))
  {
    if(r.optimization.iterations == 0) return finish_solved(r, "; " + build_failed + "; the optimizer found no better map");
    r.returned_map = Returned_map::OPTIMIZED_NULLSPACE;
    return finish(r, OK, "certified bijective; the nullspace map optimized (" + build_failed + "), " + energy());
  }
  r.certificate = certify_spherical_embedding(tm, spm);  // the solver's map, untouched by a failed optimize()
  return finish_solved(r, "; " + build_failed + "; not optimized: "
                          + (r.optimization.is_valid() ? std::string("the optimized map is not certified")
                                                       : std::string(get_error_message(r.optimization.status))));
}

} // namespace internal

/// \ingroup PkgSphericalParameterizationMainFunction
/// \brief maps a closed genus-0 triangle mesh onto the unit sphere by the nullspace method of
/// Gotsman, Gu and Sheffer and certifies the result with exact predicates.
///
/// Stages: validation, edge weights, initial embedding, nonlinear solve, exact certificate.
/// The status is `OK` only when the residual of the 4n equations reached the tolerance and the
/// certificate proved the embedding bijective; otherwise `spm` still holds the last iterate
/// (or is untouched if validation or weights failed) and `certificate` says what it is.
///
/// With a `distortion_optimizer`, its map of low distortion is the answer: it is built first,
/// and the nullspace system is solved only if the build fails (the solver's map is then
/// lowered by the optimizer, or returned as it is). `returned_map` and `message` say which map
/// `spm` holds and why.
///
/// \tparam TriangleMesh a model of `FaceListGraph`, `HalfedgeListGraph` and `EdgeListGraph`
/// \tparam VertexSphereMap a model of `ReadWritePropertyMap` with `%vertex_descriptor` as key
///         type and a `Point_3` as value type
/// \tparam NamedParameters a sequence of named parameters
///
/// \param tm the mesh
/// \param spm receives a unit vector per vertex
/// \param np optional named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `tm`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `%vertex_descriptor` as key type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{a property map associating to each vertex an index in [0, n)}
///     \cgalParamType{a model of `ReadablePropertyMap` with `%vertex_descriptor` as key type}
///     \cgalParamDefault{an automatically indexed internal map}
///   \cgalParamNEnd
///   \cgalParamNBegin{weight_type}
///     \cgalParamDescription{the edge weights, see `compute_edge_weights()` for the policy on non-positive ones}
///     \cgalParamType{<code>#Weight_type</code>}
///     \cgalParamDefault{`Weight_type::TUTTE`}
///   \cgalParamNEnd
///   \cgalParamNBegin{user_edge_weights}
///     \cgalParamDescription{user-given weights, used instead of `weight_type`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `%edge_descriptor` as key and `double` as value type}
///   \cgalParamNEnd
///   \cgalParamNBegin{edge_weight_map}
///     \cgalParamDescription{receives the weights used}
///     \cgalParamType{a model of `ReadWritePropertyMap` with `%edge_descriptor` as key and `double` as value type}
///     \cgalParamDefault{a dynamic property map}
///   \cgalParamNEnd
///   \cgalParamNBegin{method}
///     \cgalParamDescription{the nullspace method, or a baseline alone: its map is certified and
///       returned, the solve is skipped (`solver` then holds the residual of the 4n equations
///       at the map), and the status is `OK` only if the certificate says bijective}
///     \cgalParamType{<code>#Method</code>}
///     \cgalParamDefault{`Method::NULLSPACE`}
///   \cgalParamNEnd
///   \cgalParamNBegin{initializer}
///     \cgalParamDescription{the start of the solver (not used by the default `Multilevel_solver`, which builds its
///       own); for a baseline method, the baseline's map, which must then be a `Stereographic_initializer`
///       or a `Two_hemispheres_initializer` as the method says (else `ERROR_INVALID_PARAMETER`), for
///       example to give a cut}
///     \cgalParamType{a model of `SphericalInitializer`}
///     \cgalParamDefault{`Stereographic_initializer<>`}
///   \cgalParamNEnd
///   \cgalParamNBegin{nonlinear_solver}
///     \cgalParamDescription{the solver of the 4n equations}
///     \cgalParamType{a model of `SphericalNonlinearSolver`}
///     \cgalParamDefault{`Multilevel_solver<>`, the most robust of the two (coarse to fine from the tetrahedron);
///       `Relaxation_Newton_solver<>` starts from the `initializer`}
///   \cgalParamNEnd
///   \cgalParamNBegin{tolerance}
///     \cgalParamDescription{the residual to reach}
///     \cgalParamType{`double`}
///     \cgalParamDefault{the solver's, 1e-10 for both solvers of the package}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_iterations}
///     \cgalParamDescription{the limit on relaxation sweeps}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{the solver's}
///   \cgalParamNEnd
///   \cgalParamNBegin{maximum_running_time}
///     \cgalParamDescription{a time limit for the whole run, in seconds: the solve, the
///       `distortion_optimizer`'s build and optimization (which also keep their own limits)}
///     \cgalParamType{`double`}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
///   \cgalParamNBegin{distortion_optimizer}
///     \cgalParamDescription{makes the map one of low distortion: its `build()` runs instead of the
///       solve, and the status is `OK` if its map is certified bijective; only if the build fails
///       does the solve run, followed by `optimize()` from the solver's map if that is certified;
///       if the optimizer fails there too (`optimization.status`), the result is the solver's, and
///       the message ends with why it was not optimized}
///     \cgalParamType{a model of `SphericalMapOptimizer`, e.g. `Area_preserving_optimizer<>`}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
///   \cgalParamNBegin{progress_callback}
///     \cgalParamDescription{called about once a second during the solve; returning `false` cancels
///       (the `distortion_optimizer` has its own, `Optimizer_options::progress`)}
///     \cgalParamType{<code>#Progress_callback</code>}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <typename TriangleMesh, typename VertexSphereMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
Parameterization_result parameterize(TriangleMesh& tm, VertexSphereMap spm,
                                     const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  internal::Run_budget budget;
  budget.max_seconds = choose_parameter(get_parameter(np, internal_np::maximum_running_time), budget.max_seconds);
  Parameterization_result r;

  auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point),
                              get_const_property_map(CGAL::vertex_point, tm));
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);

  auto t = internal::Pipeline_clock::now();
  r.validation = validate_triangle_mesh(tm, CGAL::parameters::vertex_point_map(vpm));
  r.timings.validate = internal::seconds_since(t);
  if(!r.validation.is_valid()) return internal::finish(r, r.validation.status, r.validation.message);

  t = internal::Pipeline_clock::now();
  auto dynamic_weights = get(CGAL::dynamic_edge_property_t<double>(), tm);
  auto wm = choose_parameter(get_parameter(np, smsp_np::edge_weight_map), dynamic_weights);
  internal::pipeline_weights(tm, vpm, wm, np, r);
  r.timings.weights = internal::seconds_since(t);
  if(r.weights.status != OK) return internal::finish(r, r.weights.status, r.weights.message);

  const Method method = choose_parameter(get_parameter(np, smsp_np::method), Method::NULLSPACE);
  if(method != Method::NULLSPACE)
  {
    internal::run_baseline(method, get_parameter(np, smsp_np::initializer), tm, vim, vpm, wm, spm, r);
    if(r.status == OK || r.status == ERROR_NOT_BIJECTIVE) r.returned_map = Returned_map::BASELINE;
    return r;
  }
  if constexpr(CGAL::parameters::is_default_parameter<NamedParameters, smsp_np::distortion_optimizer_t>::value)
  {
    if(!internal::solve_nullspace(tm, vim, vpm, wm, spm, np, budget, r)) return r;
    return internal::finish_solved(r, "");
  }
  else
    return internal::build_or_solve(get_parameter(np, smsp_np::distortion_optimizer), tm, vim, vpm, wm, spm, np, budget, r);
}

} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_PARAMETERIZE_H
