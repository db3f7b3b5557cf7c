// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_STEREOGRAPHIC_MAP_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_STEREOGRAPHIC_MAP_H

#include <CGAL/Surface_mesh_spherical_parameterization/internal/Spherical_system.h>
#include <CGAL/Surface_mesh_spherical_parameterization/internal/planar_tutte.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {
namespace internal {

// The map of Stereographic_initializer for the system `s` of the mesh at `mesh`: the planar
// Tutte map of the mesh without its largest face, lifted by inverse stereographic projection.
// Returns false if the linear solver failed or a point is not finite.
template <typename LinearSolver>
bool stereographic_map(const Spherical_system& s, const Positions& mesh, LinearSolver& solver, Positions& x)
{
  std::size_t cut = 0;
  double best = -1;
  for(std::size_t f = 0; f < s.faces.size(); ++f)
  {
    const auto& t = s.faces[f];
    const double area = (mesh[t[1]] - mesh[t[0]]).cross(mesh[t[2]] - mesh[t[0]]).norm();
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
  if(!planar_tutte(s, fixed, uv, solver)) return false;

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
  x.resize(s.n);
  for(std::size_t i = 0; i < s.n; ++i)
  {
    const Eigen::Vector2d q = scale * uv[i];
    const double r2 = q.squaredNorm();
    x[i] = Eigen::Vector3d(2 * q[0], 2 * q[1], r2 - 1) / (1 + r2);
    if(!x[i].allFinite()) return false;
  }
  if(2 * non_positive_faces(s, x) > s.faces.size())
    for(auto& p : x) p[2] = -p[2];
  return true;
}

} // namespace internal
} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_STEREOGRAPHIC_MAP_H
