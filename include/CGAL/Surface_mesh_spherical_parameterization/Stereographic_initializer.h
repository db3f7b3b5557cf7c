// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_STEREOGRAPHIC_INITIALIZER_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_STEREOGRAPHIC_INITIALIZER_H

/// \file Stereographic_initializer.h

#include <CGAL/Surface_mesh_spherical_parameterization/Error_code.h>
#include <CGAL/Surface_mesh_spherical_parameterization/internal/Spherical_system.h>
#include <CGAL/Surface_mesh_spherical_parameterization/internal/stereographic_map.h>

#include <CGAL/Default.h>
#include <CGAL/Eigen_solver_traits.h>
#include <Eigen/SparseCholesky>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {

/// \ingroup PkgSphericalParameterizationInitializers
/// \brief the paper's first baseline: a planar Tutte (Floater) map of the mesh with one face
/// cut out, lifted to the sphere by inverse stereographic projection.
///
/// The cut face is the face of largest area; its corners are fixed on an equilateral triangle
/// and every other vertex is the weighted average of its neighbours (one sparse solve with two
/// right-hand sides; positive weights give a planar embedding without fold-over by Floater's
/// theorem). The plane is scaled so that the median interior vertex lands on the equator (and
/// the cut face at least at latitude 37 degrees north), then lifted;
/// if the lift inverts the faces, it is reflected so that faces are positively oriented.
///
/// \tparam SparseLinearAlgebraTraits_d a model of `SparseLinearAlgebraWithFactorTraits_d` for a
///         symmetric positive definite system; `%Default` is
///         `CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<...>>`
///
/// \cgalModels `SphericalInitializer`
template <typename SparseLinearAlgebraTraits_d = CGAL::Default>
class Stereographic_initializer
{
public:
#ifndef DOXYGEN_RUNNING
  typedef typename CGAL::Default::Get<
    SparseLinearAlgebraTraits_d,
    CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<CGAL::Eigen_sparse_matrix<double>::EigenType> > >::type
    Linear_solver;
#else
  /// the sparse linear solver
  typedef SparseLinearAlgebraTraits_d Linear_solver;
#endif

  /// creates an initializer with the given linear solver.
  explicit Stereographic_initializer(const Linear_solver& linear_solver = Linear_solver())
    : m_linear_solver(linear_solver)
  {}

  /// writes the initial embedding into `spm`.
  ///
  /// \tparam TriangleMesh a model of `FaceListGraph` and `EdgeListGraph`
  /// \tparam VertexIndexMap a model of `ReadablePropertyMap` from vertices to indices 0..n-1
  /// \tparam VertexPointMap a model of `ReadablePropertyMap` from vertices to points
  /// \tparam EdgeWeightMap a model of `ReadablePropertyMap` from edges to positive `double`
  /// \tparam VertexSphereMap a model of `WritablePropertyMap` from vertices to `Point_3`
  /// \return `OK`, or `ERROR_LINEAR_SOLVER`
  template <typename TriangleMesh, typename VertexIndexMap, typename VertexPointMap,
            typename EdgeWeightMap, typename VertexSphereMap>
  Error_code initialize(const TriangleMesh& tm, VertexIndexMap vim, VertexPointMap vpm,
                        EdgeWeightMap wm, VertexSphereMap spm)
  {
    const internal::Spherical_system s = internal::make_spherical_system(tm, vim, wm);

    internal::Positions x;
    if(!internal::stereographic_map(s, internal::read_positions(tm, vim, vpm), m_linear_solver, x)) return ERROR_LINEAR_SOLVER;
    internal::write_positions(tm, vim, x, spm);
    return OK;
  }

private:
  Linear_solver m_linear_solver;
};

} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_STEREOGRAPHIC_INITIALIZER_H
