// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_COLLAPSE_HIERARCHY_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_COLLAPSE_HIERARCHY_H

#include <CGAL/Surface_mesh_spherical_parameterization/internal/Spherical_system.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {
namespace internal {

// A sphere triangulation as counterclockwise rings of weighted neighbours, simplified by
// half-edge collapses down to the tetrahedron and refined again by undoing them.
//
// Collapsing v into its neighbour u (ring of v: u, p_1, ..., p_m counterclockwise) removes the
// faces (v, u, p_1) and (v, p_m, u) and gives the other faces of v to u; the new edges u p_k
// inherit the weights of v p_k. The link condition (u and v share exactly the neighbours p_1
// and p_m) keeps the result a sphere triangulation; every triangulation of the sphere but the
// tetrahedron has such an edge. Each round collapses an independent set of vertices, so the
// rounds are the levels of the hierarchy, each about 20-30% smaller than the one above.
class Collapse_hierarchy
{
public:
  typedef std::uint32_t Index;
  struct Entry { Index vertex; double weight; };
  typedef std::vector<Entry> Ring;

  // `rings[i]`: the neighbours of vertex i counterclockwise, seen from outside.
  explicit Collapse_hierarchy(std::vector<Ring> rings)
    : m_rings(std::move(rings)), m_active(m_rings.size(), 1), m_mark(m_rings.size(), 0),
      m_mark2(m_rings.size(), 0), m_active_count(m_rings.size())
  {}

  std::size_t number_of_rings() const { return m_rings.size(); }  // the vertices of the input mesh
  std::size_t number_of_vertices() const { return m_active_count; }
  std::size_t number_of_rounds() const { return m_round_end.size(); }
  const Ring& ring(Index v) const { return m_rings[v]; }

  // Collapses rounds of independent vertices until the tetrahedron is left; returns false if
  // a round could not collapse anything before that (not a sphere triangulation).
  bool simplify()
  {
    std::vector<Index> order;
    while(m_active_count > 4)
    {
      const std::size_t before = m_records.size();
      // Low degrees first: they give well-shaped coarse levels and cheap collapses.
      order.clear();
      for(Index v = 0; v < m_rings.size(); ++v)
        if(m_active[v]) order.push_back(v);
      std::stable_sort(order.begin(), order.end(),
                       [&](Index a, Index b) { return m_rings[a].size() < m_rings[b].size(); });
      ++m_stamp;
      for(Index v : order)
      {
        if(m_active_count <= 4) break;
        if(m_mark[v] == m_stamp) continue;
        if(!collapse_best(v)) continue;
        const std::size_t record = m_records.size() - 1;
        for(const Entry* e = removed_ring_begin(record); e != removed_ring_end(record); ++e)
          m_mark[e->vertex] = m_stamp;
      }
      if(m_records.size() == before) return false;
      m_round_end.push_back(m_records.size());
    }
    return true;
  }

  // The vertices collapsed in round `k` (0 = the first, finest round), in collapse order.
  std::pair<std::size_t, std::size_t> round_records(std::size_t k) const
  {
    return std::make_pair(k == 0 ? std::size_t(0) : m_round_end[k - 1], m_round_end[k]);
  }

  Index removed_vertex(std::size_t record) const { return m_removed[record]; }
  // The ring of the removed vertex when it was collapsed, starting with the vertex it went into.
  const Entry* removed_ring_begin(std::size_t record) const { return m_ring_store.data() + m_records[record]; }
  const Entry* removed_ring_end(std::size_t record) const
  {
    return m_ring_store.data() + (record + 1 < m_records.size() ? m_records[record + 1] : m_ring_store.size());
  }

