// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_DISTORTION_ENERGY_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_DISTORTION_ENERGY_H

// The distortion energies of a spherical map: per face, of the affine map from the mesh
// triangle to its chord triangle, with gradients and projected Hessians in the tangent planes.

#include <CGAL/Surface_mesh_spherical_parameterization/internal/Spherical_system.h>

#include <Eigen/Dense>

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

// The conformal distortion t / r = sigma_1 / sigma_2 + sigma_2 / sigma_1 (MIPS), plus
// `area_weight` times (ln r)^2. MIPS alone does not see the Moebius transformations of the
// sphere, which keep angles and move area anywhere: the area term chooses among them, and grows
// slowly enough to leave the exponentially small areas a conformal map of a protrusion needs.
struct Conformal_terms
{
  double area_weight = 1e-3;

  Energy_terms operator()(double t, double d) const
  {
    const double ir = 1 / std::sqrt(d), ir3 = ir * ir * ir, ir5 = ir3 * ir * ir, u = std::log(d);
    Energy_terms e;
    e.f = t * ir + area_weight * u * u / 4;
    e.ft = ir;
    e.fd = -0.5 * t * ir3 + area_weight * u / (2 * d);
    e.ftd = -0.5 * ir3;
    e.fdd = 0.75 * t * ir5 + area_weight * (1 - u) / (2 * d * d);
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

inline void project_positive_semidefinite(Eigen::Matrix2d& H)
{
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen;
  eigen.computeDirect(H);
  if(eigen.eigenvalues().minCoeff() >= 0) return;
  H = eigen.eigenvectors() * eigen.eigenvalues().cwiseMax(0.).asDiagonal() * eigen.eigenvectors().transpose();
}

// The Hessian of e = f(t, d) in the entries of a 2x2 map F with det F > 0 (column by column;
// t = |F|^2, d = det(F)^2), projected onto the positive semidefinite matrices in closed form.
// Such an energy is isotropic, so with F = U diag(s1, s2) V^T the eigenvectors are the twist
// and the flip U [0 -+1; 1 0] V^T / sqrt 2 and two scalings U diag(a) V^T, a an eigenvector of
// the 2x2 Hessian in (s1, s2) (Smith, de Goes and Kim 2019): no iterative eigensolver per face.
inline Eigen::Matrix4d projected_isotropic_hessian(const Eigen::Matrix2d& F, const Energy_terms& e)
{
  // The SVD of a 2x2 matrix from its conformal and anticonformal parts.
  const double E = (F(0, 0) + F(1, 1)) / 2, D = (F(0, 0) - F(1, 1)) / 2, G = (F(1, 0) + F(0, 1)) / 2,
               H = (F(1, 0) - F(0, 1)) / 2;
  const double s1 = std::hypot(E, H) + std::hypot(D, G), s2 = F.determinant() / s1;  // not Q - R: it cancels on thin maps
  const double a1 = std::atan2(G, D), a2 = std::atan2(H, E), phi = (a2 + a1) / 2, theta = (a2 - a1) / 2;
  const Eigen::Vector2d u1(std::cos(phi), std::sin(phi)), u2(-u1[1], u1[0]);
  const Eigen::Vector2d v1(std::cos(theta), -std::sin(theta)), v2(-v1[1], v1[0]);
  auto mode = [](const Eigen::Matrix2d& M) { return Eigen::Vector4d(M(0, 0), M(1, 0), M(0, 1), M(1, 1)); };
  const double p = s1 * s2, q1 = s1 * s1, q2 = s2 * s2;
  Eigen::Matrix2d A;  // the Hessian in (s1, s2)
  A(0, 0) = 2 * e.ft + 2 * q2 * e.fd + 4 * q1 * e.ftt + 8 * p * p * e.ftd + 4 * p * p * q2 * e.fdd;
  A(1, 1) = 2 * e.ft + 2 * q1 * e.fd + 4 * q2 * e.ftt + 8 * p * p * e.ftd + 4 * p * p * q1 * e.fdd;
  A(0, 1) = A(1, 0) = 4 * p * (e.ftt + (q1 + q2) * e.ftd + e.fd + p * p * e.fdd);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> scaling;
  scaling.computeDirect(A);
  const double twist = 2 * e.ft + 2 * p * e.fd, flip = 2 * e.ft - 2 * p * e.fd;
  const Eigen::Vector4d T = mode(u2 * v1.transpose() - u1 * v2.transpose()) / std::sqrt(2.),
                        L = mode(u2 * v1.transpose() + u1 * v2.transpose()) / std::sqrt(2.);
  Eigen::Matrix4d out = (std::max)(twist, 0.) * T * T.transpose() + (std::max)(flip, 0.) * L * L.transpose();
  for(int k = 0; k < 2; ++k)
  {
    const Eigen::Vector2d a = scaling.eigenvectors().col(k);
    const Eigen::Vector4d S = mode(a[0] * u1 * v1.transpose() + a[1] * u2 * v2.transpose());
    out += (std::max)(scaling.eigenvalues()[k], 0.) * S * S.transpose();
  }
  return out;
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
// dE = tr(S dG)): each is projected exactly, the first in closed form. Returns false at zero area.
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
  Eigen::Matrix2d S2;  // 2S
  S2 << 2 * eq[0], eq[2], eq[2], 2 * eq[1];
  Eigen::Matrix<double, 3, 2> U;
  U.col(0) = j1 / std::sqrt(q1);
  const Eigen::Vector3d m = normal / std::sqrt(d);
  U.col(1) = m.cross(U.col(0));
  const Eigen::Matrix2d F = U.transpose() * J;
  const Eigen::Matrix4d HF = projected_isotropic_hessian(F, e);
  project_positive_semidefinite(S2);
  const Eigen::Matrix3d mm = m * m.transpose();
  for(int k = 0; k < 2; ++k)
    for(int l = 0; l < 2; ++l)
      H->block<3, 3>(3 * k, 3 * l) = U * HF.block<2, 2>(2 * k, 2 * l) * U.transpose() + S2(k, l) * mm;
  return true;
}

// The orientation of a face about the origin, from its edge vectors (the determinant of the
// corners themselves loses the sign of thin faces on long protrusions), exact
// where that is too small to be sure.
inline bool is_positive_fast(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  const Eigen::Vector3d n = (b - a).cross(c - a);
  if(a.dot(n) > 1e-12 * n.norm()) return true;
  return is_positive(a, b, c);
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

// The energy at x: the sums of fixed chunks of the faces (in parallel with `parallel`), added
// in order, so the result does not depend on the threads.
template <typename Energy>
double total_energy(const Distortion_problem& p, const Energy& energy, const Positions& x, bool parallel = false)
{
  return chunked_sum(p.faces.size(), parallel, [&](std::size_t begin, std::size_t end) {
    double sum = 0;
    for(std::size_t f = begin; f < end && sum < std::numeric_limits<double>::infinity(); ++f)
      sum += face_value(p, energy, x, f);
    return sum;
  });
}

} // namespace internal
} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_DISTORTION_ENERGY_H
