// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_MAKE_ICOSPHERE_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_MAKE_ICOSPHERE_H

/// \file make_icosphere.h

#include <CGAL/Surface_mesh_spherical_parameterization/Error_code.h>
#include <CGAL/Surface_mesh_spherical_parameterization/named_parameters.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <new>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {

/// \ingroup PkgSphericalParameterizationApplications
/// \brief the number of vertices of the icosphere of `level`: 10 * 4^level + 2 (42 at level 1,
/// 40,962 at level 6); 0 past level 13, where its 60 * 4^level halfedges no longer fit the
/// 32-bit indices of `Surface_mesh`.
inline std::size_t icosphere_vertices(std::size_t level)
{
  return level > 13 ? 0 : 10 * (std::size_t(1) << (2 * level)) + 2;
}

/// \ingroup PkgSphericalParameterizationApplications
/// \brief the memory, in bytes, that `make_icosphere()` and `resample_on_sphere()` together
/// need for a sampling mesh of `vertices` vertices (an upper estimate: the sampling mesh, the
/// output mesh and the construction's tables, as measured on `Surface_mesh`).
inline std::size_t resampling_memory_estimate(std::size_t vertices) { return 64 * 1024 * 1024 + 700 * vertices; }

/// \ingroup PkgSphericalParameterizationApplications
/// \brief builds the icosphere of `level`: the icosahedron inscribed in the unit sphere, each
/// triangle split `level` times into four at the edge midpoints, every new vertex projected
/// onto the sphere. It is closed, genus 0 and oriented outward, and its vertex positions are
/// unit vectors, so it is both a mesh and a spherical map of itself: the sampling of
/// `resample_on_sphere()`.
///
/// `out` is cleared first. Nothing is written if the level is too large: then the status is
/// `ERROR_MEMORY_LIMIT` (`resampling_memory_estimate()` of `icosphere_vertices(level)` exceeds
/// the limit, or the allocation fails).
///
/// \tparam PolygonMesh a model of `MutableFaceGraph`
///
/// \param level the number of subdivisions: 0 gives the icosahedron
/// \param out the output mesh
/// \param np an optional sequence of named parameters among:
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{memory_limit}
///     \cgalParamDescription{the memory the caller allows, in bytes}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{no limit but that of the allocator}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the positions of the vertices of `out`}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, out)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <typename PolygonMesh, typename NamedParameters = parameters::Default_named_parameters>
Error_code make_icosphere(std::size_t level, PolygonMesh& out, const NamedParameters& np = parameters::default_values())
{
  const std::size_t limit =
    parameters::choose_parameter(parameters::get_parameter(np, smsp_np::memory_limit), std::numeric_limits<std::size_t>::max());
  const std::size_t n = icosphere_vertices(level);
  if(n == 0 || resampling_memory_estimate(n) > limit) return ERROR_MEMORY_LIMIT;

  typedef typename GetVertexPointMap<PolygonMesh, NamedParameters>::type Vpm;
  typedef typename boost::property_traits<Vpm>::value_type Point;
  typedef std::array<std::uint32_t, 3> Triangle;
  try
  {
    // The icosahedron of the golden ratio, normalized.
    const double t = (1 + std::sqrt(5.)) / 2, s = 1 / std::sqrt(1 + t * t);
    std::vector<std::array<double, 3>> points = {
      {{-1, t, 0}}, {{1, t, 0}},  {{-1, -t, 0}}, {{1, -t, 0}}, {{0, -1, t}}, {{0, 1, t}},
      {{0, -1, -t}}, {{0, 1, -t}}, {{t, 0, -1}},  {{t, 0, 1}},  {{-t, 0, -1}}, {{-t, 0, 1}}};
    for(auto& p : points)
      for(double& c : p) c *= s;
    std::vector<Triangle> triangles = {{{0, 11, 5}}, {{0, 5, 1}},  {{0, 1, 7}},   {{0, 7, 10}}, {{0, 10, 11}},
                                       {{1, 5, 9}},  {{5, 11, 4}}, {{11, 10, 2}}, {{10, 7, 6}}, {{7, 1, 8}},
                                       {{3, 9, 4}},  {{3, 4, 2}},  {{3, 2, 6}},   {{3, 6, 8}},  {{3, 8, 9}},
                                       {{4, 9, 5}},  {{2, 4, 11}}, {{6, 2, 10}},  {{8, 6, 7}},  {{9, 8, 1}}};
    points.reserve(n);
    for(std::size_t k = 0; k < level; ++k)
    {
      // One midpoint per edge, shared by the two triangles of the edge.
      std::unordered_map<std::uint64_t, std::uint32_t> midpoints;
      midpoints.reserve(triangles.size() * 3 / 2);
      auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
        const std::uint64_t key = (std::uint64_t((std::min)(a, b)) << 32) | (std::max)(a, b);
        const auto found = midpoints.emplace(key, std::uint32_t(points.size()));
        if(found.second)
        {
          std::array<double, 3> m;
          for(int c = 0; c < 3; ++c) m[c] = points[a][c] + points[b][c];
          const double length = std::sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
          for(double& c : m) c /= length;
          points.push_back(m);
        }
        return found.first->second;
      };
      std::vector<Triangle> finer;
      finer.reserve(4 * triangles.size());
      for(const Triangle& f : triangles)
      {
        const std::uint32_t ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
        finer.push_back({{f[0], ab, ca}});
        finer.push_back({{ab, f[1], bc}});
        finer.push_back({{ca, bc, f[2]}});
        finer.push_back({{ab, bc, ca}});
      }
      triangles.swap(finer);
    }
    std::vector<Point> positions;
    positions.reserve(points.size());
    for(const auto& p : points) positions.emplace_back(p[0], p[1], p[2]);
    points = {};
    clear(out);
    Polygon_mesh_processing::polygon_soup_to_polygon_mesh(
      positions, triangles, out, parameters::default_values(),
      parameters::vertex_point_map(parameters::choose_parameter(parameters::get_parameter(np, internal_np::vertex_point),
                                                                get_property_map(CGAL::vertex_point, out))));
  }
  catch(const std::bad_alloc&)
  {
    clear(out);
    return ERROR_MEMORY_LIMIT;
  }
  return OK;
}

} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_MAKE_ICOSPHERE_H
