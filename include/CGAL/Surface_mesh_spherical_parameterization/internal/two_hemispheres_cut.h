// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_TWO_HEMISPHERES_CUT_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_TWO_HEMISPHERES_CUT_H

// The cut of Two_hemispheres_initializer: a cycle of vertices that no edge crosses as a chord,
// found automatically or checked when given, and the two sides it separates. Index based
// (vertex indices and the face triples of Spherical_system), so any graph type works.

#include <CGAL/Surface_mesh_spherical_parameterization/internal/Spherical_system.h>

#include <Eigen/Eigenvalues>

#include <cstdint>
#include <functional>
#include <queue>
#include <string>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {
namespace internal {

// adjacent[f][k]: the face across the edge (t[k], t[k+1]) of face f.
struct Face_adjacency
{
  std::vector<std::array<std::size_t, 3>> adjacent;
  std::unordered_map<std::uint64_t, std::size_t> left;  // directed edge a -> b: the face that contains it
  std::size_t n = 0;
  bool closed = true;  // every directed edge has its opposite (false: the mesh has a boundary)

  explicit Face_adjacency(const Spherical_system& s) : adjacent(s.faces.size()), n(s.n)
  {
    left.reserve(3 * s.faces.size());
    for(std::size_t f = 0; f < s.faces.size(); ++f)
      for(int k = 0; k < 3; ++k) left[key(s.faces[f][k], s.faces[f][(k + 1) % 3])] = f;
    for(std::size_t f = 0; f < s.faces.size(); ++f)
      for(int k = 0; k < 3; ++k)
      {
        const auto it = left.find(key(s.faces[f][(k + 1) % 3], s.faces[f][k]));
        closed = closed && it != left.end();
        adjacent[f][k] = it != left.end() ? it->second : f;
      }
  }
  std::uint64_t key(std::size_t a, std::size_t b) const { return std::uint64_t(a) * n + b; }
  std::size_t face_left_of(std::size_t a, std::size_t b) const { return left.at(key(a, b)); }
};

// Flood fill over the faces with region[f] == value, not crossing edges with both ends marked in `wall`.
inline std::vector<char> flood(const Spherical_system& s, const Face_adjacency& adj, std::size_t seed,
                               const std::vector<char>& region, char value, const std::vector<char>& wall,
                               std::size_t wall_a, std::size_t wall_b)
{
  std::vector<char> reached(s.faces.size(), 0);
  std::vector<std::size_t> stack(1, seed);
  reached[seed] = 1;
  while(!stack.empty())
  {
    const std::size_t f = stack.back();
    stack.pop_back();
    for(int k = 0; k < 3; ++k)
    {
      const std::size_t a = s.faces[f][k], b = s.faces[f][(k + 1) % 3], g = adj.adjacent[f][k];
      const bool crosses_wall = wall.empty() ? ((a == wall_a && b == wall_b) || (a == wall_b && b == wall_a))
                                             : (wall[a] && wall[b]);
      if(crosses_wall || reached[g] || region[g] != value) continue;
      reached[g] = 1;
      stack.push_back(g);
    }
  }
  return reached;
}

// Result of order_cut(): the loop in order, with the side `north` on its left.
struct Cut_sides
{
  std::vector<std::size_t> loop;
  std::vector<int> side;  // +1 north, -1 south, 0 on the loop
  std::string error;      // empty on success
};

// Checks that the marked vertices induce one simple cycle (every one has exactly two marked
// neighbours, so no edge is a chord) with vertices off the cycle on both sides, and orders it.
inline Cut_sides order_cut(const Spherical_system& s, const Face_adjacency& adj, const std::vector<char>& on_cut)
{
  Cut_sides c;
  std::size_t first = s.n, count = 0;
  for(std::size_t i = 0; i < s.n; ++i)
  {
    if(!on_cut[i]) continue;
    ++count;
    if(first == s.n) first = i;
    std::size_t marked = 0;
    for(std::size_t k = s.offset[i]; k < s.offset[i + 1]; ++k) marked += on_cut[s.neighbor[k]] ? 1 : 0;
    if(marked != 2)
    {
      c.error = "cut vertex " + std::to_string(i) + " has " + std::to_string(marked)
                + " neighbours on the cut; the cut vertices must induce a simple cycle (2 each, no chord)";
      return c;
    }
  }
  if(count < 3) { c.error = "the cut has " + std::to_string(count) + " vertices; a cycle needs at least 3"; return c; }

  // Walk the cycle.
  std::size_t previous = s.n, current = first;
  do
  {
    c.loop.push_back(current);
    std::size_t next = s.n;
    for(std::size_t k = s.offset[current]; k < s.offset[current + 1]; ++k)
      if(on_cut[s.neighbor[k]] && s.neighbor[k] != previous) { next = s.neighbor[k]; break; }
    previous = current;
    current = next;
  } while(current != first && c.loop.size() <= count);
  if(c.loop.size() != count)
  {
    c.error = "the cut vertices form several cycles (one has " + std::to_string(c.loop.size()) + " of the "
              + std::to_string(count) + " vertices)";
    c.loop.clear();
    return c;
  }

  // North: the faces reached from the left of loop[0] -> loop[1] without crossing the loop.
  const std::vector<char> all(s.faces.size(), 1);
  const std::vector<char> north = flood(s, adj, adj.face_left_of(c.loop[0], c.loop[1]), all, 1, on_cut, 0, 0);
  c.side.assign(s.n, 0);
  std::size_t north_count = 0, south_count = 0;
  for(std::size_t f = 0; f < s.faces.size(); ++f)
    for(std::size_t v : s.faces[f])
      if(!on_cut[v]) c.side[v] = north[f] ? 1 : -1;
  for(std::size_t f = 0; f < s.faces.size(); ++f)
    for(std::size_t v : s.faces[f])
      if(!on_cut[v] && c.side[v] != (north[f] ? 1 : -1)) { c.error = "the cut does not separate the mesh"; return c; }
  for(std::size_t i = 0; i + 1 <= c.loop.size(); ++i)
    if(!north[adj.face_left_of(c.loop[i], c.loop[(i + 1) % c.loop.size()])])
    { c.error = "the cut does not separate the mesh"; return c; }
  for(int v : c.side) { north_count += v > 0; south_count += v < 0; }
  if(north_count == 0 || south_count == 0)
  {
    c.error = "one side of the cut has no vertex off the cut (a cycle around a single face)";
    return c;
  }
  return c;
}

// Per face, the height of its centroid along the principal axis of the vertex positions (times
// 3, from their centroid); `lowest` gets the face of least height.
inline std::vector<double> axis_heights(const Spherical_system& s, const Positions& p, std::size_t& lowest)
{
  const std::size_t nf = s.faces.size();
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for(const auto& q : p) centroid += q;
  centroid /= double(s.n);
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for(const auto& q : p) covariance += (q - centroid) * (q - centroid).transpose();
  const Eigen::Vector3d axis = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(covariance).eigenvectors().col(2);
  std::vector<double> key(nf);
  lowest = 0;
  for(std::size_t f = 0; f < nf; ++f)
  {
    key[f] = axis.dot(p[s.faces[f][0]] + p[s.faces[f][1]] + p[s.faces[f][2]] - 3 * centroid);
    if(key[f] < key[lowest]) lowest = f;
  }
  return key;
}

// A disk of faces grown from `seed` in the order of `key`, keeping its boundary a simple cycle,
// until about half of the vertices are inside; the faces' marks.
inline std::vector<char> grow_disk(const Spherical_system& s, const Face_adjacency& adj, const std::vector<double>& key,
                                   std::size_t seed, const std::vector<std::size_t>& valence)
{
  std::vector<std::size_t> in_disk(s.n, 0);
  std::vector<char> inside(s.faces.size(), 0);
  std::size_t interior = 0, boundary = 0;
  auto add = [&](std::size_t f) {
    inside[f] = 1;
    for(std::size_t v : s.faces[f])
    {
      if(in_disk[v]++ == 0) ++boundary;
      if(in_disk[v] == valence[v]) { --boundary; ++interior; }
    }
  };
  typedef std::pair<double, std::size_t> Entry;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  queue.push(Entry(key[seed], seed));
  while(!queue.empty() && 2 * interior + boundary < s.n)
  {
    const std::size_t f = queue.top().second;
    queue.pop();
    if(inside[f]) continue;
    int shared = 0, opposite = -1;
    for(int k = 0; k < 3; ++k)
      if(inside[adj.adjacent[f][k]]) { ++shared; opposite = (k + 2) % 3; }
    // One shared edge: the opposite corner must be new, else the boundary would pinch there.
    // Two: the corner between them becomes interior. Three would close the sphere.
    const bool admissible = (shared == 0 && interior + boundary == 0) || shared == 2
                            || (shared == 1 && in_disk[s.faces[f][opposite]] == 0);
    if(!admissible) continue;
    add(f);
    for(int k = 0; k < 3; ++k)
      if(!inside[adj.adjacent[f][k]]) queue.push(Entry(key[adj.adjacent[f][k]], adj.adjacent[f][k]));
  }
  return inside;
}

// Removes the chords of the disk `inside` until none is left (each step turns one chord into a
// boundary edge and creates no new one): the smaller piece cut off by an inner chord leaves the
// disk, the smaller piece cut off by an outer chord joins it. Returns the marks of the boundary
// vertices.
inline std::vector<char> remove_chords(const Spherical_system& s, const Face_adjacency& adj, std::vector<char>& inside,
                                       const std::vector<std::size_t>& valence)
{
  const std::size_t nf = s.faces.size();
  std::vector<std::size_t> in_disk(s.n, 0);
  std::vector<char> on_cut(s.n, 0);
  const std::vector<char> no_wall;
  for(bool changed = true; changed;)
  {
    changed = false;
    std::fill(in_disk.begin(), in_disk.end(), 0);
    for(std::size_t f = 0; f < nf; ++f) if(inside[f]) for(std::size_t v : s.faces[f]) ++in_disk[v];
    for(std::size_t v = 0; v < s.n; ++v) on_cut[v] = in_disk[v] > 0 && in_disk[v] < valence[v];
    for(std::size_t a = 0; a < s.n && !changed; ++a)
    {
      if(!on_cut[a]) continue;
      for(std::size_t k = s.offset[a]; k < s.offset[a + 1] && !changed; ++k)
      {
        const std::size_t b = s.neighbor[k];
        if(b < a || !on_cut[b]) continue;
        const std::size_t fl = adj.face_left_of(a, b), fr = adj.face_left_of(b, a);
        if(inside[fl] != inside[fr]) continue;  // a boundary edge
        const char value = inside[fl];
        const std::vector<char> piece = flood(s, adj, fl, inside, value, no_wall, a, b);
        if(piece[fr]) continue;  // not separating: cannot happen in a disk; order_cut() reports it
        std::size_t piece_size = 0, region_size = 0;
        for(std::size_t f = 0; f < nf; ++f) { piece_size += piece[f]; region_size += inside[f] == value; }
        const bool left_is_smaller = 2 * piece_size <= region_size;
        for(std::size_t f = 0; f < nf; ++f)
          if(inside[f] == value && bool(piece[f]) == left_is_smaller) inside[f] = !value;
        changed = true;
      }
    }
  }
  return on_cut;
}

// The automatic cut: a disk of faces grown from the lowest face along the principal axis of
// the vertex positions, without its chords. Returns the marks of the boundary vertices.
inline std::vector<char> automatic_cut(const Spherical_system& s, const Face_adjacency& adj, const Positions& p)
{
  std::size_t seed = 0;
  const std::vector<double> key = axis_heights(s, p, seed);
  std::vector<std::size_t> valence(s.n, 0);
  for(const auto& t : s.faces) for(std::size_t v : t) ++valence[v];
  std::vector<char> inside = grow_disk(s, adj, key, seed, valence);
  return remove_chords(s, adj, inside, valence);
}

} // namespace internal
} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_TWO_HEMISPHERES_CUT_H
