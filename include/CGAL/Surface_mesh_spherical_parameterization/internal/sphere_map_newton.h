// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_SPHERE_MAP_NEWTON_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_SPHERE_MAP_NEWTON_H

#include <CGAL/Surface_mesh_spherical_parameterization/internal/distortion_energy.h>
#include <CGAL/Surface_mesh_spherical_parameterization/internal/parallel_tasks.h>

#include <CGAL/Eigen_sparse_matrix.h>
#include <CGAL/Eigen_vector.h>
#include <CGAL/assertions.h>

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {
namespace internal {

// Projected Newton on the product of unit spheres: each step solves the system of the
// projected Hessian in the tangent planes (2 unknowns a vertex, 2x2 blocks on the pattern of
// the edge graph), damped, and searches along it, each position renormalized, accepting a step
// only if it lowers the energy and keeps every face positive (exact test). So every iterate is
// a valid spherical triangulation when the start is one. With `parallel`, the loops over the
// faces and vertices (assembly, energies, exact tests) run on the threads available, cut into
// pieces that do not depend on them, so the result is the same on any number of threads.
template <typename LinearSolver>
class Sphere_map_newton
{
public:
  typedef typename LinearSolver::Matrix Matrix;
  typedef typename LinearSolver::Vector Vector;

  struct Result
  {
    std::size_t iterations = 0;
    double start_energy = 0, energy = 0;
    bool solver_failed = false;
  };

  Sphere_map_newton(const Distortion_problem& p, std::size_t n, LinearSolver& solver, bool parallel)
    : m_p(p), m_n(n), m_solver(solver), m_parallel(parallel)
  {
    build_stars();
  }

  // Steps until three in a row each lower the energy by at most `relative_tolerance` of it, none
  // is found, `max_iterations` were taken or `stop(steps, energy)` says so.
  template <typename Energy, typename Stop>
  Result run(const Energy& energy, Positions& x, std::size_t max_iterations, double relative_tolerance, Stop stop)
  {
    Result r;
    r.start_energy = r.energy = total_energy(m_p, energy, x, m_parallel);
    if(!std::isfinite(r.energy)) return r;
    int slow = 0;
    while(r.iterations < max_iterations && !stop(r.iterations, r.energy))
    {
      const double before = r.energy;
      if(!step(energy, x, r.energy, r.solver_failed)) break;
      ++r.iterations;
      slow = before - r.energy <= relative_tolerance * r.energy ? slow + 1 : 0;
      if(slow == 3) break;
    }
    return r;
  }

  // Sweeps over `vertices`, pairwise not adjacent (a round of the collapse hierarchy): each
  // moves alone by Newton steps on the energy of its faces, a step accepted if it lowers that
  // energy and keeps its faces positive (exact test). Cheap, and it moves re-inserted vertices
  // off the spots where they were placed (beside the vertex they were collapsed into, with
  // faces of almost no area). As no two share a face, each moves whatever the others do: the
  // vertices go one after the other, batches of them on several threads when parallel.
  template <typename Energy>
  void local_sweeps(const Energy& energy, Positions& x, const std::vector<std::size_t>& vertices, int sweeps) const
  {
    CGAL_assertion(pairwise_apart(vertices));
    run_tasks((vertices.size() + local_batch - 1) / local_batch, m_parallel ? available_threads() : 1, [&](std::size_t c) {
      for(std::size_t k = c * local_batch; k < (std::min)(vertices.size(), (c + 1) * local_batch); ++k)
        for(int sweep = 0; sweep < sweeps; ++sweep)
          for(int it = 0; it < 10 && local_step(energy, x, vertices[k]); ++it) {}
    });
  }

private:
  // True if no face has two of `vertices`.
  bool pairwise_apart(const std::vector<std::size_t>& vertices) const
  {
    std::vector<char> in(m_n, 0);
    for(std::size_t v : vertices) in[v] = 1;
    for(std::size_t v : vertices)
      for(std::size_t k = m_star_offset[v]; k < m_star_offset[v + 1]; ++k)
        for(std::size_t u : m_p.faces[m_star[k] / 3])
          if(u != v && in[u]) return false;
    return true;
  }

  // The energy of the faces around v, with v at p.
  template <typename Energy>
  double star_energy(const Energy& energy, Positions& x, std::size_t v, const Eigen::Vector3d& p) const
  {
    const Eigen::Vector3d saved = x[v];
    x[v] = p;
    double sum = 0;
    for(std::size_t k = m_star_offset[v]; k < m_star_offset[v + 1] && sum < std::numeric_limits<double>::infinity(); ++k)
    {
      const std::size_t f = m_star[k] / 3;
      const auto& c = m_p.faces[f];
      sum += is_positive(x[c[0]], x[c[1]], x[c[2]]) ? face_value(m_p, energy, x, f)
                                                    : std::numeric_limits<double>::infinity();
    }
    x[v] = saved;
    return sum;
  }

  template <typename Energy>
  bool local_step(const Energy& energy, Positions& x, std::size_t v) const
  {
    const Eigen::Matrix<double, 3, 2> Tv = tangent_basis(x[v]);
    Eigen::Vector2d g = Eigen::Vector2d::Zero();
    Eigen::Matrix2d H = Eigen::Matrix2d::Zero();
    Eigen::Vector3d g3 = Eigen::Vector3d::Zero();
    Eigen::Matrix<double, 3, 2> other[2];
    for(std::size_t k = m_star_offset[v]; k < m_star_offset[v + 1]; ++k)
    {
      const std::size_t f = m_star[k] / 3, a = m_star[k] % 3;
      const Eigen::Matrix<double, 3, 2>* T[3] = {&other[0], &other[0], &other[0]};
      T[a] = &Tv;
      Face_terms terms;
      if(!face_terms(m_p, energy, x, f, T, terms)) return false;
      g += terms.g.segment<2>(2 * a);
      H += terms.H.block<2, 2>(2 * a, 2 * a);
      g3 += terms.g3[a];
    }
    H.diagonal().array() += (std::max)(0., -x[v].dot(g3)) + 1e-12 * H.trace();
    const double before = star_energy(energy, x, v, x[v]);
    // Backtracking, and from a full step on, longer steps while they lower the energy (near
    // the barrier of a thin face a Newton step only grows its area by half).
    auto search = [&](const Eigen::Vector3d& d, double t) {
      for(int k = 0; k < 40; ++k, t *= 0.5)
      {
        double best = star_energy(energy, x, v, (x[v] + t * d).normalized());
        if(!(best < before)) continue;
        for(double longer = 2 * t; k == 0 && longer * d.norm() <= 0.5; longer *= 2)
        {
          const double e = star_energy(energy, x, v, (x[v] + longer * d).normalized());
          if(!(e < best)) break;
          best = e;
          t = longer;
        }
        x[v] = (x[v] + t * d).normalized();
        return true;
      }
      return false;
    };
    const Eigen::Vector2d delta = -H.ldlt().solve(g);
    if(delta.allFinite() && g.dot(delta) < 0)
    {
      const Eigen::Vector3d d = Tv * delta;
      if(search(d, (std::min)(1., 0.5 / d.norm()))) return true;
    }
    // Where the quadratic model fails (a face of almost no area: its barrier is far from
    // quadratic), the steepest descent, from the size of the star down.
    const Eigen::Vector3d d = -(Tv * g).normalized();
    if(!d.allFinite()) return false;
    double size = 0;
    for(std::size_t k = m_star_offset[v]; k < m_star_offset[v + 1]; ++k)
      for(std::size_t u : m_p.faces[m_star[k] / 3]) size = (std::max)(size, (x[u] - x[v]).norm());
    return search(d, 0.5 * size);
  }

  void build_stars()
  {
    m_star_offset.assign(m_n + 1, 0);
    for(const auto& f : m_p.faces)
      for(std::size_t v : f) ++m_star_offset[v + 1];
    for(std::size_t i = 0; i < m_n; ++i) m_star_offset[i + 1] += m_star_offset[i];
    m_star.resize(m_star_offset[m_n]);
    std::vector<std::size_t> fill(m_star_offset.begin(), m_star_offset.end() - 1);
    for(std::size_t f = 0; f < m_p.faces.size(); ++f)
      for(int a = 0; a < 3; ++a) m_star[fill[m_p.faces[f][a]]++] = 3 * f + a;
  }

  // The pattern of the Newton systems, built at the first step (local sweeps need none).
  void build_pattern()
  {
    if(!m_outer.empty()) return;
    std::vector<std::vector<std::size_t>> adjacent(m_n);
    for(std::size_t i = 0; i < m_n; ++i) adjacent[i].push_back(i);
    for(const auto& f : m_p.faces)
      for(int k = 0; k < 3; ++k) adjacent[f[k]].push_back(f[(k + 1) % 3]), adjacent[f[(k + 1) % 3]].push_back(f[k]);
    m_outer.assign(2 * m_n + 1, 0);
    for(std::size_t i = 0; i < m_n; ++i)
    {
      std::sort(adjacent[i].begin(), adjacent[i].end());
      adjacent[i].erase(std::unique(adjacent[i].begin(), adjacent[i].end()), adjacent[i].end());
      for(int c = 0; c < 2; ++c) m_outer[2 * i + c + 1] = m_outer[2 * i + c] + static_cast<int>(2 * adjacent[i].size());
    }
    m_inner.resize(m_outer[2 * m_n]);
    for(std::size_t i = 0; i < m_n; ++i)
      for(int c = 0; c < 2; ++c)
      {
        int k = m_outer[2 * i + c];
        for(std::size_t j : adjacent[i]) m_inner[k++] = static_cast<int>(2 * j), m_inner[k++] = static_cast<int>(2 * j + 1);
      }
    // Where the block (row v, column w) of each ordered pair of corners of each face starts in
    // column 2w; column 2w + 1 has the same rows.
    auto block_start = [&](std::size_t v, std::size_t w) {
      const auto& col = adjacent[w];
      return m_outer[2 * w] + static_cast<int>(2 * (std::lower_bound(col.begin(), col.end(), v) - col.begin()));
    };
    m_slot.resize(9 * m_p.faces.size());
    for(std::size_t f = 0; f < m_p.faces.size(); ++f)
      for(int a = 0; a < 3; ++a)
        for(int b = 0; b < 3; ++b) m_slot[9 * f + 3 * a + b] = block_start(m_p.faces[f][a], m_p.faces[f][b]);
    m_diagonal.resize(m_n);
    for(std::size_t i = 0; i < m_n; ++i) m_diagonal[i] = block_start(i, i);
  }

  int column_length(std::size_t w) const { return m_outer[2 * w + 1] - m_outer[2 * w]; }

  static Eigen::Matrix<double, 3, 2> tangent_basis(const Eigen::Vector3d& x)
  {
    Eigen::Vector3d e = Eigen::Vector3d::Zero();
    int k = 0;
    x.cwiseAbs().minCoeff(&k);
    e[k] = 1;
    Eigen::Matrix<double, 3, 2> T;
    T.col(0) = (e - e.dot(x) * x).normalized();
    T.col(1) = x.cross(T.col(0)).normalized();
    return T;
  }

  // The projected Hessian (its values on the pattern), the gradient in the tangent planes T and
  // the gradient in space at x; false if a face is not positive. The faces' terms are computed
  // in parallel, a batch at a time, and each vertex then gathers those of its faces in the
  // order of the faces, so the sums are the same on any number of threads.
  template <typename Energy>
  bool assemble(const Energy& energy, const Positions& x, const std::vector<Eigen::Matrix<double, 3, 2>>& T,
                std::vector<double>& value, Eigen::VectorXd& g, std::vector<Eigen::Vector3d>& g3) const
  {
    value.assign(m_inner.size(), 0.);
    g = Eigen::VectorXd::Zero(2 * m_n);
    g3.assign(m_n, Eigen::Vector3d::Zero());
    const std::size_t nf = m_p.faces.size();
    std::vector<Face_terms> terms((std::min)(nf, assembly_batch));
    std::vector<std::size_t> next(m_star_offset.begin(), m_star_offset.end() - 1);  // per vertex, in m_star
    for(std::size_t first = 0; first < nf; first += assembly_batch)
    {
      const std::size_t last = (std::min)(nf, first + assembly_batch);
      std::atomic<bool> ok{true};
      for_each_chunk(last - first, m_parallel, [&](std::size_t, std::size_t begin, std::size_t end) {
        for(std::size_t f = first + begin; f < first + end && ok.load(std::memory_order_relaxed); ++f)
        {
          const auto& v = m_p.faces[f];
          const Eigen::Matrix<double, 3, 2>* Tf[3] = {&T[v[0]], &T[v[1]], &T[v[2]]};
          if(!face_terms(m_p, energy, x, f, Tf, terms[f - first])) ok = false;
        }
      });
      if(!ok) return false;
      for_each_chunk(m_n, m_parallel, [&](std::size_t, std::size_t begin, std::size_t end) {
        for(std::size_t i = begin; i < end; ++i)
          for(; next[i] < m_star_offset[i + 1] && m_star[next[i]] / 3 < last; ++next[i])
            gather(m_star[next[i]], terms[m_star[next[i]] / 3 - first], value, g, g3);
      });
    }
    return true;
  }

  // Adds the terms of face f to the column, gradient and space gradient of its corner b
  // (face_corner = 3 f + b): the only entries of the system that this corner's thread writes.
  void gather(std::size_t face_corner, const Face_terms& terms, std::vector<double>& value, Eigen::VectorXd& g,
              std::vector<Eigen::Vector3d>& g3) const
  {
    const std::size_t f = face_corner / 3, b = face_corner % 3, w = m_p.faces[f][b];
    g.template segment<2>(2 * w) += terms.g.segment<2>(2 * b);
    g3[w] += terms.g3[b];
    const int stride = column_length(w);
    for(std::size_t a = 0; a < 3; ++a)
    {
      const int k = m_slot[9 * f + 3 * a + b];
      value[k] += terms.H(2 * a, 2 * b);
      value[k + 1] += terms.H(2 * a + 1, 2 * b);
      value[k + stride] += terms.H(2 * a, 2 * b + 1);
      value[k + stride + 1] += terms.H(2 * a + 1, 2 * b + 1);
    }
  }

  // One step; false if none lowers the energy (or the linear solver failed).
  template <typename Energy>
  bool step(const Energy& energy, Positions& x, double& current, bool& solver_failed)
  {
    build_pattern();
    std::vector<Eigen::Matrix<double, 3, 2>> T(m_n);
    for_each_chunk(m_n, m_parallel, [&](std::size_t, std::size_t begin, std::size_t end) {
      for(std::size_t i = begin; i < end; ++i) T[i] = tangent_basis(x[i]);
    });
    std::vector<double> value;
    Eigen::VectorXd g;
    std::vector<Eigen::Vector3d> g3;
    if(!assemble(energy, x, T, value, g, g3)) return false;
    // The curvature of the spheres, where it makes the Hessian more positive.
    double mean_diagonal = 0;
    for(std::size_t i = 0; i < m_n; ++i)
    {
      const int k = m_diagonal[i], stride = column_length(i);
      const double curvature = (std::max)(0., -x[i].dot(g3[i]));
      value[k] += curvature;
      value[k + stride + 1] += curvature;
      mean_diagonal += value[k] + value[k + stride + 1];
    }
    mean_diagonal /= double(2 * m_n);
    Eigen::VectorXd delta;
    for(int attempt = 0; attempt < 4 && delta.size() == 0; ++attempt)
      if(!solve(value, m_damping, 1e-12 * mean_diagonal, g, delta)) m_damping = (std::min)(1e4, m_damping * 100);
    if(delta.size() == 0)
    {
      solver_failed = true;
      return false;
    }
    const double slope = g.dot(delta);
    if(!(slope < 0)) return false;
    std::vector<Eigen::Vector3d> d(m_n);
    double longest = 0;
    for(std::size_t i = 0; i < m_n; ++i)
    {
      d[i] = T[i] * delta.segment<2>(2 * i);
      longest = (std::max)(longest, d[i].norm());
    }
    // Backtracking from the full step (at most half a radian for any vertex); where the full
    // step is accepted, longer ones are tried while they lower the energy further: near a
    // barrier (a squeezed face, energy ~ 1/area) a Newton step only grows the area by half.
    Positions y(m_n), z(m_n);
    const double cap = 0.5 / longest;
    auto trial = [&](double t, Positions& p) {
      for_each_chunk(m_n, m_parallel, [&](std::size_t, std::size_t begin, std::size_t end) {
        for(std::size_t i = begin; i < end; ++i) p[i] = (x[i] + t * d[i]).normalized();
      });
      return total_energy(m_p, energy, p, m_parallel);
    };
    for(double t = (std::min)(1., cap); t > 1e-12; t *= 0.5)
    {
      const double e = trial(t, y);
      if(!(e <= current + 1e-4 * t * slope && e < current && all_faces_positive(m_p.faces, y, m_parallel))) continue;
      // Levenberg-Marquardt damping: less after a full step, more after a short one (the
      // projected Hessian is singular where eigenvalues were clipped, and its steps too long).
      m_damping = t == 1 ? (std::max)(1e-8, m_damping / 4) : (std::min)(1e4, m_damping * 4);
      double best = e;
      for(double longer = 2 * t; t == 1 && longer <= cap; longer *= 2)
      {
        const double ez = trial(longer, z);
        if(!(ez < best) || !all_faces_positive(m_p.faces, z, m_parallel)) break;
        best = ez;
        y.swap(z);
      }
      x.swap(y);
      current = best;
      return true;
    }
    m_damping = (std::min)(1e4, m_damping * 16);
    return false;
  }

  // Solves (H + damping diag(H) + shift I) delta = -g; false if the linear solver fails.
  bool solve(const std::vector<double>& value, double damping, double shift, const Eigen::VectorXd& g,
             Eigen::VectorXd& delta)
  {
    const int m = static_cast<int>(2 * m_n);
    Eigen::SparseMatrix<double> H(m, m);
    H.resizeNonZeros(static_cast<Eigen::Index>(m_inner.size()));
    std::copy(m_outer.begin(), m_outer.end(), H.outerIndexPtr());
    std::copy(m_inner.begin(), m_inner.end(), H.innerIndexPtr());
    std::copy(value.begin(), value.end(), H.valuePtr());
    for(std::size_t i = 0; i < m_n; ++i)
    {
      const int k = m_diagonal[i], stride = column_length(i);
      H.valuePtr()[k] += damping * H.valuePtr()[k] + shift;
      H.valuePtr()[k + stride + 1] += damping * H.valuePtr()[k + stride + 1] + shift;
    }
    const Matrix A(H);
    Vector B(m), X(m);
    for(int k = 0; k < m; ++k) B[k] = -g[k];
    double det = 1;
    if(!m_solver.factor(A, det) || !m_solver.linear_solver(B, X) || det != 1) return false;
    delta.resize(m);
    for(int k = 0; k < m; ++k) delta[k] = X[k];
    if(delta.allFinite()) return true;
    delta.resize(0);
    return false;
  }

  // Faces whose terms are held at once by assemble(): enough for every thread to have chunks,
  // few enough for the terms to stay in the cache.
  static constexpr std::size_t assembly_batch = 16384;
  // Vertices that a thread moves in a row in local_sweeps(): each takes microseconds, a thread
  // tens to start.
  static constexpr std::size_t local_batch = 128;

  const Distortion_problem& m_p;
  std::size_t m_n;
  LinearSolver& m_solver;
  bool m_parallel;
  std::vector<int> m_outer, m_inner, m_slot, m_diagonal;  // the pattern of the 2n x 2n system
  std::vector<std::size_t> m_star_offset, m_star;         // per vertex: 3 f + corner of its faces
  double m_damping = 1e-4;
};

} // namespace internal
} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_SPHERE_MAP_NEWTON_H
