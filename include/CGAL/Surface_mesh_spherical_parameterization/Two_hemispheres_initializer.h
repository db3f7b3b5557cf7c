// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_TWO_HEMISPHERES_INITIALIZER_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_TWO_HEMISPHERES_INITIALIZER_H

/// \file Two_hemispheres_initializer.h

#include <CGAL/Surface_mesh_spherical_parameterization/Error_code.h>
#include <CGAL/Surface_mesh_spherical_parameterization/internal/Spherical_system.h>
#include <CGAL/Surface_mesh_spherical_parameterization/internal/planar_tutte.h>
#include <CGAL/Surface_mesh_spherical_parameterization/internal/two_hemispheres_cut.h>

#include <CGAL/Default.h>
#include <CGAL/Eigen_solver_traits.h>
#include <Eigen/SparseCholesky>

#include <cmath>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {

/// \ingroup PkgSphericalParameterizationInitializers
/// \brief the paper's second baseline: the mesh is cut along a cycle of edges into two disks,
/// each disk is mapped onto the unit disk by a Tutte (Floater) map with the cycle on the unit
/// circle, and the two disks are lifted onto the northern and the southern hemisphere by
/// inverse stereographic projection, so that the cycle lies on the equator.
///
/// <b>The cut</b> is a set of vertices that induces a simple cycle: every cut vertex has
/// exactly two neighbours on the cut (no edge is a chord of the cycle: a chord lies on the
/// equator, and of its two faces, both on the same side, one would be inverted), and both
/// sides have a vertex off the cut. Cut vertices are given by their indices in the vertex
/// index map (for `CGAL::Surface_mesh`, `v.idx()`), in any order. Without a user-given cut,
/// the cut is chosen <b>automatically</b>: let the axis be the eigenvector of the largest
/// eigenvalue of the covariance matrix of the vertex positions; a disk of faces is grown from
/// the face whose centroid is lowest along the axis, adding the adjacent faces in increasing
/// order of their centroid along the axis and only when the disk's boundary stays a simple
/// cycle, until twice the number of interior vertices of the disk plus the number of its
/// boundary vertices reaches the number of vertices. Then, while the boundary has a chord, the
/// smaller side (in faces) of the chord is moved to the other side. The cut is the boundary
/// of the disk; it separates the low and the high halves of the mesh along its principal axis.
///
/// <b>The embedding</b>: the loop vertices are placed on the unit circle, counter-clockwise
/// with the north side (the faces left of the loop, in the order of `cut_loop()`) on the left,
/// at angles proportional to the 3D arc length along the loop, on the same circle for both
/// sides. Every other vertex is the weighted average of its neighbours (one sparse symmetric
/// positive definite solve for both sides, with two right-hand sides; positive weights give a
/// planar map of each disk without fold-over by Floater's theorem). A point q of the north
/// disk goes to (2q, 1 - |q|^2) / (1 + |q|^2), of the south disk to (2q, |q|^2 - 1) / (1 + |q|^2):
/// the south disk is mirrored, so that the faces of both sides are positively oriented.
/// Loop vertices get exactly (cos t, sin t, 0). A face stays positively oriented (as a flat
/// triangle seen from the center of the sphere) exactly when the power of the center of the
/// disk with respect to the circumcircle of its planar image is greater than -1: long thin
/// planar triangles can break this, and the exact certificate decides.
///
/// \tparam SparseLinearAlgebraTraits_d a model of `SparseLinearAlgebraWithFactorTraits_d` for a
///         symmetric positive definite system; `%Default` is
///         `CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<...>>`
///
/// \cgalModels `SphericalInitializer`
template <typename SparseLinearAlgebraTraits_d = CGAL::Default>
class Two_hemispheres_initializer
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

  /// creates an initializer that chooses the cut automatically.
  explicit Two_hemispheres_initializer(const Linear_solver& linear_solver = Linear_solver())
    : m_linear_solver(linear_solver)
  {}

  /// creates an initializer that cuts along the given vertices (indices of the vertex index
  /// map, any order); an empty vector means the automatic cut.
  explicit Two_hemispheres_initializer(const std::vector<std::size_t>& cut_vertices,
                                       const Linear_solver& linear_solver = Linear_solver())
    : m_cut(cut_vertices), m_linear_solver(linear_solver)
  {}

  /// sets the cut vertices (indices of the vertex index map, any order); empty means automatic.
  void set_cut_vertices(const std::vector<std::size_t>& cut_vertices) { m_cut = cut_vertices; }

  /// returns the user-given cut vertices (empty for the automatic cut).
  const std::vector<std::size_t>& cut_vertices() const { return m_cut; }

  /// returns the cut used by the last successful call of `initialize()`, as vertex indices in
  /// cycle order, the north side on the left.
  const std::vector<std::size_t>& cut_loop() const { return m_loop; }

  /// returns why the last call of `initialize()` failed (empty after a success).
  const std::string& message() const { return m_message; }

  /// writes the initial embedding into `spm`.
  ///
  /// \tparam TriangleMesh a model of `FaceListGraph` and `EdgeListGraph`
  /// \tparam VertexIndexMap a model of `ReadablePropertyMap` from vertices to indices 0..n-1
  /// \tparam VertexPointMap a model of `ReadablePropertyMap` from vertices to points
  /// \tparam EdgeWeightMap a model of `ReadablePropertyMap` from edges to positive `double`
  /// \tparam VertexSphereMap a model of `WritablePropertyMap` from vertices to `Point_3`
  /// \return `OK`; `ERROR_INVALID_PARAMETER` if the mesh has a boundary, if the cut is not valid (an index out of range,
  /// not a single chordless cycle, a side without a vertex off the cut) or no valid automatic
  /// cut was found (for example on a tetrahedron), with the reason in `message()`; or
  /// `ERROR_LINEAR_SOLVER`. `spm` is written only on success.
  template <typename TriangleMesh, typename VertexIndexMap, typename VertexPointMap,
            typename EdgeWeightMap, typename VertexSphereMap>
  Error_code initialize(const TriangleMesh& tm, VertexIndexMap vim, VertexPointMap vpm,
                        EdgeWeightMap wm, VertexSphereMap spm)
  {
    typedef typename boost::property_traits<VertexSphereMap>::value_type Point;
    m_loop.clear();
    m_message.clear();
    const internal::Spherical_system s = internal::make_spherical_system(tm, vim, wm);
    const internal::Face_adjacency adjacency(s);
    if(!adjacency.closed || s.faces.empty())
      return fail("the mesh is not a closed triangle mesh (see validate_triangle_mesh())");
    internal::Positions pos = internal::read_positions(tm, vim, vpm);

    std::vector<char> on_cut(s.n, 0);
    if(m_cut.empty())
      on_cut = internal::automatic_cut(s, adjacency, pos);
    else
      for(std::size_t v : m_cut)
      {
        if(v >= s.n || on_cut[v])
          return fail(v >= s.n ? "cut vertex index " + std::to_string(v) + " is out of range (the mesh has "
                                   + std::to_string(s.n) + " vertices)"
                               : "cut vertex " + std::to_string(v) + " is given twice");
        on_cut[v] = 1;
      }
    const internal::Cut_sides cut = internal::order_cut(s, adjacency, on_cut);
    if(!cut.error.empty())
      return fail((m_cut.empty() ? "no valid automatic cut: " : "invalid cut: ") + cut.error);

    std::vector<Eigen::Vector2d> uv(s.n, Eigen::Vector2d::Zero());
    arc_length_circle(cut.loop, pos, uv);
    // Both disks at once: the off-cut vertices of the two sides share no edge.
    if(!internal::planar_tutte(s, on_cut, uv, m_linear_solver)) return ERROR_LINEAR_SOLVER;

    for(auto v : vertices(tm))
    {
      const std::size_t i = get(vim, v);
      const double r2 = uv[i].squaredNorm();
      Eigen::Vector3d x(uv[i][0], uv[i][1], 0.);  // on the loop: exactly on the equator
      if(cut.side[i] != 0) x = Eigen::Vector3d(2 * uv[i][0], 2 * uv[i][1], cut.side[i] * (1 - r2)) / (1 + r2);
      if(!x.allFinite()) return ERROR_LINEAR_SOLVER;
      put(spm, v, Point(x[0], x[1], x[2]));
    }
    m_loop = cut.loop;
    return OK;
  }

private:
  Error_code fail(const std::string& message)
  {
    m_message = message;
    return ERROR_INVALID_PARAMETER;
  }

  // Loop vertices on the unit circle, counter-clockwise, at angles proportional to arc length.
  static void arc_length_circle(const std::vector<std::size_t>& loop, const internal::Positions& pos,
                                std::vector<Eigen::Vector2d>& uv)
  {
    const std::size_t k = loop.size();
    std::vector<double> length(k + 1, 0.);
    for(std::size_t i = 0; i < k; ++i) length[i + 1] = length[i] + (pos[loop[(i + 1) % k]] - pos[loop[i]]).norm();
    const double two_pi = 2 * 3.14159265358979323846;
    for(std::size_t i = 0; i < k; ++i)
    {
      // Uniform spacing if the loop has no length (validation rejects such meshes anyway).
      const double t = length[k] > 0 ? two_pi * length[i] / length[k] : two_pi * double(i) / double(k);
      uv[loop[i]] = Eigen::Vector2d(std::cos(t), std::sin(t));
    }
  }

  std::vector<std::size_t> m_cut;
  std::vector<std::size_t> m_loop;
  std::string m_message;
  Linear_solver m_linear_solver;
};

} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_TWO_HEMISPHERES_INITIALIZER_H