  // Undoes collapse `record`; records must be undone in reverse order.
  void undo(std::size_t record)
  {
    const Index v = m_removed[record];
    const Entry* b = removed_ring_begin(record);
    const Entry* e = removed_ring_end(record);
    const std::size_t m = std::size_t(e - b) - 1;  // p_1 .. p_m are b[1] .. b[m]
    const Index u = b[0].vertex, p1 = b[1].vertex, pm = b[m].vertex;
    // u: the run p_1, ..., p_m becomes p_1, v, p_m.
    Ring& ru = m_rings[u];
    const std::size_t k = position(ru, p1);
    Ring restored;
    restored.reserve(ru.size() - (m - 2) + 1);
    for(std::size_t i = 0; i < ru.size(); ++i)
    {
      const std::size_t j = (k + i) % ru.size();
      if(i >= 1 && i <= m - 2) continue;  // p_2 .. p_{m-1}
      restored.push_back(ru[j]);
      if(i == 0) restored.push_back(Entry{v, b[0].weight});
    }
    ru.swap(restored);
    // p_1 gets v back just before u, p_m just after u; p_2 .. p_{m-1} see v again instead of u.
    Ring& r1 = m_rings[p1];
    r1.insert(r1.begin() + position(r1, u), Entry{v, b[1].weight});
    Ring& rm = m_rings[pm];
    rm.insert(rm.begin() + position(rm, u) + 1, Entry{v, b[m].weight});
    for(std::size_t i = 2; i < m; ++i)
    {
      Ring& r = m_rings[b[i].vertex];
      r[position(r, u)].vertex = v;
    }
    m_rings[v].assign(b, e);
    m_active[v] = 1;
    ++m_active_count;
  }

  // The current triangulation as a system: active vertices numbered by increasing index
  // (`level_index`), neighbours in ring order, weights scaled to mean 1.
  Spherical_system system(std::vector<Index>& level_vertices, std::vector<Index>& level_index) const
  {
    level_vertices.clear();
    level_index.assign(m_rings.size(), Index(-1));
    for(Index v = 0; v < m_rings.size(); ++v)
      if(m_active[v])
      {
        level_index[v] = Index(level_vertices.size());
        level_vertices.push_back(v);
      }
    Spherical_system s;
    s.n = level_vertices.size();
    s.offset.assign(s.n + 1, 0);
    for(std::size_t i = 0; i < s.n; ++i) s.offset[i + 1] = s.offset[i] + m_rings[level_vertices[i]].size();
    s.neighbor.resize(s.offset[s.n]);
    s.weight.resize(s.offset[s.n]);
    s.degree.assign(s.n, 0.);
    double sum = 0;
    for(std::size_t i = 0; i < s.n; ++i)
    {
      const Ring& r = m_rings[level_vertices[i]];
      for(std::size_t k = 0; k < r.size(); ++k)
      {
        s.neighbor[s.offset[i] + k] = level_index[r[k].vertex];
        s.weight[s.offset[i] + k] = r[k].weight;
        sum += r[k].weight;
      }
    }
    const double scale = s.neighbor.empty() ? 1. : double(s.neighbor.size()) / sum;
    for(std::size_t i = 0; i < s.n; ++i)
      for(std::size_t k = s.offset[i]; k < s.offset[i + 1]; ++k)
      {
        s.weight[k] *= scale;
        s.degree[i] += s.weight[k];
        const std::size_t a = s.neighbor[k];
        const std::size_t b = s.neighbor[k + 1 < s.offset[i + 1] ? k + 1 : s.offset[i]];
        if(i < a && i < b) s.faces.push_back({i, a, b});  // each face once, at its smallest vertex
      }
    return s;
  }

private:
  static std::size_t position(const Ring& r, Index v)
  {
    for(std::size_t i = 0; i < r.size(); ++i)
      if(r[i].vertex == v) return i;
    return r.size();  // not reached on a consistent hierarchy
  }

