// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_NAMED_PARAMETERS_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_NAMED_PARAMETERS_H

/// \file named_parameters.h
/// The package's own named parameters. Each maker takes an optional chain to extend, e.g.
/// `SMSP::weight_type(SMSP::Weight_type::COTANGENT, CGAL::parameters::number_of_iterations(1000))`,
/// and the result can be extended with CGAL's members, e.g. `.maximum_running_time(10.)`.

#include <CGAL/Surface_mesh_spherical_parameterization/Solver_report.h>
#include <CGAL/Surface_mesh_spherical_parameterization/weights.h>

#include <CGAL/Named_function_parameters.h>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {

/// \ingroup PkgSphericalParameterizationMainFunction
/// \brief what `parameterize()` computes: the nullspace method, or one of the paper's two
/// baselines alone (the solver stage skipped), certified and measured the same way.
enum class Method
{
  NULLSPACE,       ///< initial embedding, then the nonlinear solve of the 4n equations
  STEREOGRAPHIC,   ///< `Stereographic_initializer` alone
  TWO_HEMISPHERES  ///< `Two_hemispheres_initializer` alone
};

/// \ingroup PkgSphericalParameterizationMainFunction
/// \brief returns the command-line name of a method ("nullspace", "stereographic", "two-hemispheres").
inline const char* method_name(Method m)
{
  switch(m)
  {
    case Method::NULLSPACE: return "nullspace";
    case Method::STEREOGRAPHIC: return "stereographic";
    default: return "two-hemispheres";
  }
}

/// \cond SKIP_IN_MANUAL
namespace smsp_np {
enum weight_type_t { weight_type };
enum edge_weight_map_t { edge_weight_map };
enum user_edge_weights_t { user_edge_weights };
enum tolerance_t { tolerance };
enum progress_callback_t { progress_callback };
enum nonlinear_solver_t { nonlinear_solver };
enum initializer_t { initializer };
enum method_t { method };
enum distortion_optimizer_t { distortion_optimizer };
enum memory_limit_t { memory_limit };
enum north_pole_t { north_pole };
enum south_pole_t { south_pole };
} // namespace smsp_np

#define CGAL_SMSP_NAMED_PARAMETER(NAME)                                                          \
  template <typename T, typename NP = CGAL::parameters::Default_named_parameters>                \
  CGAL::Named_function_parameters<T, smsp_np::NAME##_t, NP>                                      \
  NAME(const T& value, const NP& base = CGAL::parameters::default_values())                      \
  { return CGAL::Named_function_parameters<T, smsp_np::NAME##_t, NP>(value, base); }
/// \endcond

#ifdef DOXYGEN_RUNNING
/// \ingroup PkgSphericalParameterizationMainFunction
/// \brief named parameter: a <code>#Weight_type</code> (default `Weight_type::TUTTE`).
template <typename T, typename NP> unspecified_type weight_type(const T& value, const NP& base);
/// \ingroup PkgSphericalParameterizationMainFunction
/// \brief named parameter: an edge property map (key edge, value `double`) that receives the weights used.
template <typename T, typename NP> unspecified_type edge_weight_map(const T& value, const NP& base);
/// \ingroup PkgSphericalParameterizationMainFunction
/// \brief named parameter: an edge property map of user-given weights, used instead of `weight_type`;
/// every weight must be finite and positive.
template <typename T, typename NP> unspecified_type user_edge_weights(const T& value, const NP& base);
/// \ingroup PkgSphericalParameterizationMainFunction
/// \brief named parameter: the residual (max norm of the 4n equations) to reach (default 1e-10).
template <typename T, typename NP> unspecified_type tolerance(const T& value, const NP& base);
/// \ingroup PkgSphericalParameterizationMainFunction
/// \brief named parameter: a <code>#Progress_callback</code>; returning `false` cancels the solve.
template <typename T, typename NP> unspecified_type progress_callback(const T& value, const NP& base);
/// \ingroup PkgSphericalParameterizationMainFunction
/// \brief named parameter: a model of `SphericalNonlinearSolver` (default `Multilevel_solver<>`).
template <typename T, typename NP> unspecified_type nonlinear_solver(const T& value, const NP& base);
/// \ingroup PkgSphericalParameterizationMainFunction
/// \brief named parameter: a model of `SphericalInitializer` (default `Stereographic_initializer<>`).
template <typename T, typename NP> unspecified_type initializer(const T& value, const NP& base);
/// \ingroup PkgSphericalParameterizationMainFunction
/// \brief named parameter: a <code>#Method</code> (default `Method::NULLSPACE`).
template <typename T, typename NP> unspecified_type method(const T& value, const NP& base);
/// \ingroup PkgSphericalParameterizationMainFunction
/// \brief named parameter: a model of `SphericalMapOptimizer` run after the solve (default: none).
template <typename T, typename NP> unspecified_type distortion_optimizer(const T& value, const NP& base);
/// \ingroup PkgSphericalParameterizationApplications
/// \brief named parameter: the memory, in bytes, that an application may use (default: no limit
/// but that of the allocator).
template <typename T, typename NP> unspecified_type memory_limit(const T& value, const NP& base);
/// \ingroup PkgSphericalParameterizationApplications
/// \brief named parameter: the vertex at the north pole of `sphere_uv()`'s equirectangular layout.
template <typename T, typename NP> unspecified_type north_pole(const T& value, const NP& base);
/// \ingroup PkgSphericalParameterizationApplications
/// \brief named parameter: the vertex at the south pole of `sphere_uv()`'s equirectangular layout.
template <typename T, typename NP> unspecified_type south_pole(const T& value, const NP& base);
#else
CGAL_SMSP_NAMED_PARAMETER(weight_type)
CGAL_SMSP_NAMED_PARAMETER(edge_weight_map)
CGAL_SMSP_NAMED_PARAMETER(user_edge_weights)
CGAL_SMSP_NAMED_PARAMETER(tolerance)
CGAL_SMSP_NAMED_PARAMETER(progress_callback)
CGAL_SMSP_NAMED_PARAMETER(nonlinear_solver)
CGAL_SMSP_NAMED_PARAMETER(initializer)
CGAL_SMSP_NAMED_PARAMETER(method)
CGAL_SMSP_NAMED_PARAMETER(distortion_optimizer)
CGAL_SMSP_NAMED_PARAMETER(memory_limit)
CGAL_SMSP_NAMED_PARAMETER(north_pole)
CGAL_SMSP_NAMED_PARAMETER(south_pole)
#endif

#undef CGAL_SMSP_NAMED_PARAMETER

} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_NAMED_PARAMETERS_H
