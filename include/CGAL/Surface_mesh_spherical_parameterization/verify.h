// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_VERIFY_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_VERIFY_H

/// \file verify.h

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>

#include <cmath>
#include <cstddef>
#include <random>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {

/// \ingroup PkgSphericalParameterizationCertificate
/// \brief the exact certificate of a spherical embedding.
///
/// A face (a, b, c) is positive when det[a, b, c] > 0, i.e. counter-clockwise seen from outside
/// the sphere, decided exactly on the stored doubles. The degree is the signed number of faces
/// whose cone from the origin contains a generic probe direction. All faces positive and
/// degree 1 imply that every generic point of the sphere is covered exactly once: a bijective
/// spherical triangulation (with geodesic edges, by radial projection of the faces).
struct Certificate
{
  std::size_t faces = 0;             ///< number of faces tested
  std::size_t positive = 0;          ///< positively oriented faces
  std::size_t negative = 0;          ///< negatively oriented (inverted) faces
  std::size_t degenerate = 0;        ///< faces whose corners are coplanar with the origin
  std::size_t invalid_positions = 0; ///< vertices at the origin or with a non-finite coordinate
  long degree = 0;                   ///< covering degree (meaningful when `invalid_positions == 0`)
  bool is_bijective = false;         ///< the verdict: all faces positive and degree 1

  /// returns a one-line verdict, e.g. `"bijective"` or `"not bijective: 12 negative faces"`.
  std::string verdict() const
  {
    if(is_bijective) return "bijective";
    std::string s = "not bijective:";
    if(invalid_positions > 0) s += " " + std::to_string(invalid_positions) + " invalid vertex positions;";
    if(negative > 0) s += " " + std::to_string(negative) + " negative faces;";
    if(degenerate > 0) s += " " + std::to_string(degenerate) + " degenerate faces;";
    if(invalid_positions == 0) s += " covering degree " + std::to_string(degree);
    return s;
  }
};

/// \ingroup PkgSphericalParameterizationCertificate
/// \brief certifies, with exact predicates, that the positions in `spm` form a bijective
/// spherical embedding of `tm`.
///
/// Positions need not lie exactly on the unit sphere: the signs tested are invariant under
/// positive rescaling of each vertex. Orientation follows the halfedge order of each face.
/// Cost: O(F) orientation tests, nearly all decided by CGAL's floating-point filter.
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam VertexSphereMap a model of `ReadablePropertyMap` from vertices to points with
///         `x()`, `y()`, `z()` convertible to `double`
/// \tparam NamedParameters a sequence of named parameters
/// \param tm the mesh
/// \param spm the sphere positions
/// \param np optional named parameters
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{the traits whose exact `Orientation_3` decides the signs}
///     \cgalParamType{a model of `Kernel` with exact predicates}
///     \cgalParamDefault{`CGAL::Exact_predicates_inexact_constructions_kernel`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <typename TriangleMesh, typename VertexSphereMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
Certificate certify_spherical_embedding(const TriangleMesh& tm, VertexSphereMap spm,
                                        const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef typename internal_np::Lookup_named_param_def<internal_np::geom_traits_t, NamedParameters,
                                                       Exact_predicates_inexact_constructions_kernel>::type GT;
  typedef typename GT::Point_3 P;
  const GT gt = choose_parameter<GT>(get_parameter(np, internal_np::geom_traits));
  const auto orientation = gt.orientation_3_object();
  const P o(CGAL::ORIGIN);

  Certificate c;
  std::vector<std::array<P, 3>> tri;
  for(auto f : faces(tm))
  {
    auto h = halfedge(f, tm);
    std::array<P, 3> t;
    bool valid = true;
    for(int k = 0; k < 3; ++k, h = next(h, tm))
    {
      const auto& q = get(spm, target(h, tm));
      const double x = CGAL::to_double(q.x()), y = CGAL::to_double(q.y()), z = CGAL::to_double(q.z());
      valid = valid && std::isfinite(x) && std::isfinite(y) && std::isfinite(z) && (x != 0 || y != 0 || z != 0);
      t[k] = P(x, y, z);
    }
    ++c.faces;
    if(!valid) { ++c.degenerate; continue; }
    switch(orientation(o, t[0], t[1], t[2]))
    {
      case CGAL::POSITIVE: ++c.positive; break;
      case CGAL::NEGATIVE: ++c.negative; break;
      default: ++c.degenerate;
    }
    tri.push_back(t);
  }
  for(auto v : vertices(tm))
  {
    const auto& q = get(spm, v);
    const double x = CGAL::to_double(q.x()), y = CGAL::to_double(q.y()), z = CGAL::to_double(q.z());
    if(!(std::isfinite(x) && std::isfinite(y) && std::isfinite(z)) || (x == 0 && y == 0 && z == 0))
      ++c.invalid_positions;
  }
  if(c.invalid_positions > 0) return c;

  // Signed count of the faces whose cone contains a probe direction; a probe on the boundary
  // of some cone (a zero test where the other tests agree) is replaced by another.
  std::mt19937 random(12345);
  std::normal_distribution<double> gauss;
  for(int attempt = 0; attempt < 64; ++attempt)
  {
    const P p(gauss(random), gauss(random), gauss(random));
    long degree = 0;
    bool generic = true;
    for(const auto& t : tri)
    {
      const CGAL::Orientation face = orientation(o, t[0], t[1], t[2]);
      if(face == CGAL::ZERO) continue;
      const CGAL::Orientation s0 = orientation(o, t[0], t[1], p), s1 = orientation(o, t[1], t[2], p),
                              s2 = orientation(o, t[2], t[0], p);
      const int zeros = (s0 == CGAL::ZERO) + (s1 == CGAL::ZERO) + (s2 == CGAL::ZERO);
      if(zeros > 0)
      {
        const bool agree = (s0 == CGAL::ZERO || s0 == face) && (s1 == CGAL::ZERO || s1 == face)
                           && (s2 == CGAL::ZERO || s2 == face);
        if(agree) { generic = false; break; }
        continue;
      }
      if(s0 == face && s1 == face && s2 == face) degree += (face == CGAL::POSITIVE ? 1 : -1);
    }
    if(generic)
    {
      c.degree = degree;
      c.is_bijective = c.negative == 0 && c.degenerate == 0 && degree == 1;
      return c;
    }
  }
  return c;
}

} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_VERIFY_H
