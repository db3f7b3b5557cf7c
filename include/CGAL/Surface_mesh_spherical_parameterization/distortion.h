// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_DISTORTION_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_DISTORTION_H

/// \file distortion.h

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>

#include <Eigen/Core>
#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {

/// \ingroup PkgSphericalParameterizationDistortion
/// \brief mean and maximum of one distortion measure.
struct Distortion_statistic
{
  double mean = 0;  ///< mean over the elements (corners, faces or edges)
  double max = 0;   ///< maximum over the elements
};

/// \ingroup PkgSphericalParameterizationDistortion
/// \brief angle, area and edge-length distortion of a spherical embedding.
///
/// - `angle`: |spherical angle - mesh angle| at every corner, in degrees (0 is conformal).
///   The spherical angle is the angle between the great-circle arcs leaving the corner.
/// - `area`: per face, with s = (spherical area / 4 pi) / (mesh area / total mesh area),
///   the value max(s, 1/s) (1 is area preserving).
/// - `length`: per edge, the same max(s, 1/s) of the geodesic length relative to the total
///   geodesic edge length against the mesh edge length relative to the total mesh edge length.
/// - `log_area`: per face, |ln r| with r = (a' / sum a') / (a / sum a), a' the area of the chord
///   triangle (the flat triangle of the three sphere points) and a that of the mesh triangle
///   (0 is area preserving; 2.3 is a factor of 10); `log_area_weighted_mean` weighs it by a.
/// - `quasi_conformal`: per face, sigma_max / sigma_min of the affine map from the mesh triangle
///   to its chord triangle (1 is conformal).
struct Distortion_measures
{
  Distortion_statistic angle;     ///< angle distortion, degrees
  Distortion_statistic area;      ///< area distortion, ratio >= 1
  Distortion_statistic length;    ///< edge-length distortion, ratio >= 1
  Distortion_statistic log_area;  ///< |ln| of the relative chord-area ratio, >= 0
  double log_area_weighted_mean = 0;  ///< mean of `log_area` weighted by the mesh areas
  Distortion_statistic quasi_conformal;  ///< singular value ratio of the face maps, >= 1
};

namespace internal {

inline double spherical_angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  const Eigen::Vector3d tb = b - a.dot(b) * a, tc = c - a.dot(c) * a;
  return std::atan2(tb.cross(tc).norm(), tb.dot(tc));
}

inline double planar_angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  const Eigen::Vector3d u = b - a, v = c - a;
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

// Solid angle of a spherical triangle (Van Oosterom and Strackee).
inline double solid_angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  return 2 * std::atan2(std::abs(a.dot(b.cross(c))), 1 + a.dot(b) + b.dot(c) + c.dot(a));
}

inline void accumulate(Distortion_statistic& s, double value, std::size_t& count)
{
  s.mean += value;
  s.max = (std::max)(s.max, value);
  ++count;
}

inline double symmetric_ratio(double s) { return s >= 1 ? s : (s > 0 ? 1 / s : HUGE_VAL); }

// sigma_max / sigma_min of the affine map from the triangle p to the triangle q.
inline double singular_value_ratio(const Eigen::Vector3d p[3], const Eigen::Vector3d q[3])
{
  const Eigen::Vector3d e1 = p[1] - p[0], e2 = p[2] - p[0];
  const Eigen::Vector3d u = e1.normalized(), v = (e2 - e2.dot(u) * u).normalized();
  Eigen::Matrix2d B;
  B << e1.norm(), e2.dot(u), 0, e2.dot(v);
  Eigen::Matrix<double, 3, 2> D;
  D << q[1] - q[0], q[2] - q[0];
  const Eigen::Matrix<double, 3, 2> J = D * B.inverse();
  const double t = J.squaredNorm(), d = J.col(0).cross(J.col(1)).squaredNorm();
  if(!(d > 0)) return HUGE_VAL;
  const double largest = 0.5 * (t + std::sqrt((std::max)(0., t * t - 4 * d)));  // sigma_max^2
  return largest / std::sqrt(d);
}

template <typename P>
Eigen::Vector3d to_eigen3(const P& p)
{
  return Eigen::Vector3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
}

} // namespace internal

