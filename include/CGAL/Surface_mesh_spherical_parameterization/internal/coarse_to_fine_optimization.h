// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_COARSE_TO_FINE_OPTIMIZATION_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_COARSE_TO_FINE_OPTIMIZATION_H

#include <CGAL/Surface_mesh_spherical_parameterization/Optimization_report.h>
#include <CGAL/Surface_mesh_spherical_parameterization/internal/Collapse_hierarchy.h>
#include <CGAL/Surface_mesh_spherical_parameterization/internal/reinsertion.h>
#include <CGAL/Surface_mesh_spherical_parameterization/internal/sphere_map_newton.h>

#include <chrono>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {
namespace internal {

struct Coarse_to_fine_counts
{
  std::size_t levels = 0;            // levels optimized, the input mesh included
  std::size_t level_iterations = 0;  // Newton steps on the levels below the input mesh
  std::size_t iterations = 0;        // Newton steps on the input mesh
  bool solver_failed = false;
  std::vector<Optimization_level_report> profile;  // every level, coarse to fine
};

// Per face of the level system `s`, the sum over its corners of the corner's lumped area
// divided by its degree.
inline std::vector<double> level_face_areas(const Spherical_system& s, const std::vector<Collapse_hierarchy::Index>& level_vertices,
                                            const std::vector<double>& lumped)
{
  std::vector<double> area(s.faces.size(), 0.);
  for(std::size_t f = 0; f < s.faces.size(); ++f)
    for(std::size_t i : s.faces[f]) area[f] += lumped[level_vertices[i]] / double(s.offset[i + 1] - s.offset[i]);
  return area;
}

// The area each vertex stands for on the input mesh: its third of the faces around it (before
// the hierarchy is simplified, while every ring is the input's).
inline std::vector<double> vertex_areas(const Collapse_hierarchy& hierarchy, const Positions& mesh)
{
  typedef Collapse_hierarchy::Index Index;
  std::vector<double> lumped(mesh.size(), 0.);
  for(std::size_t v = 0; v < mesh.size(); ++v)
  {
    const auto& ring = hierarchy.ring(Index(v));
    for(std::size_t k = 0; k < ring.size(); ++k)
    {
      const Eigen::Vector3d& a = mesh[ring[k].vertex];
      const Eigen::Vector3d& b = mesh[ring[k + 1 < ring.size() ? k + 1 : 0].vertex];
      lumped[v] += (a - mesh[v]).cross(b - mesh[v]).norm() / 6;
    }
  }
  return lumped;
}

// The distortion problem of a level: on the input mesh its triangles in 3D; below it, each face
// stands for a share of its corners' lumped areas, not for its triangle in 3D (which may be a
// sliver across the shape). False if the triangles have no area.
inline bool level_problem(bool finest, const Spherical_system& s, const std::vector<Collapse_hierarchy::Index>& level_vertices,
                          const Positions& mesh, const std::vector<double>& lumped, Distortion_problem& problem)
{
  if(!finest) return make_equilateral_problem(s.faces, level_face_areas(s, level_vertices, lumped), problem);
  Positions level_mesh(s.n);
  for(std::size_t i = 0; i < s.n; ++i) level_mesh[i] = mesh[level_vertices[i]];
  return make_distortion_problem(level_mesh, s.faces, problem);
}

// Builds a map of the mesh (`rings`, the input positions `mesh`) coarse to fine on its collapse
// hierarchy, lowering `level_energy` on every level that has grown by `growth` and `energy` on
// the input mesh (the levels are area-balanced whatever the final energy: on the levels'
// stand-in triangles, the symmetric Dirichlet energy lets protrusions collapse between levels):
// the map of each level is optimized while the level is coarse, so that long protrusions are
// never squeezed (the nullspace map of a tube shrinks exponentially with its length). A level
// whose coarse triangles have no area in 3D (points of the input on a line) is not optimized.
// Returns false if the build stopped before the input mesh (`stop(level vertices, steps,
// energy)`, asked between the levels and the Newton steps); x then holds no map.
// With `parallel`, the Newton steps loop over the faces on several threads (Sphere_map_newton).
template <typename LinearSolver, typename Energy, typename Stop>
bool optimize_coarse_to_fine(std::vector<Collapse_hierarchy::Ring> rings, const Positions& mesh,
                             const Energy& energy, const Area_terms& level_energy, double growth, std::size_t level_iterations,
                             std::size_t max_iterations, double relative_tolerance, double level_tolerance,
                             LinearSolver& solver, bool parallel,
                             Positions& x, Coarse_to_fine_counts& counts, Stop stop)
{
  typedef Collapse_hierarchy::Index Index;
  typedef typename Sphere_map_newton<LinearSolver>::Result Newton_result;
  const std::size_t n = rings.size();
  Collapse_hierarchy hierarchy(std::move(rings));
  // The area each vertex of a level stands for: its own, plus that of the vertices collapsed
  // into it (given back as they are re-inserted).
  std::vector<double> lumped = vertex_areas(hierarchy, mesh);
  if(n < 4 || !hierarchy.simplify()) return false;
  for(std::size_t rec = 0; rec < n - 4; ++rec)
    lumped[hierarchy.removed_ring_begin(rec)->vertex] += lumped[hierarchy.removed_vertex(rec)];
  std::vector<Index> level_vertices, level_index;
  Spherical_system s = hierarchy.system(level_vertices, level_index);
  x.assign(n, Eigen::Vector3d::Zero());
  const Positions tetrahedron = regular_tetrahedron(s);
  for(std::size_t i = 0; i < 4; ++i) x[level_vertices[i]] = tetrahedron[i];
  std::size_t solved = 4;
  // From the tetrahedron (k = number of rounds, nothing to undo: optimized if it is the input).
  const std::size_t rounds = hierarchy.number_of_rounds();
  for(std::size_t k = rounds + 1; k-- > 0;)
  {
    if(stop(s.n, 0, std::numeric_limits<double>::infinity())) return false;
    const auto level_start = std::chrono::steady_clock::now();
    std::pair<std::size_t, std::size_t> records(0, 0);
    if(k < rounds)
    {
      undo_round(hierarchy, k, x);  // a vertex left with faces not positive is moved below; the result is certified
      records = hierarchy.round_records(k);
    }
    for(std::size_t rec = records.second; rec-- > records.first;)
      lumped[hierarchy.removed_ring_begin(rec)->vertex] -= lumped[hierarchy.removed_vertex(rec)];
    const bool finest = k == 0;
    s = hierarchy.system(level_vertices, level_index);
    Positions xl(s.n);
    for(std::size_t i = 0; i < s.n; ++i) xl[i] = x[level_vertices[i]];
    Distortion_problem problem;
    if(!level_problem(finest, s, level_vertices, mesh, lumped, problem))
    {
      counts.profile.push_back(Optimization_level_report{s.n, 0, std::numeric_limits<double>::infinity(), 0.});
      continue;
    }
    Sphere_map_newton<LinearSolver> newton(problem, s.n, solver, parallel);
    // Every round, the re-inserted vertices move off the spots where they were placed (beside
    // the vertex they were collapsed into, with faces of almost no area), so that the next
    // round has room to insert.
    std::vector<std::size_t> inserted;
    for(std::size_t rec = records.first; rec < records.second; ++rec)
      inserted.push_back(level_index[hierarchy.removed_vertex(rec)]);
    auto level_stop = [&stop, &s](std::size_t steps, double e) { return stop(s.n, steps, e); };
    const bool optimized = finest || double(s.n) >= growth * double(solved);
    Newton_result r;
    if(finest)
    {
      newton.local_sweeps(energy, xl, inserted, 2);
      r = newton.run(energy, xl, max_iterations, relative_tolerance, level_stop);
    }
    else
    {
      newton.local_sweeps(level_energy, xl, inserted, 2);
      if(optimized) r = newton.run(level_energy, xl, level_iterations, level_tolerance, level_stop);
    }
    Optimization_level_report level;
    level.vertices = s.n;
    if(optimized)
    {
      solved = s.n;
      (finest ? counts.iterations : counts.level_iterations) += r.iterations;
      counts.solver_failed = counts.solver_failed || r.solver_failed;
      ++counts.levels;
      level.iterations = r.iterations;
      level.energy = r.energy;
    }
    for(std::size_t i = 0; i < s.n; ++i) x[level_vertices[i]] = xl[i];
    level.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - level_start).count();
    counts.profile.push_back(level);
  }
  return true;
}

} // namespace internal
} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_COARSE_TO_FINE_OPTIMIZATION_H
