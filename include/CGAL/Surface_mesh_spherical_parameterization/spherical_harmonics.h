// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_SPHERICAL_HARMONICS_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_SPHERICAL_HARMONICS_H

/// \file spherical_harmonics.h

#include <CGAL/Surface_mesh_spherical_parameterization/Error_code.h>
#include <CGAL/Surface_mesh_spherical_parameterization/verify.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {

/// \ingroup PkgSphericalParameterizationApplications
/// \brief the real orthonormal spherical harmonics of degree at most `degree` at the direction
/// (x, y, z), of any non-zero length, in `values` ((degree + 1)^2 of them): Y_lm at index
/// l^2 + l + m, for -l <= m <= l, with cos(m phi) for m > 0 and sin(|m| phi) for m < 0, and no
/// Condon-Shortley phase, so that Y_1,-1, Y_1,0, Y_1,1 are sqrt(3 / 4 pi) times y, z, x.
///
/// The associated Legendre functions come from the three-term recurrence of their normalized
/// form divided by sin^m(theta), and sin^m(theta) e^{i m phi} from powers of x + iy: no angle
/// is computed and nothing is singular at the poles.
inline void spherical_harmonics(std::size_t degree, double x, double y, double z, std::vector<double>& values)
{
  const double r = std::sqrt(x * x + y * y + z * z);
  x /= r, y /= r, z /= r;
  const std::size_t L = degree;
  values.assign((L + 1) * (L + 1), 0.);
  const double pi = 3.14159265358979323846;
  double diagonal = 1 / std::sqrt(4 * pi);  // normalized P_m^m / sin^m, for the current m
  double re = 1, im = 0;                    // (x + iy)^m
  for(std::size_t m = 0; m <= L; ++m)
  {
    if(m > 0)
    {
      diagonal *= std::sqrt((2. * m + 1) / (2. * m));
      const double next_re = re * x - im * y;
      im = re * y + im * x;
      re = next_re;
    }
    const double c = m == 0 ? 1. : std::sqrt(2.) * re, s = std::sqrt(2.) * im;
    double before = 0, current = diagonal;  // P_{l-1}^m, P_l^m (normalized, over sin^m)
    for(std::size_t l = m; l <= L; ++l)
    {
      if(l == m + 1)
      {
        before = current;
        current = std::sqrt(2. * m + 3) * z * current;
      }
      else if(l > m + 1)
      {
        const double l2 = double(l) * l, m2 = double(m) * m, k2 = double(l - 1) * (l - 1);
        const double next = std::sqrt((4 * l2 - 1) / (l2 - m2)) * (z * current - std::sqrt((k2 - m2) / (4 * k2 - 1)) * before);
        before = current;
        current = next;
      }
      values[l * l + l + m] = current * c;
      if(m > 0) values[l * l + l - m] = current * s;
    }
  }
}

/// \ingroup PkgSphericalParameterizationApplications
/// \brief the spherical-harmonic expansion of the three coordinate functions of a surface
/// parameterized over the sphere, up to a degree.
struct Spherical_harmonic_expansion
{
  std::size_t degree = 0;  ///< the largest degree L
  /// the coefficients of x, y, z for each Y_lm, at index l^2 + l + m ((L + 1)^2 of them)
  std::vector<std::array<double, 3>> coefficients;

  /// the point of the expansion truncated at degree `l` (at most `degree`) at the direction
  /// (x, y, z).
  std::array<double, 3> evaluate(double x, double y, double z, std::size_t l) const
  {
    std::vector<double> values;
    spherical_harmonics((std::min)(l, degree), x, y, z, values);
    std::array<double, 3> p = {{0, 0, 0}};
    for(std::size_t k = 0; k < values.size(); ++k)
      for(int c = 0; c < 3; ++c) p[c] += values[k] * coefficients[k][c];
    return p;
  }

