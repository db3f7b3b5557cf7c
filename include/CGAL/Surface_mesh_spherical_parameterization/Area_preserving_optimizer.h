// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_AREA_PRESERVING_OPTIMIZER_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_AREA_PRESERVING_OPTIMIZER_H

/// \file Area_preserving_optimizer.h

#include <CGAL/Surface_mesh_spherical_parameterization/Optimization_report.h>
#include <CGAL/Surface_mesh_spherical_parameterization/internal/optimize_spherical_map.h>

#include <CGAL/Default.h>
#include <CGAL/tags.h>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {

/// \ingroup PkgSphericalParameterizationOptimizers
/// \brief moves a certified spherical map toward an area-preserving one, keeping it certified.
///
/// The energy is the mean over the faces of r + 1/r + c (sigma_1 / sigma_2 + sigma_2 / sigma_1),
/// with r the area of the face's chord triangle relative to that of its mesh triangle (the mesh
/// scaled to the area of the unit sphere), sigma the singular values of the affine map between
/// them and c = `conformal_weight()`: area preservation, with a little conformality so that
/// faces do not degenerate into slivers of the right area; plus a barrier that keeps each face
/// within a hemisphere. It is minimized by projected Newton steps in the tangent planes (the
/// Hessian of each face projected onto the positive semidefinite matrices, a 2n x 2n system per
/// step solved by `SparseLinearAlgebraTraits_d`), with a line search that accepts only steps
/// keeping every face positive (exact orientation test).
///
/// `build()` makes the map coarse to fine on the collapse hierarchy (every level optimized, so
/// that protrusions are never squeezed); `optimize()` takes Newton steps from a certified start.
///
/// \tparam SparseLinearAlgebraTraits_d a model of `SparseLinearAlgebraWithFactorTraits_d` for
///         symmetric positive definite systems; `%Default` is
///         `Eigen_pattern_reusing_solver_traits<Block_LDLT>`
/// \tparam ConcurrencyTag `CGAL::Parallel_tag` (default): on levels of at least 4,096 faces,
///         the Newton steps (assembly, trial steps, exact tests), the moves of re-inserted
///         vertices and `Block_LDLT`'s factorizations run on the threads that `Thread_limit`
///         allows (all cores by default); `CGAL::Sequential_tag`: everything on one thread. The
///         map is the same to the bit on any number of threads.
///
/// \cgalModels `SphericalMapOptimizer`
template <typename SparseLinearAlgebraTraits_d = CGAL::Default, typename ConcurrencyTag = CGAL::Parallel_tag>
class Area_preserving_optimizer
#ifndef DOXYGEN_RUNNING
  : public internal::Sphere_map_optimizer_base<SparseLinearAlgebraTraits_d, internal::Area_terms, ConcurrencyTag>
#endif
{
  typedef internal::Sphere_map_optimizer_base<SparseLinearAlgebraTraits_d, internal::Area_terms, ConcurrencyTag> Base;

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
  /// see `SphericalMapOptimizer::build()`.
  template <typename TriangleMesh, typename VertexIndexMap, typename VertexPointMap, typename VertexSphereMap>
  Optimization_report build(const TriangleMesh& tm, VertexIndexMap vim, VertexPointMap vpm, VertexSphereMap spm);
#endif

  /// creates an optimizer with the given limits and linear solver.
  explicit Area_preserving_optimizer(const Optimizer_options& options = Optimizer_options(),
                                     const Linear_solver& linear_solver = Linear_solver())
    : Base(options, linear_solver)
  {}

  /// the weight c of the conformal term, on the input mesh and on the levels of the build
  /// (default 0.03). A larger weight keeps angles better and areas less well: it trades the
  /// ln-area measure for the quasi-conformal ratio (see the manual for the numbers). It must
  /// be finite and at least 0; otherwise `optimize()` and `build()` return
  /// `ERROR_INVALID_PARAMETER` and leave the map untouched.
  double& conformal_weight() { return this->m_energy.conformal; }
};

} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_AREA_PRESERVING_OPTIMIZER_H
