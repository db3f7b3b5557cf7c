// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_REINSERTION_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_REINSERTION_H

#include <CGAL/Surface_mesh_spherical_parameterization/internal/Collapse_hierarchy.h>
#include <CGAL/Surface_mesh_spherical_parameterization/internal/Spherical_system.h>

#include <cmath>
#include <cstddef>
#include <limits>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {
namespace internal {

// The regular tetrahedron on the four vertices of the simplified hierarchy's system `s`,
// reflected if its faces come out negative: the valid start of every coarse-to-fine build.
inline Positions regular_tetrahedron(const Spherical_system& s)
{
  const double c = 1. / std::sqrt(3.);
  const Eigen::Vector3d tet[4] = {{c, c, c}, {c, -c, -c}, {-c, c, -c}, {-c, -c, c}};
  Positions x(tet, tet + 4);
  if(!all_faces_positive(s, x))
    for(auto& p : x) p = -p;
  return x;
}

// The faces around v, with v at p, are all positive.
inline bool star_positive(const Collapse_hierarchy& h, Collapse_hierarchy::Index v, const Eigen::Vector3d& p,
                          const Positions& x)
{
  const auto& ring = h.ring(v);
  for(std::size_t k = 0; k < ring.size(); ++k)
    if(!is_positive(p, x[ring[k].vertex], x[ring[k + 1 < ring.size() ? k + 1 : 0].vertex]))
      return false;
  return true;
}

inline Eigen::Vector3d ring_average(const Collapse_hierarchy& h, Collapse_hierarchy::Index v, const Positions& x)
{
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for(const auto& e : h.ring(v)) sum += e.weight * x[e.vertex];
  return sum.normalized();
}

// Places a re-inserted vertex v (ring u, p_1, ..., p_m) so that its faces are positive:
// at the weighted average of its ring if possible, otherwise near u on the bisector of the
// wedge from p_1 to p_m, which the faces of u from p_1 to p_m fill; close enough to u,
// that point has positive faces. Returns false if no tried point has.
inline bool place(const Collapse_hierarchy& h, Collapse_hierarchy::Index v, Positions& x)
{
  const auto& ring = h.ring(v);
  const Eigen::Vector3d average = ring_average(h, v, x);
  if(average.allFinite() && star_positive(h, v, average, x)) { x[v] = average; return true; }
  const Eigen::Vector3d& u = x[ring[0].vertex];
  const Eigen::Vector3d d1 = x[ring[1].vertex] - u, dm = x[ring.back().vertex] - u;
  const Eigen::Vector3d e1 = (d1 - d1.dot(u) * u).normalized();
  const Eigen::Vector3d e2 = u.cross(e1);
  double sector = std::atan2(dm.dot(e2), dm.dot(e1));
  if(sector <= 0) sector += 2 * CGAL_PI;
  const Eigen::Vector3d bisector = std::cos(sector / 2) * e1 + std::sin(sector / 2) * e2;
  double step = std::numeric_limits<double>::infinity();
  for(std::size_t k = 1; k < ring.size(); ++k) step = (std::min)(step, (x[ring[k].vertex] - u).norm());
  step *= 0.5;
  for(int i = 0; i < 60 && step > 0; ++i, step *= 0.5)
  {
    const Eigen::Vector3d p = (u + step * bisector).normalized();
    if(star_positive(h, v, p, x)) { x[v] = p; return true; }
  }
  x[v] = (u + step * bisector).normalized();
  return false;
}

// Moves v toward the weighted average of its ring, as far as its faces stay positive.
inline void relax_vertex(const Collapse_hierarchy& h, Collapse_hierarchy::Index v, Positions& x)
{
  const Eigen::Vector3d target = ring_average(h, v, x);
  if(!target.allFinite()) return;
  for(double t = 1; t > 1. / 64; t *= 0.5)
  {
    const Eigen::Vector3d p = ((1 - t) * x[v] + t * target).normalized();
    if(star_positive(h, v, p, x)) { x[v] = p; return; }
  }
}

// Undoes the collapses of round k of `h`, placing each re-inserted vertex in `x` (indexed by
// input vertex) so that its faces are positive, then relaxing the re-inserted vertices twice.
// Returns the number of vertices for which no tried position kept the faces positive.
inline std::size_t undo_round(Collapse_hierarchy& h, std::size_t k, Positions& x)
{
  std::size_t failed = 0;
  const auto records = h.round_records(k);
  for(std::size_t rec = records.second; rec-- > records.first;)
  {
    h.undo(rec);
    failed += !place(h, h.removed_vertex(rec), x);
  }
  for(int pass = 0; pass < 2; ++pass)
    for(std::size_t rec = records.first; rec < records.second; ++rec) relax_vertex(h, h.removed_vertex(rec), x);
  return failed;
}

} // namespace internal
} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_REINSERTION_H
