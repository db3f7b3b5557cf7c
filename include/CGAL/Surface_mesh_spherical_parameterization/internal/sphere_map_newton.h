// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_SPHERE_MAP_NEWTON_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_SPHERE_MAP_NEWTON_H

#include <CGAL/Surface_mesh_spherical_parameterization/internal/Spherical_system.h>

#include <CGAL/Eigen_sparse_matrix.h>
#include <CGAL/Eigen_vector.h>

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {
namespace internal {

// A face energy as a function of t = |J|_F^2 and d = det(J^T J) (the squared area ratio) of the
// affine map J from the (rescaled) mesh triangle to its chord triangle, with its derivatives.
struct Energy_terms
{
  double f = 0, ft = 0, fd = 0, ftt = 0, ftd = 0, fdd = 0;
};

// Symmetric Dirichlet |J|^2 + |J^-1|^2 = t (1 + 1/d): isometric, infinite at zero area.
struct Symmetric_dirichlet_terms
{
  Energy_terms operator()(double t, double d) const
  {
    const double id = 1 / d;
    Energy_terms e;
    e.f = t * (1 + id);
    e.ft = 1 + id;
    e.fd = -t * id * id;
    e.ftd = -id * id;
    e.fdd = 2 * t * id * id * id;
    return e;
  }
};

// r + 1/r of the area ratio r = sqrt(d), plus `conformal` times the conformal distortion
// t / r = sigma_1 / sigma_2 + sigma_2 / sigma_1: without it, shear costs nothing and faces
// degenerate into slivers while their areas are kept.
struct Area_terms
{
  double conformal = 0.03;

  Energy_terms operator()(double t, double d) const
  {
    const double ir = 1 / std::sqrt(d), ir3 = ir * ir * ir, ir5 = ir3 * ir * ir;
    Energy_terms e;
    e.f = 1 / ir + ir + conformal * t * ir;
    e.ft = conformal * ir;
    e.fd = 0.5 * (ir - ir3 - conformal * t * ir3);
    e.ftd = -0.5 * conformal * ir3;
    e.fdd = -0.25 * ir3 + 0.75 * ir5 + 0.75 * conformal * t * ir5;
    return e;
  }
};

// The mesh side of the energy: per face, the inverse of its edge matrix in a frame of its
// plane, rescaled so that the mesh has the area of the unit sphere, and its weight. Every face
// weighs the same: the distortion that matters is per face (an area-weighted energy leaves the
// small faces of a mesh free to degenerate, as its barrier is weighted down with them).
struct Distortion_problem
{
  std::vector<std::array<std::size_t, 3>> faces;
  std::vector<Eigen::Matrix2d> rest_inverse;
  std::vector<double> weight;
};

// The problem of the rest triangles `rest` (edge matrices in their planes); returns false if
// one has no area or is not finite.
inline bool make_distortion_problem(std::vector<std::array<std::size_t, 3>> faces,
                                    const std::vector<Eigen::Matrix2d>& rest, Distortion_problem& p)
{
  p.faces = std::move(faces);
  p.rest_inverse.resize(p.faces.size());
  p.weight.resize(p.faces.size());
  double total = 0;
  for(std::size_t f = 0; f < p.faces.size(); ++f)
  {
    p.weight[f] = 0.5 * std::abs(rest[f].determinant());
    if(!(p.weight[f] > 0) || !rest[f].allFinite()) return false;
    total += p.weight[f];
  }
  const double scale = std::sqrt(4 * CGAL_PI / total);
  for(std::size_t f = 0; f < p.faces.size(); ++f)
  {
    p.rest_inverse[f] = (scale * rest[f]).inverse();
    p.weight[f] = 1. / double(p.faces.size());
  }
  return true;
}

// The problem of the mesh triangles.
inline bool make_distortion_problem(const Positions& mesh, std::vector<std::array<std::size_t, 3>> faces,
                                    Distortion_problem& p)
{
  std::vector<Eigen::Matrix2d> rest(faces.size());
  for(std::size_t f = 0; f < faces.size(); ++f)
  {
    const Eigen::Vector3d e1 = mesh[faces[f][1]] - mesh[faces[f][0]], e2 = mesh[faces[f][2]] - mesh[faces[f][0]];
    const double l1 = e1.norm();
    const Eigen::Vector3d u = e1 / l1, v = (e2 - e2.dot(u) * u).normalized();
    rest[f] << l1, e2.dot(u), 0, e2.dot(v);
  }
  return make_distortion_problem(std::move(faces), rest, p);
}

// The problem of equilateral triangles of the given areas.
inline bool make_equilateral_problem(std::vector<std::array<std::size_t, 3>> faces, const std::vector<double>& area,
                                     Distortion_problem& p)
{
  std::vector<Eigen::Matrix2d> rest(faces.size());
  for(std::size_t f = 0; f < faces.size(); ++f)
  {
    const double side = std::sqrt(4 * area[f] / std::sqrt(3.));
    rest[f] << side, 0.5 * side, 0, 0.5 * std::sqrt(3.) * side;
  }
  return make_distortion_problem(std::move(faces), rest, p);
}

typedef Eigen::Matrix<double, 6, 1> Vector6;
typedef Eigen::Matrix<double, 6, 6> Matrix6;

template <int N>
void project_positive_semidefinite(Eigen::Matrix<double, N, N>& H)
{
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, N, N>> eigen(H);
  if(eigen.eigenvalues().minCoeff() >= 0) return;
  H = eigen.eigenvectors() * eigen.eigenvalues().cwiseMax(0.).asDiagonal() * eigen.eigenvectors().transpose();
}

// The affine map of face f, J = [x_b - x_a, x_c - x_a] B^-1.
inline Eigen::Matrix<double, 3, 2> face_map(const Distortion_problem& p, const Positions& x, std::size_t f)
{
  const auto& v = p.faces[f];
  Eigen::Matrix<double, 3, 2> D;
  D.col(0) = x[v[1]] - x[v[0]];
  D.col(1) = x[v[2]] - x[v[0]];
  return D * p.rest_inverse[f];
}

// The energy of one face map J, and, if `g` is given, its gradient with respect to the 6 entries
// of J (column by column), and if `H` is given too, the projection of its Hessian onto the
// positive semidefinite matrices. E depends on J through q = (|j1|^2, |j2|^2, j1.j2). In the
// frame of the chord triangle (u1, u2 in its plane, m normal), J = [F; z] with z = 0, and the
// Hessian splits into the in-plane block of F (4x4) and the normal block of z (2S, with
// dE = tr(S dG)): each is projected exactly. Returns false at zero area.
template <typename Energy>
bool face_energy(const Energy& energy, const Eigen::Matrix<double, 3, 2>& J, double& f, Vector6* g = nullptr,
                 Matrix6* H = nullptr)
{
  const Eigen::Vector3d j1 = J.col(0), j2 = J.col(1);
  const double q1 = j1.squaredNorm(), q2 = j2.squaredNorm(), q3 = j1.dot(j2);
  const Eigen::Vector3d normal = j1.cross(j2);
  const double d = normal.squaredNorm();  // q1 q2 - q3^2 without cancellation
  if(!(d > 0)) return false;
  const Energy_terms e = energy(q1 + q2, d);
  f = e.f;
  if(!std::isfinite(f)) return false;
  if(!g) return true;
  const Eigen::Vector3d dt(1, 1, 0), dd(q2, q1, -2 * q3);
  const Eigen::Vector3d eq = e.ft * dt + e.fd * dd;
  g->head<3>() = 2 * eq[0] * j1 + eq[2] * j2;
  g->tail<3>() = 2 * eq[1] * j2 + eq[2] * j1;
  if(!H) return true;
  Eigen::Matrix3d Hq = e.ftt * dt * dt.transpose() + e.ftd * (dt * dd.transpose() + dd * dt.transpose())
                       + e.fdd * dd * dd.transpose();
  Hq(0, 1) += e.fd;
  Hq(1, 0) += e.fd;
  Hq(2, 2) -= 2 * e.fd;
  Eigen::Matrix2d S2;  // 2S
  S2 << 2 * eq[0], eq[2], eq[2], 2 * eq[1];
  Eigen::Matrix<double, 3, 2> U;
  U.col(0) = j1 / std::sqrt(q1);
  const Eigen::Vector3d m = normal / std::sqrt(d);
  U.col(1) = m.cross(U.col(0));
  const Eigen::Vector2d f1 = U.transpose() * j1, f2 = U.transpose() * j2;
  Eigen::Matrix<double, 3, 4> Dq = Eigen::Matrix<double, 3, 4>::Zero();
  Dq.block<1, 2>(0, 0) = 2 * f1.transpose();
  Dq.block<1, 2>(1, 2) = 2 * f2.transpose();
  Dq.block<1, 2>(2, 0) = f2.transpose();
  Dq.block<1, 2>(2, 2) = f1.transpose();
  Eigen::Matrix4d HF = Dq.transpose() * Hq * Dq;
  for(int k = 0; k < 2; ++k)
    for(int l = 0; l < 2; ++l) HF.block<2, 2>(2 * k, 2 * l).diagonal().array() += S2(k, l);
  project_positive_semidefinite<4>(HF);
  project_positive_semidefinite<2>(S2);
  const Eigen::Matrix3d mm = m * m.transpose();
  for(int k = 0; k < 2; ++k)
    for(int l = 0; l < 2; ++l)
      H->block<3, 3>(3 * k, 3 * l) = U * HF.block<2, 2>(2 * k, 2 * l) * U.transpose() + S2(k, l) * mm;
  return true;
}

// The orientation of a face about the origin, from its edge vectors (the determinant of the
// corners themselves loses the sign of thin faces, 1e-11 across on the horse's legs), exact
// where that is too small to be sure.
inline bool is_positive_fast(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  const Eigen::Vector3d n = (b - a).cross(c - a);
  if(a.dot(n) > 1e-12 * n.norm()) return true;
  return is_positive(a, b, c);
}

inline bool all_faces_positive(const std::vector<std::array<std::size_t, 3>>& faces, const Positions& x)
{
  for(const auto& f : faces)
    if(!is_positive(x[f[0]], x[f[1]], x[f[2]])) return false;
  return true;
}

// The distance h from the origin to the plane of the chord triangle (a, b, c), near 1 for a
// small face and 0 when the spherical triangle opens to a hemisphere, and its gradient. The
// chord-triangle energies do not see that limit (the chord triangle keeps its area), so a
// barrier on h keeps the large faces of coarse levels from being pushed against it.
inline double plane_height(const Eigen::Vector3d x[3], Eigen::Vector3d* grad = nullptr)
{
  const Eigen::Vector3d n = (x[1] - x[0]).cross(x[2] - x[0]);
  const double length = n.norm(), h = x[0].dot(n) / length;
  if(grad)
  {
    const Eigen::Vector3d m = n / length;
    for(int k = 0; k < 3; ++k)
    {
      const Eigen::Vector3d& b = x[(k + 1) % 3];
      const Eigen::Vector3d& c = x[(k + 2) % 3];
      grad[k] = (b.cross(c) - h * (b - c).cross(m)) / length;
    }
  }
  return h;
}

// phi(h) = 1/h - 2 + h: no value or slope at h = 1, infinite at h = 0.
inline double plane_barrier(double h) { return 1 / h - 2 + h; }

// Value, gradient and projected Hessian of one face's energy (the energy of its map plus the
// plane barrier, times its weight) in the tangent coordinates of its corners: g and H in
// blocks of 2 per corner; g3 the gradient in space per corner (for the curvature of the sphere).
struct Face_terms
{
  double value = 0;
  Vector6 g;
  Matrix6 H;
  Eigen::Vector3d g3[3];
};

template <typename Energy>
bool face_terms(const Distortion_problem& p, const Energy& energy, const Positions& x, std::size_t f,
                const Eigen::Matrix<double, 3, 2>* const T[3], Face_terms& out)
{
  double e = 0;
  Vector6 gJ;
  Matrix6 HJ;
  if(!face_energy(energy, face_map(p, x, f), e, &gJ, &HJ)) return false;
  const Eigen::Vector3d corner[3] = {x[p.faces[f][0]], x[p.faces[f][1]], x[p.faces[f][2]]};
  Eigen::Vector3d gh[3];
  const double h = plane_height(corner, gh);
  if(!(h > 0)) return false;
  const double w = p.weight[f];
  out.value = w * (e + plane_barrier(h));
  const double slope = 1 - 1 / (h * h), curvature = 2 / (h * h * h);
  const Eigen::Matrix2d& B = p.rest_inverse[f];
  const Eigen::Vector2d c[3] = {-(B.row(0) + B.row(1)).transpose(), B.row(0).transpose(), B.row(1).transpose()};
  Eigen::Matrix<double, 6, 2> M[3];
  Eigen::Vector2d th[3];
  for(int a = 0; a < 3; ++a)
  {
    M[a].topRows<3>() = c[a][0] * *T[a];
    M[a].bottomRows<3>() = c[a][1] * *T[a];
    th[a] = T[a]->transpose() * gh[a];
    out.g.segment<2>(2 * a) = w * (M[a].transpose() * gJ + slope * th[a]);
    out.g3[a] = w * (c[a][0] * gJ.head<3>() + c[a][1] * gJ.tail<3>() + slope * gh[a]);
  }
  for(int a = 0; a < 3; ++a)
  {
    const Eigen::Matrix<double, 2, 6> MH = M[a].transpose() * HJ;
    for(int b = 0; b < 3; ++b)
      out.H.block<2, 2>(2 * a, 2 * b) = w * (MH * M[b] + curvature * th[a] * th[b].transpose());
  }
  return true;
}

// The energy of face f, infinite if it is not positive (floating-point test, exact where
// unsure; a step is accepted only after the exact test of every face).
template <typename Energy>
double face_value(const Distortion_problem& p, const Energy& energy, const Positions& x, std::size_t f)
{
  const auto& v = p.faces[f];
  const Eigen::Vector3d corner[3] = {x[v[0]], x[v[1]], x[v[2]]};
  double e = 0;
  if(!is_positive_fast(corner[0], corner[1], corner[2]) || !face_energy(energy, face_map(p, x, f), e))
    return std::numeric_limits<double>::infinity();
  const double h = plane_height(corner);
  return h > 0 ? p.weight[f] * (e + plane_barrier(h)) : std::numeric_limits<double>::infinity();
}

template <typename Energy>
double total_energy(const Distortion_problem& p, const Energy& energy, const Positions& x)
{
  double sum = 0;
  for(std::size_t f = 0; f < p.faces.size() && sum < std::numeric_limits<double>::infinity(); ++f)
    sum += face_value(p, energy, x, f);
  return sum;
}

// Projected Newton on the product of unit spheres: each step solves the system of the
// projected Hessian in the tangent planes (2 unknowns a vertex, 2x2 blocks on the pattern of
// the edge graph), damped, and searches along it, each position renormalized, accepting a step
// only if it lowers the energy and keeps every face positive (exact test). So every iterate is
// a valid spherical triangulation when the start is one.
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

  Sphere_map_newton(const Distortion_problem& p, std::size_t n, LinearSolver& solver)
    : m_p(p), m_n(n), m_solver(solver)
  {
    build_stars();
  }

  // Steps until three in a row each lower the energy by at most `relative_tolerance` of it, none
  // is found, `max_iterations` were taken or `stop()` says so.
  template <typename Energy, typename Stop>
  Result run(const Energy& energy, Positions& x, std::size_t max_iterations, double relative_tolerance, Stop stop)
  {
    Result r;
    r.start_energy = r.energy = total_energy(m_p, energy, x);
    if(!std::isfinite(r.energy)) return r;
    int slow = 0;
    while(r.iterations < max_iterations && !stop())
    {
      const double before = r.energy;
      if(!step(energy, x, r.energy, r.solver_failed)) break;
      ++r.iterations;
      slow = before - r.energy <= relative_tolerance * r.energy ? slow + 1 : 0;
      if(slow == 3) break;
    }
    return r;
  }

  // Gauss-Seidel sweeps over `vertices`: each moves alone by Newton steps on the energy of its
  // faces, a step accepted if it lowers that energy and keeps its faces positive (exact test).
  // Cheap, and it moves re-inserted vertices off the spots where they were placed (beside the
  // vertex they were collapsed into, with faces of almost no area).
  template <typename Energy>
  void local_sweeps(const Energy& energy, Positions& x, const std::vector<std::size_t>& vertices, int sweeps) const
  {
    for(int sweep = 0; sweep < sweeps; ++sweep)
      for(std::size_t v : vertices)
        for(int it = 0; it < 10 && local_step(energy, x, v); ++it) {}
  }

private:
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

  // One step; false if none lowers the energy (or the linear solver failed).
  template <typename Energy>
  bool step(const Energy& energy, Positions& x, double& current, bool& solver_failed)
  {
    build_pattern();
    std::vector<Eigen::Matrix<double, 3, 2>> T(m_n);
    for(std::size_t i = 0; i < m_n; ++i) T[i] = tangent_basis(x[i]);
    std::vector<double> value(m_inner.size(), 0.);
    Eigen::VectorXd g = Eigen::VectorXd::Zero(2 * m_n);
    std::vector<Eigen::Vector3d> g3(m_n, Eigen::Vector3d::Zero());
    for(std::size_t f = 0; f < m_p.faces.size(); ++f)
    {
      const auto& v = m_p.faces[f];
      const Eigen::Matrix<double, 3, 2>* Tf[3] = {&T[v[0]], &T[v[1]], &T[v[2]]};
      Face_terms terms;
      if(!face_terms(m_p, energy, x, f, Tf, terms)) return false;
      for(int a = 0; a < 3; ++a)
      {
        g.segment<2>(2 * v[a]) += terms.g.segment<2>(2 * a);
        g3[v[a]] += terms.g3[a];
        for(int b = 0; b < 3; ++b)
        {
          const int k = m_slot[9 * f + 3 * a + b], stride = column_length(v[b]);
          value[k] += terms.H(2 * a, 2 * b);
          value[k + 1] += terms.H(2 * a + 1, 2 * b);
          value[k + stride] += terms.H(2 * a, 2 * b + 1);
          value[k + stride + 1] += terms.H(2 * a + 1, 2 * b + 1);
        }
      }
    }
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
      for(std::size_t i = 0; i < m_n; ++i) p[i] = (x[i] + t * d[i]).normalized();
      return total_energy(m_p, energy, p);
    };
    for(double t = (std::min)(1., cap); t > 1e-12; t *= 0.5)
    {
      const double e = trial(t, y);
      if(!(e <= current + 1e-4 * t * slope && e < current && all_faces_positive(m_p.faces, y))) continue;
      // Levenberg-Marquardt damping: less after a full step, more after a short one (the
      // projected Hessian is singular where eigenvalues were clipped, and its steps too long).
      m_damping = t == 1 ? (std::max)(1e-8, m_damping / 4) : (std::min)(1e4, m_damping * 4);
      double best = e;
      for(double longer = 2 * t; t == 1 && longer <= cap; longer *= 2)
      {
        const double ez = trial(longer, z);
        if(!(ez < best) || !all_faces_positive(m_p.faces, z)) break;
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

  const Distortion_problem& m_p;
  std::size_t m_n;
  LinearSolver& m_solver;
  std::vector<int> m_outer, m_inner, m_slot, m_diagonal;  // the pattern of the 2n x 2n system
  std::vector<std::size_t> m_star_offset, m_star;         // per vertex: 3 f + corner of its faces
  double m_damping = 1e-4;
};

} // namespace internal
} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_SPHERE_MAP_NEWTON_H
