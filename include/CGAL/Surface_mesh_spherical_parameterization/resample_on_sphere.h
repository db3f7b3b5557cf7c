// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_RESAMPLE_ON_SPHERE_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_RESAMPLE_ON_SPHERE_H

/// \file resample_on_sphere.h

#include <CGAL/Surface_mesh_spherical_parameterization/Error_code.h>
#include <CGAL/Surface_mesh_spherical_parameterization/Sphere_point_location.h>
#include <CGAL/Surface_mesh_spherical_parameterization/make_icosphere.h>
#include <CGAL/Surface_mesh_spherical_parameterization/named_parameters.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <array>
#include <cmath>
#include <limits>
#include <new>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {

/// \ingroup PkgSphericalParameterizationApplications
/// \brief the outcome of `resample_on_sphere()`.
struct Resampling_report
{
  Error_code status = OK;     ///< `OK`, or why nothing was written
  std::string message;        ///< one line for the user
  std::size_t vertices = 0;   ///< vertices of the output mesh
  std::size_t faces = 0;      ///< faces of the output mesh
  std::size_t walk_steps = 0; ///< faces visited by the point location, over all its walks

  /// `true` if the output mesh was written.
  bool is_valid() const { return status == OK; }
};

namespace internal {

inline Resampling_report resampling_failure(Error_code status, const std::string& message)
{
  Resampling_report report;
  report.status = status;
  report.message = message;
  return report;
}

// The failure report if `sampling` cannot be resampled on within `limit` bytes (empty, not a triangle mesh, or a
// vertex that is isolated or no direction), else a report with status `OK`, to be filled by the caller.
template <typename SamplingMesh>
Resampling_report check_sampling(const SamplingMesh& sampling, std::size_t limit)
{
  typedef boost::graph_traits<SamplingMesh> SGT;
  const std::size_t n = num_vertices(sampling);
  if(n == 0 || num_faces(sampling) == 0 || !is_triangle_mesh(sampling))
    return resampling_failure(ERROR_INVALID_PARAMETER, "the sampling mesh is empty or not a triangle mesh");
  if(resampling_memory_estimate(n) > limit)
    return resampling_failure(
      ERROR_MEMORY_LIMIT, "the sampling needs about " + std::to_string(resampling_memory_estimate(n) >> 20) +
                            " MB, more than the limit of " + std::to_string(limit >> 20) + " MB");

  const auto directions = get_const_property_map(CGAL::vertex_point, sampling);
  for(typename SGT::vertex_descriptor v : vertices(sampling))
  {
    const auto& d = get(directions, v);
    if(halfedge(v, sampling) == SGT::null_halfedge()
       || !is_direction(CGAL::to_double(d.x()), CGAL::to_double(d.y()), CGAL::to_double(d.z())))
      return resampling_failure(ERROR_INVALID_PARAMETER, "a vertex of the sampling mesh is isolated, at "
                                                         "the origin or has a coordinate that is not finite");
  }
  return Resampling_report();
}

// Fills `points`, by vertex index, with the mesh point that `locator`'s map sends to each direction of `sampling`;
// returns the faces visited by the walks, breadth-first so that each starts from a neighbour's face (a few steps).
template <typename SamplingMesh, typename VertexIndexMap, typename TriangleMesh, typename VertexSphereMap,
          typename VertexPointMap, typename OutputPoint>
std::size_t locate_sampling(const SamplingMesh& sampling, const VertexIndexMap& vim,
                            const Sphere_point_location<TriangleMesh, VertexSphereMap>& locator,
                            const VertexPointMap& vpm, std::vector<OutputPoint>& points)
{
  typedef boost::graph_traits<SamplingMesh> SGT;
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  const face_descriptor no_face = boost::graph_traits<TriangleMesh>::null_face();
  const std::size_t n = num_vertices(sampling);
  const auto directions = get_const_property_map(CGAL::vertex_point, sampling);
  std::vector<face_descriptor> found(n, no_face);
  std::vector<typename SGT::vertex_descriptor> queue;
  std::vector<char> queued(n, 0);
  queue.reserve(n);
  std::size_t walk_steps = 0;
  for(typename SGT::vertex_descriptor seed : vertices(sampling))
  {
    if(queued[get(vim, seed)]) continue;
    queued[get(vim, seed)] = 1;
    queue.push_back(seed);
    for(std::size_t head = queue.size() - 1; head < queue.size(); ++head)
    {
      const typename SGT::vertex_descriptor v = queue[head];
      const auto& d = get(directions, v);
      const double x = CGAL::to_double(d.x()), y = CGAL::to_double(d.y()), z = CGAL::to_double(d.z());
      typename Sphere_point_location<TriangleMesh, VertexSphereMap>::Location where;
      face_descriptor hint = no_face;
      for(typename SGT::vertex_descriptor w : vertices_around_target(halfedge(v, sampling), sampling))
        if(found[get(vim, w)] != no_face) hint = found[get(vim, w)];
      const bool located =
        hint == no_face ? locator.locate(x, y, z, where) : locator.locate(x, y, z, hint, where, &walk_steps);
      CGAL_assertion(located);  // the map is certified and the direction checked
      CGAL_USE(located);
      found[get(vim, v)] = where.face;
      const auto p = locator.interpolate_point(where, vpm);
      points[get(vim, v)] = OutputPoint(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
      for(typename SGT::vertex_descriptor w : vertices_around_target(halfedge(v, sampling), sampling))
        if(!queued[get(vim, w)])
        {
          queued[get(vim, w)] = 1;
          queue.push_back(w);
        }
    }
  }
  return walk_steps;
}

// The faces of `sampling` as triples of vertex indices, the polygon soup of the output mesh.
template <typename SamplingMesh, typename VertexIndexMap>
std::vector<std::array<std::size_t, 3>> sampling_triangles(const SamplingMesh& sampling, const VertexIndexMap& vim)
{
  typedef boost::graph_traits<SamplingMesh> SGT;
  std::vector<std::array<std::size_t, 3>> triangles;
  triangles.reserve(num_faces(sampling));
  for(typename SGT::face_descriptor f : faces(sampling))
  {
    const typename SGT::halfedge_descriptor h = halfedge(f, sampling);
    triangles.push_back({{get(vim, source(h, sampling)), get(vim, target(h, sampling)),
                          get(vim, target(next(h, sampling), sampling))}});
  }
  return triangles;
}

} // namespace internal

/// \ingroup PkgSphericalParameterizationApplications
/// \brief resamples the surface of `tm` on the connectivity of `sampling`, through the
/// spherical map `spm`: each vertex of `sampling`, read as a direction from the origin, is
/// located in the map (`Sphere_point_location`), and the output vertex is the point of `tm`
/// that the map sends there, interpolated with the barycentric coordinates of its face.
///
/// The output is `sampling`'s connectivity (a closed genus-0 mesh when `sampling` is one, for
/// example `make_icosphere()`), with the vertices in the order of `vertices(sampling)`; the
/// directions of `sampling` are then a spherical map of the output. How close it is to `tm`
/// depends on the map: where the map squeezes a part of `tm`, few directions fall there and the
/// part is lost; a map of low area distortion (`Area_preserving_optimizer`) spreads the
/// samples with the area. `CGAL::Polygon_mesh_processing::bounded_error_Hausdorff_distance()`
/// measures it.
///
/// Nothing is written to `out` unless the status is `OK`. The status is
/// - `ERROR_NOT_BIJECTIVE` if the exact certificate rejects `spm`;
/// - `ERROR_INVALID_PARAMETER` if `sampling` is empty, is not a triangle mesh, or has a vertex at
///   the origin or with a coordinate that is not finite;
/// - `ERROR_MEMORY_LIMIT` if `resampling_memory_estimate()` of the vertices of `sampling` exceeds
///   `memory_limit`, or the allocation fails.
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam VertexSphereMap a model of `ReadablePropertyMap` from the vertices of `tm` to points
///         with `x()`, `y()`, `z()`
/// \tparam SamplingMesh a model of `FaceListGraph` whose vertex points are directions
/// \tparam OutputMesh a model of `MutableFaceGraph`
///
/// \param tm the mesh to resample
/// \param spm its spherical map, certified bijective
/// \param sampling the sampling directions and their connectivity
/// \param out the output mesh, cleared first when the status is `OK`
/// \param np an optional sequence of named parameters among:
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the positions of the vertices of `tm`}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{memory_limit}
///     \cgalParamDescription{the memory the caller allows, in bytes}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{no limit but that of the allocator}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <typename TriangleMesh, typename VertexSphereMap, typename SamplingMesh, typename OutputMesh,
          typename NamedParameters = parameters::Default_named_parameters>