  /// the energy of degree `l`: the sum over m of |c_lm|^2, over the three coordinates.
  double power(std::size_t l) const
  {
    double sum = 0;
    for(std::size_t k = l * l; k < (l + 1) * (l + 1); ++k)
      for(int c = 0; c < 3; ++c) sum += coefficients[k][c] * coefficients[k][c];
    return sum;
  }
};

/// \ingroup PkgSphericalParameterizationApplications
/// \brief computes the spherical-harmonic coefficients of the coordinate functions of `tm`
/// through its spherical map `spm`, up to `degree`.
///
/// A coordinate function sends a direction to the point of `tm` that the map sends there (the
/// interpolation of `Sphere_point_location`: linear in the barycentric coordinates of the chord
/// triangle the direction crosses). Its coefficient of Y_lm is the integral over the sphere of
/// their product, summed over the spherical triangles of the map by a rule of 7 points and
/// degree 5 on each chord triangle, with the Jacobian of the radial projection. The cost is
/// 7 (degree + 1)^2 evaluations per face.
///
/// The expansion converges to the surface at the rate the map allows: where the map squeezes a
/// part of `tm` into a tiny spherical area, the coordinate functions vary fast there, and many
/// degrees are needed; a map of low area distortion (`Area_preserving_optimizer`) needs fewer.
///
/// \returns `OK`; `ERROR_NOT_BIJECTIVE` if the exact certificate rejects `spm` (then
/// `expansion` is left untouched).
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam VertexSphereMap a model of `ReadablePropertyMap` from vertices to points
///
/// \param tm the mesh
/// \param spm its spherical map, certified bijective
/// \param degree the largest degree L
/// \param expansion receives the coefficients
/// \param np an optional sequence of named parameters among:
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the positions of the vertices of `tm`: the function expanded}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <typename TriangleMesh, typename VertexSphereMap, typename NamedParameters = parameters::Default_named_parameters>
Error_code spherical_harmonic_expansion(const TriangleMesh& tm, VertexSphereMap spm, std::size_t degree,
                                        Spherical_harmonic_expansion& expansion,
                                        const NamedParameters& np = parameters::default_values())
{
  if(!certify_spherical_embedding(tm, spm).is_bijective) return ERROR_NOT_BIJECTIVE;
  const auto vpm = parameters::choose_parameter(parameters::get_parameter(np, internal_np::vertex_point),
                                                get_const_property_map(CGAL::vertex_point, tm));
  // Dunavant's rule of degree 5 on a triangle: barycentric coordinates and weights (sum 1).
  const double a1 = 0.059715871789770, b1 = 0.470142064105115, a2 = 0.797426985353087, b2 = 0.101286507323456;
  const double rule[7][4] = {{1. / 3, 1. / 3, 1. / 3, 0.225},
                             {a1, b1, b1, 0.132394152788506}, {b1, a1, b1, 0.132394152788506},
                             {b1, b1, a1, 0.132394152788506}, {a2, b2, b2, 0.125939180544827},
                             {b2, a2, b2, 0.125939180544827}, {b2, b2, a2, 0.125939180544827}};
  typedef std::array<double, 3> Vec;
  auto to_vec = [](const auto& p) { return Vec{{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}}; };
  Spherical_harmonic_expansion result;
  result.degree = degree;
  result.coefficients.assign((degree + 1) * (degree + 1), Vec{{0, 0, 0}});
  std::vector<double> values;
  for(auto f : faces(tm))
  {
    const auto h = halfedge(f, tm);
    const auto u = source(h, tm), v = target(h, tm), w = target(next(h, tm), tm);
    const Vec s[3] = {to_vec(get(spm, u)), to_vec(get(spm, v)), to_vec(get(spm, w))};
    const Vec p[3] = {to_vec(get(vpm, u)), to_vec(get(vpm, v)), to_vec(get(vpm, w))};
    // The chord triangle's doubled area vector n; the radial projection maps its area element
    // dA to (q . n / |n|) / |q|^3 dA on the sphere, and q . n = det(s0, s1, s2) is constant.
    const Vec e1 = {{s[1][0] - s[0][0], s[1][1] - s[0][1], s[1][2] - s[0][2]}};
    const Vec e2 = {{s[2][0] - s[0][0], s[2][1] - s[0][1], s[2][2] - s[0][2]}};
    const Vec n = {{e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]}};
    const double height_times_area = (s[0][0] * n[0] + s[0][1] * n[1] + s[0][2] * n[2]) / 2;  // |n| / 2 * (q . n / |n|)
    for(const auto& r : rule)
    {
      Vec q, x;
      for(int c = 0; c < 3; ++c)
      {
        q[c] = r[0] * s[0][c] + r[1] * s[1][c] + r[2] * s[2][c];
        x[c] = r[0] * p[0][c] + r[1] * p[1][c] + r[2] * p[2][c];
      }
      const double q2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2];
      const double weight = r[3] * height_times_area / (q2 * std::sqrt(q2));
      spherical_harmonics(degree, q[0], q[1], q[2], values);
      for(std::size_t k = 0; k < values.size(); ++k)
        for(int c = 0; c < 3; ++c) result.coefficients[k][c] += weight * values[k] * x[c];
    }
  }
  expansion = std::move(result);
  return OK;
}

