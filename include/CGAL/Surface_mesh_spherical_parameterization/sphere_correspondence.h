// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_SPHERE_CORRESPONDENCE_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_SPHERE_CORRESPONDENCE_H

/// \file sphere_correspondence.h

#include <CGAL/Surface_mesh_spherical_parameterization/Error_code.h>
#include <CGAL/Surface_mesh_spherical_parameterization/Sphere_point_location.h>
#include <CGAL/Surface_mesh_spherical_parameterization/make_icosphere.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {

/// \ingroup PkgSphericalParameterizationApplications
/// \brief a rotation from the sphere of a mesh A onto the sphere of a mesh B: the direction d of
/// A corresponds to `matrix` d on B.
struct Sphere_rotation
{
  Error_code status = OK;  ///< `OK`, or why there is no rotation
  std::string message;     ///< one line for the user
  /// the rotation, row by row (the identity by default)
  std::array<std::array<double, 3>, 3> matrix = {{{{1, 0, 0}}, {{0, 1, 0}}, {{0, 0, 1}}}};
  /// how well it fits: the root mean square angle, in radians, between the rotated landmarks of
  /// A and those of B (`rotation_from_landmarks()`), or the root mean square distance between
  /// the matched surface points, over the size of the surfaces (`best_sphere_rotation()`)
  double residual = 0;

  /// `true` if there is a rotation.
  bool is_valid() const { return status == OK; }
  /// `matrix` d
  std::array<double, 3> apply(const std::array<double, 3>& d) const
  {
    std::array<double, 3> r;
    for(int i = 0; i < 3; ++i) r[i] = matrix[i][0] * d[0] + matrix[i][1] * d[1] + matrix[i][2] * d[2];
    return r;
  }
  /// the inverse (transpose) of `matrix`, applied to d
  std::array<double, 3> apply_inverse(const std::array<double, 3>& d) const
  {
    std::array<double, 3> r;
    for(int i = 0; i < 3; ++i) r[i] = matrix[0][i] * d[0] + matrix[1][i] * d[1] + matrix[2][i] * d[2];
    return r;
  }
};

namespace internal {

inline Sphere_rotation rotation_failure(Error_code status, const std::string& message)
{
  Sphere_rotation r;
  r.status = status;
  r.message = message;
  return r;
}

// The rotation R that minimizes sum |R a_i - b_i|^2 (Kabsch): from the SVD of sum b_i a_i^T,
// with the sign that makes it proper. The second singular value is 0 when all a_i or all b_i
// lie on one line through the origin: then R is not unique.
inline bool kabsch(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b, Eigen::Matrix3d& R)
{
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  for(std::size_t i = 0; i < a.size(); ++i) M += b[i] * a[i].transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1 : 1;
  R = svd.matrixU() * D * svd.matrixV().transpose();
  return svd.singularValues()(1) > 1e-9 * svd.singularValues()(0);
}

inline Sphere_rotation to_rotation(const Eigen::Matrix3d& R, double residual, const std::string& message)
{
  Sphere_rotation r;
  for(int i = 0; i < 3; ++i)
    for(int j = 0; j < 3; ++j) r.matrix[i][j] = R(i, j);
  r.residual = residual;
  r.message = message;
  return r;
}

template <typename TriangleMesh, typename VertexSphereMap>
Eigen::Vector3d unit_direction(VertexSphereMap spm, typename boost::graph_traits<TriangleMesh>::vertex_descriptor v)
{
  const auto& p = get(spm, v);
  return Eigen::Vector3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())).normalized();
}

// The directions of an icosphere's vertices, in its order (neighbours close: short walks).
inline std::vector<Eigen::Vector3d> icosphere_directions(std::size_t level)
{
  Surface_mesh<Exact_predicates_inexact_constructions_kernel::Point_3> sphere;
  make_icosphere(level, sphere);
  std::vector<Eigen::Vector3d> d;
  for(auto v : vertices(sphere)) d.emplace_back(sphere.point(v).x(), sphere.point(v).y(), sphere.point(v).z());
  return d;
}

