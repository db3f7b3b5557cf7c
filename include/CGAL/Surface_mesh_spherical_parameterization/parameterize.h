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

#include <chrono>
#include <cstdio>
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
  double solve = 0;     ///< the nonlinear solver
  double certify = 0;   ///< `certify_spherical_embedding()`
  double optimize = 0;  ///< the `distortion_optimizer`, if one was given
};

/// \ingroup PkgSphericalParameterizationMainFunction
/// \brief everything `parameterize()` did and found.
struct Parameterization_result
{
  Error_code status = OK;        ///< `OK` only if the solver converged *and* the certificate says bijective (a baseline `method`: if the certificate says so)
  std::string message;           ///< one line explaining the status
  Validation_report validation;  ///< the input check
  Weights_report weights;        ///< the weights used
  Solver_report solver;          ///< iterations and residual
  Certificate certificate;       ///< the exact certificate of the output
  Optimization_report optimization;  ///< what the `distortion_optimizer` did, if one was given
  Stage_timings timings;         ///< time per stage

  /// returns `true` if `status == OK`.
  bool is_valid() const { return status == OK; }
};

/// \ingroup PkgSphericalParameterizationMainFunction
/// \brief maps a closed genus-0 triangle mesh onto the unit sphere by the nullspace method of
/// Gotsman, Gu and Sheffer and certifies the result with exact predicates.
///
/// Stages: validation, edge weights, initial embedding, nonlinear solve, exact certificate.
/// The status is `OK` only when the residual of the 4n equations reached the tolerance and the
/// certificate proved the embedding bijective; otherwise `spm` still holds the last iterate
/// (or is untouched if validation or weights failed) and `certificate` says what it is.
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
///     \cgalParamDefault{`Multilevel_solver<>`, which certified every development mesh with every weight;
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
///     \cgalParamDescription{a time limit for the solve, in seconds}
///     \cgalParamType{`double`}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
///   \cgalParamNBegin{distortion_optimizer}
///     \cgalParamDescription{lowers the distortion after the solve: `optimize()` from the solver's
///       map if it is certified, otherwise `build()` (the nullspace map of a long protrusion cannot be
///       represented in double precision); the status is then `OK` if the optimizer's map is certified
///       bijective, whether or not the solver converged, and `certificate` is that of the optimized map;
///       if the optimizer fails (`optimization.status`), the result is the solver's, and the message
///       ends with why it was not optimized}
///     \cgalParamType{a model of `SphericalMapOptimizer`, e.g. `Area_preserving_optimizer<>`}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
///   \cgalParamNBegin{progress_callback}
///     \cgalParamDescription{called about once a second during the solve; returning `false` cancels}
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
  using CGAL::parameters::is_default_parameter;
  typedef typename boost::graph_traits<TriangleMesh>::edge_descriptor edge_descriptor;
  typedef std::chrono::steady_clock Clock;
  auto since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };

  Parameterization_result r;
  auto finish = [&r](Error_code code, const std::string& message) {
    r.status = code;
    r.message = message;
    return r;
  };

  auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point),
                              get_const_property_map(CGAL::vertex_point, tm));
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);

  auto t = Clock::now();
  r.validation = validate_triangle_mesh(tm, CGAL::parameters::vertex_point_map(vpm));
  r.timings.validate = since(t);
  if(!r.validation.is_valid()) return finish(r.validation.status, r.validation.message);

  t = Clock::now();
  auto dynamic_weights = get(CGAL::dynamic_edge_property_t<double>(), tm);
  auto wm = choose_parameter(get_parameter(np, smsp_np::edge_weight_map), dynamic_weights);
  if constexpr(!is_default_parameter<NamedParameters, smsp_np::user_edge_weights_t>::value)
  {
    auto user = get_parameter(np, smsp_np::user_edge_weights);
    r.weights = check_edge_weights(tm, user);
    if(r.weights.status == OK)
      for(edge_descriptor e : edges(tm)) put(wm, e, get(user, e));
  }
  else
  {
    const Weight_type type = choose_parameter(get_parameter(np, smsp_np::weight_type), Weight_type::TUTTE);
    r.weights = compute_edge_weights(tm, vpm, wm, type);
  }
  r.timings.weights = since(t);
  if(r.weights.status != OK) return finish(r.weights.status, r.weights.message);

  const Method method = choose_parameter(get_parameter(np, smsp_np::method), Method::NULLSPACE);
  if(method != Method::NULLSPACE)
    return internal::run_baseline(method, get_parameter(np, smsp_np::initializer), tm, vim, vpm, wm, spm, r);

  auto solver = choose_parameter(get_parameter(np, smsp_np::nonlinear_solver), Multilevel_solver<>());
  if constexpr(internal::uses_initial_embedding<decltype(solver)>::value)
  {
    t = Clock::now();
    auto init = choose_parameter(get_parameter(np, smsp_np::initializer), Stereographic_initializer<>());
    const Error_code init_status = init.initialize(tm, vim, vpm, wm, spm);
    r.timings.initial = since(t);
    if(init_status != OK) return finish(init_status, std::string(get_error_message(init_status)) + " (initial embedding)");
  }

  t = Clock::now();
  Solver_options& options = solver.options();
  options.tolerance = choose_parameter(get_parameter(np, smsp_np::tolerance), options.tolerance);
  options.max_sweeps = choose_parameter(get_parameter(np, internal_np::number_of_iterations), options.max_sweeps);
  options.max_seconds = choose_parameter(get_parameter(np, internal_np::maximum_running_time), options.max_seconds);
  options.progress = choose_parameter(get_parameter(np, smsp_np::progress_callback), options.progress);
  r.solver = solver.solve(tm, vim, wm, spm);
  r.timings.solve = since(t);

  t = Clock::now();
  r.certificate = certify_spherical_embedding(tm, spm);
  r.timings.certify = since(t);

  std::string not_optimized;  // why the result is not the optimizer's, if one was given
  if constexpr(!is_default_parameter<NamedParameters, smsp_np::distortion_optimizer_t>::value)
  {
    t = Clock::now();
    auto optimizer = get_parameter(np, smsp_np::distortion_optimizer);
    r.optimization = r.certificate.is_bijective ? optimizer.optimize(tm, vim, vpm, spm) : optimizer.build(tm, vim, vpm, spm);
    r.timings.optimize = since(t);
    if(r.optimization.is_valid())
    {
      r.certificate = certify_spherical_embedding(tm, spm);
      const std::string state = "energy " + internal::format_double(r.optimization.start_energy) + " -> "
                                + internal::format_double(r.optimization.energy) + ", certificate: " + r.certificate.verdict();
      if(r.certificate.is_bijective) return finish(OK, "certified bijective; optimized, " + state);
    }
    not_optimized = r.optimization.is_valid() ? std::string("; the optimized map is not certified")
                                              : std::string("; not optimized: ") + get_error_message(r.optimization.status);
  }

  const std::string state = "residual " + internal::format_double(r.solver.residual) + ", certificate: "
                            + r.certificate.verdict() + not_optimized;
  if(r.solver.status != OK)
    return finish(r.solver.status, std::string(get_error_message(r.solver.status))
                                   + (r.solver.cancelled ? " (stopped by the time limit or the callback)" : "")
                                   + "; " + state);
  if(!r.certificate.is_bijective)
    return finish(ERROR_NOT_BIJECTIVE, std::string(get_error_message(ERROR_NOT_BIJECTIVE)) + "; " + state
                                       + (r.solver.min_alpha <= 0 ? "; degenerate solution (some alpha_i <= 0)" : ""));
  return finish(OK, "certified bijective; " + state);
}

} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_PARAMETERIZE_H