Resampling_report resample_on_sphere(const TriangleMesh& tm, VertexSphereMap spm, const SamplingMesh& sampling,
                                     OutputMesh& out, const NamedParameters& np = parameters::default_values())
{
  typedef Sphere_point_location<TriangleMesh, VertexSphereMap> Locator;
  const std::size_t limit = parameters::choose_parameter(parameters::get_parameter(np, smsp_np::memory_limit),
                                                         std::numeric_limits<std::size_t>::max());
  Resampling_report report = internal::check_sampling(sampling, limit);
  if(!report.is_valid()) return report;

  const auto vpm = parameters::choose_parameter(parameters::get_parameter(np, internal_np::vertex_point),
                                                get_const_property_map(CGAL::vertex_point, tm));
  typedef typename boost::property_traits<typename GetVertexPointMap<OutputMesh>::type>::value_type Output_point;
  bool cleared = false;
  try
  {
    const Locator locator(tm, spm);
    if(locator.status() != OK)
      return internal::resampling_failure(ERROR_NOT_BIJECTIVE,
                                          "the spherical map is " + locator.certificate().verdict());
    const auto vim = get_initialized_vertex_index_map(sampling);
    std::vector<Output_point> points(num_vertices(sampling));
    report.walk_steps = internal::locate_sampling(sampling, vim, locator, vpm, points);
    const std::vector<std::array<std::size_t, 3>> triangles = internal::sampling_triangles(sampling, vim);

    cleared = true;
    clear(out);
    Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, triangles, out);
    report.vertices = num_vertices(out);
    report.faces = num_faces(out);
    report.message = "resampled on " + std::to_string(report.vertices) + " vertices";
    return report;
  }
  catch(const std::bad_alloc&)
  {
    if(cleared) clear(out);
    return internal::resampling_failure(ERROR_MEMORY_LIMIT, "out of memory while resampling");
  }
}

} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_RESAMPLE_ON_SPHERE_H