// The surface at the directions `d` of its map, centred and scaled to unit root mean square size.
template <typename Locator, typename VertexPointMap>
std::vector<Eigen::Vector3d> sample_surface(const Locator& locator, const VertexPointMap& vpm, const std::vector<Eigen::Vector3d>& d)
{
  std::vector<Eigen::Vector3d> p(d.size());
  typename Locator::Location where;
  locator.locate(d[0].x(), d[0].y(), d[0].z(), where);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for(std::size_t i = 0; i < d.size(); ++i)
  {
    locator.locate(d[i].x(), d[i].y(), d[i].z(), where.face, where);
    const auto q = locator.interpolate_point(where, vpm);
    p[i] = Eigen::Vector3d(CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z()));
    mean += p[i];
  }
  mean /= double(d.size());
  double size = 0;
  for(auto& x : p) size += (x - mean).squaredNorm();
  size = std::sqrt(size / double(d.size()));
  for(auto& x : p) x = (x - mean) / size;
  return p;
}

// The mean squared distance between the samples `pa` of A at `d` and B sampled at R d.
template <typename Locator, typename VertexPointMap>
double rotation_cost(const Locator& locate_b, const VertexPointMap& vpm_b, const Eigen::Matrix3d& R,
                     const std::vector<Eigen::Vector3d>& d, const std::vector<Eigen::Vector3d>& pa)
{
  std::vector<Eigen::Vector3d> rotated(d.size());
  for(std::size_t i = 0; i < d.size(); ++i) rotated[i] = R * d[i];
  const std::vector<Eigen::Vector3d> pb = sample_surface(locate_b, vpm_b, rotated);
  double sum = 0;
  for(std::size_t i = 0; i < d.size(); ++i) sum += (pa[i] - pb[i]).squaredNorm();
  return sum / double(d.size());
}

// The coarse search: rotations by multiples of 30 degrees about the axes of a level-2
// icosphere (one of each opposite pair), sorted by `cost`.
template <typename Cost>
std::vector<std::pair<double, Eigen::Matrix3d>> coarse_rotations(Cost cost)
{
  const double pi = 3.14159265358979323846;
  const std::vector<Eigen::Vector3d> axes = icosphere_directions(2);
  std::vector<std::pair<double, Eigen::Matrix3d>> candidates;
  for(std::size_t k = 0; k < axes.size(); ++k)
  {
    if(axes[k].z() < 0 || (axes[k].z() == 0 && (axes[k].y() < 0 || (axes[k].y() == 0 && axes[k].x() < 0))))
      continue;  // the opposite axis gives the same rotations
    for(int step = 0; step < 12; ++step)
    {
      const Eigen::Matrix3d R = Eigen::AngleAxisd(step * pi / 6, axes[k]).toRotationMatrix();
      candidates.emplace_back(cost(R), R);
    }
  }
  std::sort(candidates.begin(), candidates.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  return candidates;
}

// The pattern search from R: rotations by +-step about the three axes, the step halved from 8
// degrees down to 0.06 whenever none lowers `cost`. Returns the cost of the final R.
template <typename Cost>
double refine_rotation(Cost cost, Eigen::Matrix3d& R)
{
  const double pi = 3.14159265358979323846;
  double value = cost(R);
  for(double step = 8 * pi / 180; step > 0.06 * pi / 180; step /= 2)
    for(bool improved = true; improved;)
    {
      improved = false;
      for(int axis = 0; axis < 3 && !improved; ++axis)
        for(double sign : {1., -1.})
        {
          const Eigen::Matrix3d trial = Eigen::AngleAxisd(sign * step, Eigen::Vector3d::Unit(axis)).toRotationMatrix() * R;
          const double v = cost(trial);
          if(v < value)
          {
            value = v, R = trial, improved = true;
            break;
          }
        }
    }
  return value;
}

} // namespace internal

