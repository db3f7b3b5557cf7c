// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_STEREOGRAPHIC_INITIALIZER_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_STEREOGRAPHIC_INITIALIZER_H

/// \file Stereographic_initializer.h

#include <CGAL/Surface_mesh_spherical_parameterization/Error_code.h>
#include <CGAL/Surface_mesh_spherical_parameterization/internal/Spherical_system.h>
#include <CGAL/Surface_mesh_spherical_parameterization/internal/planar_tutte.h>

#include <CGAL/Default.h>
#include <CGAL/Eigen_solver_traits.h>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <vector>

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
    typedef typename boost::property_traits<VertexSphereMap>::value_type Point;
    const internal::Spherical_system s = internal::make_spherical_system(tm, vim, wm);

    std::size_t cut = 0;
    double best = -1;
    std::vector<Eigen::Vector3d> pos(s.n);
    for(auto v : vertices(tm)) pos[get(vim, v)] = to_eigen(get(vpm, v));
    for(std::size_t f = 0; f < s.faces.size(); ++f)
    {
      const auto& t = s.faces[f];
      const double area = (pos[t[1]] - pos[t[0]]).cross(pos[t[2]] - pos[t[0]]).norm();
      if(area > best) { best = area; cut = f; }
    }

    // Planar Tutte map: boundary = the cut face on the unit circle, counter-clockwise.
    std::vector<char> fixed(s.n, 0);
    std::vector<Eigen::Vector2d> uv(s.n, Eigen::Vector2d::Zero());
    for(int k = 0; k < 3; ++k)
    {
      const double angle = 3.14159265358979323846 * (0.5 + 2. * k / 3.);
      uv[s.faces[cut][k]] = Eigen::Vector2d(std::cos(angle), std::sin(angle));
      fixed[s.faces[cut][k]] = 1;
    }
    if(!internal::planar_tutte(s, fixed, uv, m_linear_solver)) return ERROR_LINEAR_SOLVER;

    // Scale so that the median interior vertex lands on the equator, and the cut face (on the
    // unit circle) strictly in the northern hemisphere.
    std::vector<double> radius;
    for(std::size_t i = 0; i < s.n; ++i)
      if(!fixed[i]) radius.push_back(uv[i].norm());
    double scale = 2;
    if(!radius.empty())
    {
      std::nth_element(radius.begin(), radius.begin() + radius.size() / 2, radius.end());
      const double median = radius[radius.size() / 2];
      if(median > 1e-9) scale = (std::max)(scale, 1. / median);  // a centre vertex has radius ~1e-16
    }
    internal::Positions x(s.n);
    for(std::size_t i = 0; i < s.n; ++i)
    {
      const Eigen::Vector2d q = scale * uv[i];
      const double r2 = q.squaredNorm();
      x[i] = Eigen::Vector3d(2 * q[0], 2 * q[1], r2 - 1) / (1 + r2);
      if(!x[i].allFinite()) return ERROR_LINEAR_SOLVER;
    }
    if(2 * internal::non_positive_faces(s, x) > s.faces.size())
      for(auto& p : x) p[2] = -p[2];
    internal::write_positions(tm, vim, x, spm);
    return OK;
  }

private:
  template <typename P>
  static Eigen::Vector3d to_eigen(const P& p)
  {
    return Eigen::Vector3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }

  Linear_solver m_linear_solver;
};

} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_STEREOGRAPHIC_INITIALIZER_H