/// \ingroup PkgSphericalParameterizationDistortion
/// \brief measures the distortion of the spherical embedding `spm` of `tm`.
///
/// \tparam TriangleMesh a model of `FaceListGraph` and `EdgeListGraph`
/// \tparam VertexSphereMap a model of `ReadablePropertyMap` from vertices to points
/// \tparam NamedParameters a sequence of named parameters
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `tm`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `%vertex_descriptor` as key type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <typename TriangleMesh, typename VertexSphereMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
Distortion_measures measure_distortion(const TriangleMesh& tm, VertexSphereMap spm,
                                       const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point),
                              get_const_property_map(CGAL::vertex_point, tm));
  auto sphere = [&](auto v) { return internal::to_eigen3(get(spm, v)).normalized(); };
  auto mesh = [&](auto v) { return internal::to_eigen3(get(vpm, v)); };
  const double four_pi = 4 * 3.14159265358979323846, to_degrees = 180 / 3.14159265358979323846;

  Distortion_measures d;
  std::vector<double> mesh_area, sphere_area, chord_area;
  double mesh_total = 0, chord_total = 0;
  std::size_t corners = 0, nf = 0, ne = 0;
  for(auto f : faces(tm))
  {
    auto h = halfedge(f, tm);
    const Eigen::Vector3d p[3] = {mesh(source(h, tm)), mesh(target(h, tm)), mesh(target(next(h, tm), tm))};
    const Eigen::Vector3d q[3] = {sphere(source(h, tm)), sphere(target(h, tm)), sphere(target(next(h, tm), tm))};
    for(int k = 0; k < 3; ++k)
      internal::accumulate(d.angle, to_degrees * std::abs(internal::spherical_angle(q[k], q[(k + 1) % 3], q[(k + 2) % 3])
                                                          - internal::planar_angle(p[k], p[(k + 1) % 3], p[(k + 2) % 3])),
                           corners);
    mesh_area.push_back(0.5 * (p[1] - p[0]).cross(p[2] - p[0]).norm());
    sphere_area.push_back(internal::solid_angle(q[0], q[1], q[2]));
    chord_area.push_back(0.5 * (q[1] - q[0]).cross(q[2] - q[0]).norm());
    mesh_total += mesh_area.back();
    chord_total += chord_area.back();
    internal::accumulate(d.quasi_conformal, internal::singular_value_ratio(p, q), nf);
  }
  nf = 0;
  for(std::size_t f = 0; f < mesh_area.size(); ++f)
  {
    internal::accumulate(d.area, internal::symmetric_ratio((sphere_area[f] / four_pi) / (mesh_area[f] / mesh_total)), nf);
    const double log_area = std::abs(std::log((chord_area[f] / chord_total) / (mesh_area[f] / mesh_total)));
    d.log_area.mean += log_area;
    d.log_area.max = (std::max)(d.log_area.max, log_area);
    d.log_area_weighted_mean += log_area * mesh_area[f] / mesh_total;
  }

  std::vector<double> mesh_length, sphere_length;
  double mesh_sum = 0, sphere_sum = 0;
  for(auto e : edges(tm))
  {
    const auto a = source(e, tm), b = target(e, tm);
    mesh_length.push_back((mesh(a) - mesh(b)).norm());
    sphere_length.push_back(std::atan2(sphere(a).cross(sphere(b)).norm(), sphere(a).dot(sphere(b))));
    mesh_sum += mesh_length.back();
    sphere_sum += sphere_length.back();
  }
  for(std::size_t e = 0; e < mesh_length.size(); ++e)
    internal::accumulate(d.length, internal::symmetric_ratio((sphere_length[e] / sphere_sum) / (mesh_length[e] / mesh_sum)), ne);

  if(corners > 0) d.angle.mean /= double(corners);
  if(nf > 0)
  {
    d.area.mean /= double(nf);
    d.log_area.mean /= double(nf);
    d.quasi_conformal.mean /= double(nf);
  }
  if(ne > 0) d.length.mean /= double(ne);
  return d;
}

} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_DISTORTION_H