/// \ingroup PkgSphericalParameterizationApplications
/// \brief the rotation of the sphere of `tm_a` onto that of `tm_b` that best takes the landmark
/// vertices of A to theirs on B: the least-squares rotation (Kabsch) of their sphere directions.
///
/// `landmarks` holds pairs (index of a vertex of A, index of a vertex of B), indices in the
/// order of `vertices()`. The status is `ERROR_INVALID_PARAMETER`, with no rotation, if there
/// are fewer than three pairs, an index is out of range, a vertex is used by two pairs, or the
/// landmarks are numerically on one line through the centre (the rotation about that line is
/// then free); `ERROR_NOT_BIJECTIVE` if a map is not certified.
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam VertexSphereMap a model of `ReadablePropertyMap` from vertices to points
template <typename TriangleMeshA, typename VertexSphereMapA, typename TriangleMeshB, typename VertexSphereMapB>
Sphere_rotation rotation_from_landmarks(const TriangleMeshA& tm_a, VertexSphereMapA spm_a, const TriangleMeshB& tm_b,
                                        VertexSphereMapB spm_b,
                                        const std::vector<std::pair<std::size_t, std::size_t>>& landmarks)
{
  if(landmarks.size() < 3)
    return internal::rotation_failure(ERROR_INVALID_PARAMETER, "at least three landmark pairs are needed, "
                                                               + std::to_string(landmarks.size()) + " given");
  const std::vector<typename boost::graph_traits<TriangleMeshA>::vertex_descriptor> va(vertices(tm_a).begin(),
                                                                                       vertices(tm_a).end());
  const std::vector<typename boost::graph_traits<TriangleMeshB>::vertex_descriptor> vb(vertices(tm_b).begin(),
                                                                                       vertices(tm_b).end());
  std::set<std::size_t> used_a, used_b;
  std::vector<Eigen::Vector3d> a, b;
  for(const auto& pair : landmarks)
  {
    const std::string which = "landmark pair (" + std::to_string(pair.first) + ", " + std::to_string(pair.second) + ")";
    if(pair.first >= va.size() || pair.second >= vb.size())
      return internal::rotation_failure(ERROR_INVALID_PARAMETER, which + ": a vertex index is out of range (A has "
                                                                   + std::to_string(va.size()) + " vertices, B "
                                                                   + std::to_string(vb.size()) + ")");
    if(!used_a.insert(pair.first).second || !used_b.insert(pair.second).second)
      return internal::rotation_failure(ERROR_INVALID_PARAMETER, which + ": a vertex is already a landmark");
    a.push_back(internal::unit_direction<TriangleMeshA>(spm_a, va[pair.first]));
    b.push_back(internal::unit_direction<TriangleMeshB>(spm_b, vb[pair.second]));
  }
  if(!certify_spherical_embedding(tm_a, spm_a).is_bijective || !certify_spherical_embedding(tm_b, spm_b).is_bijective)
    return internal::rotation_failure(ERROR_NOT_BIJECTIVE, "a spherical map is not certified bijective");
  Eigen::Matrix3d R;
  if(!internal::kabsch(a, b, R))
    return internal::rotation_failure(ERROR_INVALID_PARAMETER, "the landmarks are too close to one line through the "
                                                               "centre of the sphere: the rotation about it is free");
  double sum = 0;
  for(std::size_t i = 0; i < a.size(); ++i)
  {
    const Eigen::Vector3d r = R * a[i];
    sum += CGAL::square(std::atan2(r.cross(b[i]).norm(), r.dot(b[i])));
  }
  const double residual = std::sqrt(sum / double(a.size()));
  return internal::to_rotation(R, residual, "rotation from " + std::to_string(a.size()) + " landmark pairs, "
                                              "root mean square angle " + std::to_string(residual) + " rad");
}

/// \ingroup PkgSphericalParameterizationApplications
/// \brief the rotation of the sphere of `tm_a` onto that of `tm_b`, without landmarks: the one
/// under which the two surfaces, sampled at the same directions, are closest.
///
/// Both surfaces are sampled at the 2,562 vertices of the icosphere of level 4 through their
/// maps (`Sphere_point_location`), centred and scaled to unit root mean square size. The cost of
/// a rotation R is the mean squared distance between the sample of A at d and the sample of B
/// at R d. Since B's samples at R d are needed, B is sampled at the rotated directions: the
/// search evaluates 972 rotations (about the 81 axes of the icosphere of level 2, by multiples
/// of 30 degrees) on the icosphere of level 2 (162 directions), then refines the best 4 by a
/// pattern search on the finer sampling, with steps from 8 degrees down to 0.06. The surfaces' own positions are
/// used as they are: meshes in different poses are compared in those poses.
///
/// The residual is the root mean square distance at the end, over the root mean square size.
/// The status is `ERROR_NOT_BIJECTIVE` if a map is not certified.
template <typename TriangleMeshA, typename VertexSphereMapA, typename TriangleMeshB, typename VertexSphereMapB>
Sphere_rotation best_sphere_rotation(const TriangleMeshA& tm_a, VertexSphereMapA spm_a, const TriangleMeshB& tm_b,
                                     VertexSphereMapB spm_b)
{
  const Sphere_point_location<TriangleMeshA, VertexSphereMapA> locate_a(tm_a, spm_a);
  const Sphere_point_location<TriangleMeshB, VertexSphereMapB> locate_b(tm_b, spm_b);
  if(locate_a.status() != OK || locate_b.status() != OK)
    return internal::rotation_failure(ERROR_NOT_BIJECTIVE, "a spherical map is not certified bijective");
  const auto vpm_a = get_const_property_map(CGAL::vertex_point, tm_a);
  const auto vpm_b = get_const_property_map(CGAL::vertex_point, tm_b);

  const std::vector<Eigen::Vector3d> coarse = internal::icosphere_directions(2), fine = internal::icosphere_directions(4);
  const std::vector<Eigen::Vector3d> coarse_a = internal::sample_surface(locate_a, vpm_a, coarse);
  const std::vector<Eigen::Vector3d> fine_a = internal::sample_surface(locate_a, vpm_a, fine);
  auto cost = [&](const Eigen::Matrix3d& R, const std::vector<Eigen::Vector3d>& d, const std::vector<Eigen::Vector3d>& pa) {
    return internal::rotation_cost(locate_b, vpm_b, R, d, pa);
  };
  const auto candidates = internal::coarse_rotations([&](const Eigen::Matrix3d& R) { return cost(R, coarse, coarse_a); });
  // The pattern search from the best few.
  double best = HUGE_VAL;
  Eigen::Matrix3d best_R = Eigen::Matrix3d::Identity();
  for(std::size_t c = 0; c < (std::min)(candidates.size(), std::size_t(4)); ++c)
  {
    Eigen::Matrix3d R = candidates[c].second;
    const double value = internal::refine_rotation([&](const Eigen::Matrix3d& T) { return cost(T, fine, fine_a); }, R);
    if(value < best) best = value, best_R = R;
  }
  const double residual = std::sqrt(best);
  return internal::to_rotation(best_R, residual, "best rotation on the sphere, root mean square distance "
                                                   + std::to_string(residual) + " of the size");
}

