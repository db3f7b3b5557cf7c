// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_CONFORMAL_OPTIMIZER_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_CONFORMAL_OPTIMIZER_H

/// \file Conformal_optimizer.h

#include <CGAL/Surface_mesh_spherical_parameterization/Optimization_report.h>
#include <CGAL/Surface_mesh_spherical_parameterization/internal/optimize_spherical_map.h>

#include <CGAL/Default.h>
#include <CGAL/tags.h>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {

/// \ingroup PkgSphericalParameterizationOptimizers
/// \brief moves a certified spherical map toward a conformal one, keeping it certified.
///
/// The energy is the mean over the faces of sigma_1 / sigma_2 + sigma_2 / sigma_1 (MIPS), with
/// sigma the singular values of the affine map from the mesh triangle to its chord triangle,
/// plus 0.001 (ln r)^2, r the ratio of their areas (the mesh scaled to the area of the unit
/// sphere): the area term chooses, among the maps that keep angles equally well (a conformal
/// map moved by a Moebius transformation still is one), the one whose areas are spread
/// evenly; it grows slowly enough to let protrusions shrink as a conformal map must make them.
/// Plus a barrier that keeps each face within a hemisphere. It is minimized as by
/// `Area_preserving_optimizer`: projected Newton steps in the tangent planes, with a line search
/// that accepts only steps keeping every face positive (exact orientation test).
///
/// `build()` starts from a linear conformal map: the stereographic map of the mesh with
/// cotangent weights (the first step of Choi, Lam and Lui's fast spherical conformal map), moved
/// by Moebius transformations until the centre of its area is at the centre of the sphere. A
/// few Newton steps then correct it where it is not conformal (near the cut face, and where
/// cotangent weights were floored). Where that map turns a face over, or gives a face an area
/// that rounds to 0 (a protrusion whose conformal image needs areas below double precision), the
/// map is built coarse to fine as by `Area_preserving_optimizer`, with this energy on the input
/// mesh. `optimize()` takes Newton steps from a certified start.
///
/// \tparam SparseLinearAlgebraTraits_d a model of `SparseLinearAlgebraWithFactorTraits_d` for
///         symmetric positive definite systems; `%Default` is
///         `Eigen_pattern_reusing_solver_traits<Block_LDLT>`
/// \tparam ConcurrencyTag `CGAL::Parallel_tag` (default) or `CGAL::Sequential_tag`, as for
///         `Area_preserving_optimizer`. The map is the same to the bit either way.
///
/// \cgalModels `SphericalMapOptimizer`
template <typename SparseLinearAlgebraTraits_d = CGAL::Default, typename ConcurrencyTag = CGAL::Parallel_tag>
class Conformal_optimizer
#ifndef DOXYGEN_RUNNING
  : public internal::Sphere_map_optimizer_base<SparseLinearAlgebraTraits_d, internal::Conformal_terms, ConcurrencyTag>
#endif
{
  typedef internal::Sphere_map_optimizer_base<SparseLinearAlgebraTraits_d, internal::Conformal_terms, ConcurrencyTag> Base;

public:
#ifndef DOXYGEN_RUNNING
  typedef typename Base::Linear_solver Linear_solver;
#else
  /// the sparse linear solver
  typedef SparseLinearAlgebraTraits_d Linear_solver;
  /// the limits, to read or change.
  Optimizer_options& options();
  /// see `SphericalMapOptimizer::optimize()`.
  template <typename TriangleMesh, typename VertexIndexMap, typename VertexPointMap, typename VertexSphereMap>
  Optimization_report optimize(const TriangleMesh& tm, VertexIndexMap vim, VertexPointMap vpm, VertexSphereMap spm);
#endif

  /// creates an optimizer with the given limits and linear solver.
  explicit Conformal_optimizer(const Optimizer_options& options = Optimizer_options(),
                               const Linear_solver& linear_solver = Linear_solver())
    : Base(options, linear_solver)
  {}

  /// see `SphericalMapOptimizer::build()`; `Optimization_report::from_linear_conformal_map`
  /// says whether the map was built from the linear conformal map or coarse to fine.
  template <typename TriangleMesh, typename VertexIndexMap, typename VertexPointMap, typename VertexSphereMap>
  Optimization_report build(const TriangleMesh& tm, VertexIndexMap vim, VertexPointMap vpm, VertexSphereMap spm)
  {
    return internal::build_conformal_map(tm, vim, vpm, spm, this->m_energy, this->m_options, this->m_linear_solver,
                                         internal::is_parallel<ConcurrencyTag>());
  }
};

} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_CONFORMAL_OPTIMIZER_H
