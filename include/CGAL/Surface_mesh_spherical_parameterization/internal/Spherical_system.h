// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_SPHERICAL_SYSTEM_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_SPHERICAL_SYSTEM_H

#include <CGAL/Surface_mesh_spherical_parameterization/internal/parallel_tasks.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <Eigen/Core>
#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {
namespace internal {

// The weighted graph of a mesh in compressed rows, with weights scaled to mean 1 (scaling
// does not change the solutions, and makes residuals comparable between weight types).
struct Spherical_system
{
  std::size_t n = 0;
  std::vector<std::size_t> offset;          // neighbours of i: [offset[i], offset[i+1])
  std::vector<std::size_t> neighbor;
  std::vector<double> weight;
  std::vector<double> degree;               // d_i = sum_j w_ij
  std::vector<std::array<std::size_t, 3>> faces;
};

typedef std::vector<Eigen::Vector3d> Positions;

template <typename TriangleMesh, typename VertexIndexMap, typename EdgeWeightMap>
Spherical_system make_spherical_system(const TriangleMesh& tm, VertexIndexMap vim, EdgeWeightMap wm)
{
  Spherical_system s;
  s.n = num_vertices(tm);
  s.offset.assign(s.n + 1, 0);
  double sum = 0;
  std::size_t ne = 0;
  for(auto e : edges(tm))
  {
    ++s.offset[get(vim, source(e, tm)) + 1];
    ++s.offset[get(vim, target(e, tm)) + 1];
    sum += get(wm, e);
    ++ne;
  }
  for(std::size_t i = 0; i < s.n; ++i) s.offset[i + 1] += s.offset[i];
  s.neighbor.resize(2 * ne);
  s.weight.resize(2 * ne);
  s.degree.assign(s.n, 0.);
  std::vector<std::size_t> fill(s.offset.begin(), s.offset.end() - 1);
  const double scale = ne > 0 ? double(ne) / sum : 1.;
  for(auto e : edges(tm))
  {
    const std::size_t a = get(vim, source(e, tm)), b = get(vim, target(e, tm));
    const double w = scale * get(wm, e);
    s.neighbor[fill[a]] = b; s.weight[fill[a]++] = w;
    s.neighbor[fill[b]] = a; s.weight[fill[b]++] = w;
    s.degree[a] += w;
    s.degree[b] += w;
  }
  for(auto f : faces(tm))
  {
    auto h = halfedge(f, tm);
    s.faces.push_back({get(vim, source(h, tm)), get(vim, target(h, tm)), get(vim, target(next(h, tm), tm))});
  }
  return s;
}

// All edges have the same weight: blending with uniform weights leaves the system as it is.
inline bool has_uniform_weights(const Spherical_system& s)
{
  return std::all_of(s.weight.begin(), s.weight.end(), [&](double w) { return w == s.weight.front(); });
}

// The system with weights (1 - t) + t w_ij, between uniform (t = 0) and the given weights.
inline Spherical_system blend_weights(const Spherical_system& s, double t)
{
  Spherical_system b = s;
  std::fill(b.degree.begin(), b.degree.end(), 0.);
  for(std::size_t i = 0; i < b.n; ++i)
    for(std::size_t k = b.offset[i]; k < b.offset[i + 1]; ++k)
    {
      b.weight[k] = (1 - t) + t * s.weight[k];
      b.degree[i] += b.weight[k];
    }
  return b;
}

inline Eigen::Vector3d neighbor_sum(const Spherical_system& s, const Positions& x, std::size_t i)
{
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for(std::size_t k = s.offset[i]; k < s.offset[i + 1]; ++k)
    sum += s.weight[k] * x[s.neighbor[k]];
  return sum;
}

// alpha_i = x_i . (L x)_i, the Lagrange multiplier of vertex i.
inline double alpha(const Spherical_system& s, const Positions& x, std::size_t i)
{
  return s.degree[i] * x[i].squaredNorm() - x[i].dot(neighbor_sum(s, x, i));
}

// Max norm and sum of squares of the 4 equations of vertex i, |x_i|^2 = 1 and
// alpha_i x_i = (L x)_i, alpha eliminated.
inline std::pair<double, double> vertex_residual_norms(const Spherical_system& s, const Positions& x, std::size_t i)
{
  const Eigen::Vector3d lx = s.degree[i] * x[i] - neighbor_sum(s, x, i);
  const double a = x[i].dot(lx) / x[i].squaredNorm();
  const Eigen::Vector3d e = a * x[i] - lx;
  const double sphere = x[i].squaredNorm() - 1.;
  return std::make_pair((std::max)(e.cwiseAbs().maxCoeff(), std::abs(sphere)), e.squaredNorm() + sphere * sphere);
}

// Max norm (the reported residual) and sum of squares (the smoother merit of line searches)
// of the 4n equations.
inline std::pair<double, double> residual_norms(const Spherical_system& s, const Positions& x)
{
  double max = 0, squares = 0;
  for(std::size_t i = 0; i < s.n; ++i)
  {
    const std::pair<double, double> v = vertex_residual_norms(s, x, i);
    max = (std::max)(max, v.first);
    squares += v.second;
  }
  return std::make_pair(max, squares);
}

inline double residual(const Spherical_system& s, const Positions& x) { return residual_norms(s, x).first; }

// One Gauss-Seidel sweep of the damped projected relaxation
// x_i <- normalize(x_i / 2 + (sum_j w_ij x_j) / (2 d_i)).
inline void relaxation_sweep(const Spherical_system& s, Positions& x)
{
  for(std::size_t i = 0; i < s.n; ++i)
  {
    const Eigen::Vector3d y = 0.5 * x[i] + (0.5 / s.degree[i]) * neighbor_sum(s, x, i);
    const double norm = y.norm();
    if(norm > 0) x[i] = y / norm;
  }
}

// |sum_i alpha_i x_i| / sum_i alpha_i: 0 at every solution, near 1 when the embedding
// collapses toward a point (the collapsed state is the trivial zero of the residual).
inline double collapse_ratio(const Spherical_system& s, const Positions& x)
{
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
  double total = 0;
  for(std::size_t i = 0; i < s.n; ++i)
  {
    const double a = alpha(s, x, i);
    m += a * x[i];
    total += std::abs(a);
  }
  return total > 0 ? m.norm() / total : 1.;
}

// Moves the alpha-weighted centroid toward the origin by a Mobius transformation of the
// sphere, phi_c(x) = (1-|c|^2)(x-c)/|x-c|^2 - c, with c from a Newton step at c = 0.
// Every solution has a centred alpha-weighted centroid; centring blocks the collapse.
inline void mobius_center(const Spherical_system& s, Positions& x, int steps = 1)
{
  for(int it = 0; it < steps; ++it)
  {
    Eigen::Vector3d m = Eigen::Vector3d::Zero();
    Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
    double total = 0;
    for(std::size_t i = 0; i < s.n; ++i)
    {
      const double a = (std::max)(alpha(s, x, i), 0.);
      m += a * x[i];
      J += a * (Eigen::Matrix3d::Identity() - x[i] * x[i].transpose());
      total += a;
    }
    if(!(total > 0)) return;
    Eigen::Vector3d c = 0.5 * J.ldlt().solve(m);
    if(!c.allFinite()) return;
    const double cn = c.norm();
    if(cn < 1e-15) return;
    if(cn > 0.5) c *= 0.5 / cn;
    const double k = 1. - c.squaredNorm();
    for(auto& p : x)
    {
      const Eigen::Vector3d d = p - c;
      const Eigen::Vector3d q = (k / d.squaredNorm()) * d - c;
      p = q / q.norm();
    }
  }
}

inline Exact_predicates_inexact_constructions_kernel::Point_3 to_point(const Eigen::Vector3d& p)
{
  return Exact_predicates_inexact_constructions_kernel::Point_3(p[0], p[1], p[2]);
}

// Exact test that the face (a, b, c) is positively oriented around the origin.
inline bool is_positive(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  return CGAL::orientation(Exact_predicates_inexact_constructions_kernel::Point_3(CGAL::ORIGIN), to_point(a),
                           to_point(b), to_point(c)) == CGAL::POSITIVE;
}

// A point property map (sphere or mesh) as positions indexed by `vim`, and positions back into a
// sphere map.
template <typename TriangleMesh, typename VertexIndexMap, typename PointMap>
Positions read_positions(const TriangleMesh& tm, VertexIndexMap vim, PointMap pm)
{
  Positions x(num_vertices(tm));
  for(auto v : vertices(tm))
  {
    const auto& p = get(pm, v);
    x[get(vim, v)] = Eigen::Vector3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }
  return x;
}

template <typename TriangleMesh, typename VertexIndexMap, typename VertexSphereMap>
void write_positions(const TriangleMesh& tm, VertexIndexMap vim, const Positions& x, VertexSphereMap spm)
{
  typedef typename boost::property_traits<VertexSphereMap>::value_type Point;
  for(auto v : vertices(tm))
  {
    const Eigen::Vector3d& p = x[get(vim, v)];
    put(spm, v, Point(p[0], p[1], p[2]));
  }
}

// Follows a solution along the weights from the blend t to 1 (a weight homotopy): each step
// solves the blend t + dt from the last solution, `solve(t + dt, z)`; dt doubles after a
// success and halves after a failure, down to 1/4096. Returns the blend reached, whose
// solution `y` holds.
template <typename Solve, typename Stop>
double follow_weight_path(double t, double dt, Positions& y, Solve solve, Stop must_stop)
{
  while(t < 1 && dt > 1. / 4096 && !must_stop())
  {
    const double next = (std::min)(1., t + dt);
    Positions z = y;
    if(solve(next, z))
    {
      y.swap(z);
      t = next;
      dt *= 2;
    }
    else
      dt *= 0.5;
  }
  return t;
}

// Exact test that every face of `faces` is positively oriented around the origin; the loop
// stops at the first that is not (most trial steps of the line searches that fail it turn
// faces over). With `parallel`, chunks of the faces are tested on several threads.
inline bool all_faces_positive(const std::vector<std::array<std::size_t, 3>>& faces, const Positions& x,
                               bool parallel = false)
{
  std::atomic<bool> positive{true};
  for_each_chunk(faces.size(), parallel, [&](std::size_t, std::size_t begin, std::size_t end) {
    for(std::size_t f = begin; f < end && positive.load(std::memory_order_relaxed); ++f)
      if(!is_positive(x[faces[f][0]], x[faces[f][1]], x[faces[f][2]])) positive = false;
  });
  return positive;
}

// Exact number of faces that are not positively oriented around the origin.
inline std::size_t non_positive_faces(const Spherical_system& s, const Positions& x)
{
  std::size_t bad = 0;
  for(const auto& f : s.faces)
    bad += !is_positive(x[f[0]], x[f[1]], x[f[2]]);
  return bad;
}

inline bool all_faces_positive(const Spherical_system& s, const Positions& x) { return all_faces_positive(s.faces, x); }

// A map that may replace a valid iterate: every face positive (exact test), not collapsed.
inline bool untangled_uncollapsed(const Spherical_system& s, const Positions& x)
{
  return all_faces_positive(s, x) && collapse_ratio(s, x) <= 0.5;
}

} // namespace internal
} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_SPHERICAL_SYSTEM_H