/// \ingroup PkgSphericalParameterizationApplications
/// \brief transfers a per-vertex attribute of `tm_a` to the vertices of `tm_b` through their
/// certified maps and a rotation between them: each vertex of B takes the value of A at the
/// direction that `rotation` sends onto its own, interpolated in the face of A's map there
/// (`Sphere_point_location::interpolate()`).
///
/// \returns `OK`; `ERROR_NOT_BIJECTIVE` if a map is not certified, `ERROR_INVALID_PARAMETER` if
/// `rotation` is not valid; then `attribute_b` is not written.
///
/// \tparam AttributeMapA a model of `ReadablePropertyMap` from the vertices of A to an arithmetic
///         type (`double`, an Eigen vector, ...)
/// \tparam AttributeMapB a model of `WritablePropertyMap` from the vertices of B to that type
template <typename TriangleMeshA, typename VertexSphereMapA, typename AttributeMapA, typename TriangleMeshB,
          typename VertexSphereMapB, typename AttributeMapB>
Error_code transfer_attribute(const TriangleMeshA& tm_a, VertexSphereMapA spm_a, AttributeMapA attribute_a,
                              const TriangleMeshB& tm_b, VertexSphereMapB spm_b, const Sphere_rotation& rotation,
                              AttributeMapB attribute_b)
{
  if(!rotation.is_valid()) return ERROR_INVALID_PARAMETER;
  const Sphere_point_location<TriangleMeshA, VertexSphereMapA> locator(tm_a, spm_a);
  if(locator.status() != OK || !certify_spherical_embedding(tm_b, spm_b).is_bijective) return ERROR_NOT_BIJECTIVE;
  typedef typename boost::property_traits<AttributeMapB>::value_type Value;
  typedef typename boost::graph_traits<TriangleMeshB>::vertex_descriptor vertex_descriptor;
  std::vector<std::pair<vertex_descriptor, Value>> values;
  typename Sphere_point_location<TriangleMeshA, VertexSphereMapA>::Location where;
  bool first = true;
  for(vertex_descriptor v : vertices(tm_b))
  {
    const Eigen::Vector3d d = internal::unit_direction<TriangleMeshB>(spm_b, v);
    const std::array<double, 3> x = rotation.apply_inverse({{d.x(), d.y(), d.z()}});
    const bool located = first ? locator.locate(x[0], x[1], x[2], where) : locator.locate(x[0], x[1], x[2], where.face, where);
    CGAL_assertion(located);  // the map is certified and x a unit vector
    CGAL_USE(located);
    first = false;
    values.emplace_back(v, Value(locator.interpolate(where, attribute_a)));
  }
  for(const auto& value : values) put(attribute_b, value.first, value.second);
  return OK;
}

} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_SPHERE_CORRESPONDENCE_H
