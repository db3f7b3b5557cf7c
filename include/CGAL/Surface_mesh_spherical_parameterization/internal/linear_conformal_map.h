// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_LINEAR_CONFORMAL_MAP_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_LINEAR_CONFORMAL_MAP_H

#include <CGAL/Surface_mesh_spherical_parameterization/internal/Spherical_system.h>
#include <CGAL/Surface_mesh_spherical_parameterization/internal/stereographic_map.h>
#include <CGAL/Surface_mesh_spherical_parameterization/weights.h>

#include <CGAL/Eigen_solver_traits.h>
#include <Eigen/SparseCholesky>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/function_property_map.hpp>

#include <algorithm>
#include <array>
#include <vector>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {
namespace internal {

// The share of the mesh's area each vertex stands for: a third of that of its faces.
inline std::vector<double> vertex_areas(const Positions& mesh, const std::vector<std::array<std::size_t, 3>>& faces)
{
  std::vector<double> area(mesh.size(), 0.);
  for(const auto& f : faces)
  {
    const double third = (mesh[f[1]] - mesh[f[0]]).cross(mesh[f[2]] - mesh[f[0]]).norm() / 6;
    for(std::size_t v : f) area[v] += third;
  }
  return area;
}

// Moves the map `x` by Moebius transformations of the sphere, which keep its angles, until the
// centre of the vertices' areas `area` is near the origin: of the conformal maps of a mesh,
// the one with its area spread evenly. Each round goes half of the way to the origin: the
// whole way overshoots where the area is concentrated.
inline void center_by_moebius(const std::vector<double>& area, Positions& x)
{
  constexpr int max_rounds = 100;
  constexpr double tolerance = 1e-4;  // the conformal energy's area term does the rest
  double total = 0;
  for(double a : area) total += a;
  for(int round = 0; round < max_rounds; ++round)
  {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for(std::size_t i = 0; i < x.size(); ++i) centre += area[i] * x[i];
    centre /= total;
    if(!(centre.norm() >= tolerance)) return;
    const Eigen::Vector3d a = 0.5 * centre;
    for(Eigen::Vector3d& p : x)  // the isometry of the ball that takes a to the origin
    {
      const Eigen::Vector3d d = p - a;
      p = ((1 - a.squaredNorm()) * d - d.squaredNorm() * a).normalized();
    }
  }
}

// The start of Conformal_optimizer::build(): the stereographic map with cotangent weights
// (floored as by compute_edge_weights()), which is the first step of Choi, Lam and Lui's fast
// spherical conformal map, centred by center_by_moebius() where that keeps every face positive.
// Returns false if the linear solve failed or a face of the map is not positive (exact test).
template <typename TriangleMesh, typename VertexIndexMap, typename VertexPointMap>
bool linear_conformal_map(const TriangleMesh& tm, VertexIndexMap vim, VertexPointMap vpm, const Positions& mesh,
                          bool parallel, Positions& x)
{
  typedef typename boost::graph_traits<TriangleMesh>::edge_descriptor edge_descriptor;
  double sum = 0;
  std::size_t positive = 0;
  for(auto e : edges(tm))
  {
    const double w = Cotangent_weights()(halfedge(e, tm), tm, vpm);
    if(w > 0) { sum += w; ++positive; }
  }
  if(positive == 0) return false;
  const double floor = weight_floor_ratio * sum / double(positive);
  auto weight = [&](edge_descriptor e) { return (std::max)(floor, Cotangent_weights()(halfedge(e, tm), tm, vpm)); };
  const Spherical_system s = make_spherical_system(tm, vim, boost::make_function_property_map<edge_descriptor>(weight));
  CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<CGAL::Eigen_sparse_matrix<double>::EigenType> > solver;
  if(!stereographic_map(s, mesh, solver, x) || !all_faces_positive(s.faces, x, parallel)) return false;
  Positions centred = x;
  center_by_moebius(vertex_areas(mesh, s.faces), centred);
  if(all_faces_positive(s.faces, centred, parallel)) x = std::move(centred);
  return true;
}

} // namespace internal
} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_LINEAR_CONFORMAL_MAP_H
