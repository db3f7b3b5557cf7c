// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_RUN_BASELINE_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_RUN_BASELINE_H

// The branch of parameterize() for Method::STEREOGRAPHIC and Method::TWO_HEMISPHERES: the
// initializer is the whole method; its result is certified like a solver's. Templated on the
// result type so that parameterize.h can include it before defining Parameterization_result.

#include <CGAL/Surface_mesh_spherical_parameterization/Error_code.h>
#include <CGAL/Surface_mesh_spherical_parameterization/Stereographic_initializer.h>
#include <CGAL/Surface_mesh_spherical_parameterization/Two_hemispheres_initializer.h>
#include <CGAL/Surface_mesh_spherical_parameterization/internal/Spherical_system.h>
#include <CGAL/Surface_mesh_spherical_parameterization/named_parameters.h>
#include <CGAL/Surface_mesh_spherical_parameterization/verify.h>

#include <CGAL/Named_function_parameters.h>

#include <chrono>
#include <string>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {
namespace internal {

// The map of a baseline: the user's initializer if it models the method, else a default one.
template <typename S, typename... Maps>
Error_code baseline_map(Stereographic_initializer<S> init, Method method, std::string& message, const Maps&... maps)
{
  if(method != Method::STEREOGRAPHIC)
  {
    message = "the initializer (Stereographic_initializer) does not match the method two-hemispheres";
    return ERROR_INVALID_PARAMETER;
  }
  return init.initialize(maps...);
}

template <typename S, typename... Maps>
Error_code baseline_map(Two_hemispheres_initializer<S> init, Method method, std::string& message, const Maps&... maps)
{
  if(method != Method::TWO_HEMISPHERES)
  {
    message = "the initializer (Two_hemispheres_initializer) does not match the method stereographic";
    return ERROR_INVALID_PARAMETER;
  }
  const Error_code status = init.initialize(maps...);
  message = init.message();
  return status;
}

template <typename... Maps>
Error_code baseline_map(CGAL::internal_np::Param_not_found, Method method, std::string& message, const Maps&... maps)
{
  if(method == Method::STEREOGRAPHIC) return baseline_map(Stereographic_initializer<>(), method, message, maps...);
  return baseline_map(Two_hemispheres_initializer<>(), method, message, maps...);
}

template <typename Other, typename... Maps>
Error_code baseline_map(const Other&, Method method, std::string& message, const Maps&...)
{
  message = std::string("the initializer is not a model of the baseline ") + method_name(method);
  return ERROR_INVALID_PARAMETER;
}

template <typename Result, typename Initializer, typename TriangleMesh, typename VertexIndexMap,
          typename VertexPointMap, typename EdgeWeightMap, typename VertexSphereMap>
Result run_baseline(Method method, const Initializer& init, const TriangleMesh& tm, VertexIndexMap vim,
                    VertexPointMap vpm, EdgeWeightMap wm, VertexSphereMap spm, Result& r)
{
  typedef std::chrono::steady_clock Clock;
  auto since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
  const std::string name = method_name(method);
  auto t = Clock::now();
  std::string message;
  const Error_code status = baseline_map(init, method, message, tm, vim, vpm, wm, spm);
  r.timings.initial = since(t);
  if(status != OK)
  {
    r.status = status;
    r.message = std::string(get_error_message(status)) + " (" + name + (message.empty() ? "" : ": " + message) + ")";
    return r;
  }

  // No solve: the report gives how far the map is from a solution of the 4n equations.
  const Spherical_system s = make_spherical_system(tm, vim, wm);
  const Positions x = read_positions(tm, vim, spm);
  r.solver.status = OK;
  r.solver.residual = residual(s, x);
  r.solver.min_alpha = s.n > 0 ? alpha(s, x, 0) : 0;
  for(std::size_t i = 1; i < s.n; ++i) r.solver.min_alpha = (std::min)(r.solver.min_alpha, alpha(s, x, i));

  t = Clock::now();
  r.certificate = certify_spherical_embedding(tm, spm);
  r.timings.certify = since(t);
  r.status = r.certificate.is_bijective ? OK : ERROR_NOT_BIJECTIVE;
  r.message = (r.certificate.is_bijective ? std::string("certified bijective")
                                          : std::string(get_error_message(ERROR_NOT_BIJECTIVE)))
              + "; " + name + " baseline (no solve), certificate: " + r.certificate.verdict();
  return r;
}

} // namespace internal
} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_RUN_BASELINE_H