  // Collapses v into the neighbour that satisfies the link condition and gives it the
  // smallest new degree.
  bool collapse_best(Index v)
  {
    const Ring& rv = m_rings[v];
    ++m_stamp2;
    for(const Entry& e : rv) m_mark2[e.vertex] = m_stamp2;
    std::size_t best = rv.size();
    std::size_t best_degree = std::size_t(-1);
    for(std::size_t k = 0; k < rv.size(); ++k)
    {
      const Index u = rv[k].vertex;
      if(m_rings[u].size() >= best_degree) continue;
      // Link condition: the common neighbours of u and v are exactly the two ring neighbours of u.
      std::size_t common = 0;
      for(const Entry& e : m_rings[u]) common += m_mark2[e.vertex] == m_stamp2;
      if(common != 2) continue;
      best = k;
      best_degree = m_rings[u].size();
    }
    if(best == rv.size()) return false;
    collapse(v, best);
    return true;
  }

  // Collapses v into its ring neighbour number k.
  void collapse(Index v, std::size_t k)
  {
    Ring& rv = m_rings[v];
    std::rotate(rv.begin(), rv.begin() + k, rv.end());  // rv: u, p_1, ..., p_m
    const std::size_t m = rv.size() - 1;
    const Index u = rv[0].vertex, p1 = rv[1].vertex, pm = rv[m].vertex;
    m_removed.push_back(v);
    m_records.push_back(m_ring_store.size());
    m_ring_store.insert(m_ring_store.end(), rv.begin(), rv.end());
    // u: v becomes p_2, ..., p_{m-1} (between p_1 and p_m).
    Ring& ru = m_rings[u];
    const std::size_t at = position(ru, v);
    std::vector<Entry> run(rv.begin() + 2, rv.begin() + m);
    ru.erase(ru.begin() + at);
    ru.insert(ru.begin() + at, run.begin(), run.end());
    Ring& r1 = m_rings[p1];
    r1.erase(r1.begin() + position(r1, v));
    Ring& rm = m_rings[pm];
    rm.erase(rm.begin() + position(rm, v));
    for(std::size_t i = 2; i < m; ++i)
    {
      Ring& r = m_rings[rv[i].vertex];
      r[position(r, v)].vertex = u;
    }
    Ring().swap(rv);
    m_active[v] = 0;
    --m_active_count;
  }

  std::vector<Ring> m_rings;
  std::vector<char> m_active;
  std::vector<unsigned> m_mark, m_mark2;  // round marks; scratch marks of collapse_best()
  unsigned m_stamp = 0, m_stamp2 = 0;
  std::size_t m_active_count;
  std::vector<Index> m_removed;          // per record: the removed vertex
  std::vector<std::size_t> m_records;    // per record: start of its ring in m_ring_store
  std::vector<Entry> m_ring_store;
  std::vector<std::size_t> m_round_end;  // per round: one past its last record
};

// The rings of a closed triangle mesh, counterclockwise seen from the side its faces are
// oriented toward, with the weights of `wm`.
template <typename TriangleMesh, typename VertexIndexMap, typename EdgeWeightMap>
std::vector<Collapse_hierarchy::Ring> counterclockwise_rings(const TriangleMesh& tm, VertexIndexMap vim,
                                                             EdgeWeightMap wm)
{
  typedef Collapse_hierarchy::Index Index;
  std::vector<Collapse_hierarchy::Ring> rings(num_vertices(tm));
  for(auto v : vertices(tm))
  {
    auto& ring = rings[get(vim, v)];
    const auto h0 = halfedge(v, tm);  // target(h0) == v
    auto h = h0;
    // opposite(next(h)) is the next halfedge into v clockwise: its source follows the
    // source of h clockwise (the face of h is (source(h), v, target(next(h)))).
    do
    {
      ring.push_back({Index(get(vim, source(h, tm))), double(get(wm, edge(h, tm)))});
      h = opposite(next(h, tm), tm);
    } while(h != h0);
    std::reverse(ring.begin(), ring.end());
  }
  return rings;
}

} // namespace internal
} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_COLLAPSE_HIERARCHY_H