/// \ingroup PkgSphericalParameterizationApplications
/// \brief how far the expansion truncated at a degree is from the surface, at its vertices.
struct Reconstruction_error
{
  std::size_t degree = 0;  ///< the truncation degree
  double rms = 0;          ///< root mean square of the distances, over the vertices
  double max = 0;          ///< largest distance
};

/// \ingroup PkgSphericalParameterizationApplications
/// \brief the distance from each vertex of `tm` to the expansion truncated at each degree from 0
/// to `expansion.degree`, evaluated at the vertex's direction in `spm`: its root mean square
/// and maximum, one entry per degree. One evaluation of the harmonics per vertex gives all
/// degrees.
///
/// \tparam TriangleMesh a model of `VertexListGraph`
/// \tparam VertexSphereMap a model of `ReadablePropertyMap` from vertices to points
/// \tparam VertexPointMap a model of `ReadablePropertyMap` from vertices to points
template <typename TriangleMesh, typename VertexSphereMap, typename VertexPointMap>
std::vector<Reconstruction_error> reconstruction_errors(const TriangleMesh& tm, VertexSphereMap spm, VertexPointMap vpm,
                                                        const Spherical_harmonic_expansion& expansion)
{
  const std::size_t L = expansion.degree;
  std::vector<Reconstruction_error> errors(L + 1);
  std::vector<double> values;
  for(auto v : vertices(tm))
  {
    const auto& d = get(spm, v);
    const auto& target = get(vpm, v);
    spherical_harmonics(L, CGAL::to_double(d.x()), CGAL::to_double(d.y()), CGAL::to_double(d.z()), values);
    std::array<double, 3> p = {{0, 0, 0}};
    for(std::size_t l = 0; l <= L; ++l)
    {
      for(std::size_t k = l * l; k < (l + 1) * (l + 1); ++k)
        for(int c = 0; c < 3; ++c) p[c] += values[k] * expansion.coefficients[k][c];
      const double dx = p[0] - CGAL::to_double(target.x()), dy = p[1] - CGAL::to_double(target.y()),
                   dz = p[2] - CGAL::to_double(target.z());
      const double d2 = dx * dx + dy * dy + dz * dz;
      errors[l].rms += d2;
      errors[l].max = (std::max)(errors[l].max, std::sqrt(d2));
    }
  }
  for(std::size_t l = 0; l <= L; ++l)
  {
    errors[l].degree = l;
    errors[l].rms = std::sqrt(errors[l].rms / double((std::max)(std::size_t(1), std::size_t(num_vertices(tm)))));
  }
  return errors;
}

} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_SPHERICAL_HARMONICS_H
