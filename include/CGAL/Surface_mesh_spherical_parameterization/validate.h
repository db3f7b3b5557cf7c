// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_VALIDATE_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_VALIDATE_H

/// \file validate.h

#include <CGAL/Surface_mesh_spherical_parameterization/Error_code.h>

#include <CGAL/Dynamic_property_map.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <string>
#include <tuple>
#include <vector>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {

/// \ingroup PkgSphericalParameterizationValidation
/// \brief the outcome of validating an input: a status, a precise message, and what was counted.
struct Validation_report
{
  Error_code status = OK;       ///< `OK` when the input is a closed genus-0 triangle mesh
  std::string message;          ///< a one-line explanation naming the offending element
  std::size_t vertices = 0;     ///< number of vertices
  std::size_t faces = 0;        ///< number of faces
  std::size_t edges = 0;        ///< number of edges (when the faces were examined)
  long genus = -1;              ///< genus, when the mesh is closed, manifold and connected; -1 otherwise

  /// returns `true` if `status == OK`.
  bool is_valid() const { return status == OK; }
};

namespace internal {

inline Validation_report fail(Validation_report r, Error_code c, const std::string& detail)
{
  r.status = c;
  r.message = std::string(get_error_message(c)) + ": " + detail;
  return r;
}

// Union-find with path halving: the connected components of a polygon soup, which has no
// halfedge graph for Polygon_mesh_processing::connected_components().
struct Union_find
{
  std::vector<std::size_t> parent;
  explicit Union_find(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  std::size_t find(std::size_t i) { while(parent[i] != i) i = parent[i] = parent[parent[i]]; return i; }
  void unite(std::size_t a, std::size_t b) { parent[find(a)] = find(b); }
};

template <typename Point>
bool is_finite_point(const Point& p)
{
  return std::isfinite(CGAL::to_double(p.x())) && std::isfinite(CGAL::to_double(p.y()))
      && std::isfinite(CGAL::to_double(p.z()));
}

// Exact zero-area test on the double coordinates, whatever the kernel: the weights and the
// solvers work on doubles, so a face that rounding flattens is degenerate for them
// (Polygon_mesh_processing::is_degenerate_triangle_face() tests the kernel's own values).
template <typename Point>
bool is_degenerate_triangle(const Point& a, const Point& b, const Point& c)
{
  typedef Exact_predicates_inexact_constructions_kernel::Point_3 P;
  auto to_p = [](const Point& p) { return P(CGAL::to_double(p.x()), CGAL::to_double(p.y()),
                                            CGAL::to_double(p.z())); };
  return CGAL::collinear(to_p(a), to_p(b), to_p(c));
}

inline std::string genus_detail(long chi)
{
  return "genus " + std::to_string((2 - chi) / 2) + " (Euler characteristic V - E + F = "
         + std::to_string(chi) + ")";
}

// The steps of validate_polygon_soup(), in the order of the error codes: each returns false
// with the first defect written into `r`.
inline bool failed(Validation_report& r, Error_code c, const std::string& detail)
{
  r = fail(r, c, detail);
  return false;
}

// Finite coordinates; faces of three distinct, existing vertices, copied into `tri`.
template <typename PointRange, typename PolygonRange>
bool soup_triangles(const PointRange& points, const PolygonRange& polygons, std::vector<std::array<std::size_t, 3>>& tri,
                    Validation_report& r)
{
  const std::size_t nv = points.size();
  for(std::size_t i = 0; i < nv; ++i)
    if(!is_finite_point(points[i]))
      return failed(r, ERROR_NON_FINITE_COORDINATE, "vertex " + std::to_string(i));

  std::size_t non_triangles = 0, first_non_triangle = 0, first_size = 0;
  for(std::size_t f = 0; f < polygons.size(); ++f)
  {
    for(auto v : polygons[f])
      if(static_cast<std::size_t>(v) >= nv)
        return failed(r, ERROR_INDEX_OUT_OF_RANGE,
                      "face " + std::to_string(f) + " uses vertex " + std::to_string(v)
                      + " but there are " + std::to_string(nv) + " vertices");
    if(polygons[f].size() != 3 && non_triangles++ == 0)
    {
      first_non_triangle = f;
      first_size = polygons[f].size();
    }
  }
  if(non_triangles > 0)
    return failed(r, ERROR_NOT_TRIANGLE_MESH,
                  std::to_string(non_triangles) + " of " + std::to_string(polygons.size())
                  + " faces are not triangles (face " + std::to_string(first_non_triangle)
                  + " has " + std::to_string(first_size) + " vertices)");

  tri.assign(polygons.size(), std::array<std::size_t, 3>());
  for(std::size_t f = 0; f < polygons.size(); ++f)
  {
    std::size_t k = 0;
    for(auto v : polygons[f]) tri[f][k++] = static_cast<std::size_t>(v);
    if(tri[f][0] == tri[f][1] || tri[f][1] == tri[f][2] || tri[f][2] == tri[f][0])
      return failed(r, ERROR_REPEATED_VERTEX_IN_FACE, "face " + std::to_string(f));
  }

  return true;
}

// Every edge has two faces that traverse it in opposite directions.
template <typename PointRange>
bool closed_oriented_edges(const PointRange& points, const std::vector<std::array<std::size_t, 3>>& tri,
                           Validation_report& r)
{
  const std::size_t nv = points.size();
  // Directed half-edges sorted by undirected edge: (min, max, forward?, face).
  std::vector<std::tuple<std::size_t, std::size_t, bool, std::size_t>> hes;
  hes.reserve(3 * tri.size());
  for(std::size_t f = 0; f < tri.size(); ++f)
    for(int k = 0; k < 3; ++k)
    {
      std::size_t a = tri[f][k], b = tri[f][(k + 1) % 3];
      hes.emplace_back(std::min(a, b), std::max(a, b), a < b, f);
    }
  std::sort(hes.begin(), hes.end());
  std::size_t n_edges = 0, non_manifold = 0, boundary = 0, misoriented = 0;
  std::string first_non_manifold, first_misoriented;
  for(std::size_t i = 0; i < hes.size();)
  {
    std::size_t j = i;
    while(j < hes.size() && std::get<0>(hes[j]) == std::get<0>(hes[i])
          && std::get<1>(hes[j]) == std::get<1>(hes[i]))
      ++j;
    const std::string edge = "(" + std::to_string(std::get<0>(hes[i])) + ", "
                             + std::to_string(std::get<1>(hes[i])) + ")";
    ++n_edges;
    if(j - i > 2 && non_manifold++ == 0)
      first_non_manifold = "edge " + edge + " has " + std::to_string(j - i) + " faces";
    else if(j - i == 1)
      ++boundary;
    else if(j - i == 2 && std::get<2>(hes[i]) == std::get<2>(hes[i + 1]) && misoriented++ == 0)
      first_misoriented = "faces " + std::to_string(std::get<3>(hes[i])) + " and "
                          + std::to_string(std::get<3>(hes[i + 1])) + " traverse edge " + edge
                          + " in the same direction";
    i = j;
  }
  r.edges = n_edges;
  if(non_manifold > 0)
    return failed(r, ERROR_NON_MANIFOLD_EDGE, std::to_string(non_manifold)
                  + " non-manifold edge(s); " + first_non_manifold);
  if(boundary > 0)
  {
    // Tell an unwelded soup (STL style) apart from a mesh with holes.
    std::vector<std::size_t> order(nv);
    std::iota(order.begin(), order.end(), 0);
    auto key = [&](std::size_t i) {
      return std::make_tuple(CGAL::to_double(points[i].x()), CGAL::to_double(points[i].y()),
                             CGAL::to_double(points[i].z()));
    };
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key(a) < key(b); });
    std::size_t duplicates = 0;
    for(std::size_t i = 1; i < nv; ++i)
      if(key(order[i]) == key(order[i - 1])) ++duplicates;
    std::string detail = std::to_string(boundary) + " of " + std::to_string(n_edges)
                         + " edges have a single face";
    if(duplicates > 0)
      detail += "; " + std::to_string(duplicates) + " vertices repeat the position of another"
                + (boundary == n_edges ? " (an unwelded triangle soup: merge duplicate vertices)" : "");
    return failed(r, ERROR_BOUNDARY, detail);
  }
  if(misoriented > 0)
    return failed(r, ERROR_INCONSISTENT_ORIENTATION, std::to_string(misoriented)
                  + " edge(s) with conflicting orientation; " + first_misoriented);

  return true;
}

// Every vertex is used, and its faces form one fan.
inline bool manifold_vertices(std::size_t nv, const std::vector<std::array<std::size_t, 3>>& tri, Validation_report& r)
{
  // Vertex links: in a closed, edge-manifold, oriented mesh the corner (a, b, c) at `a`
  // contributes the link edge b -> c; the link of a manifold vertex is one cycle.
  std::vector<std::size_t> first(nv + 1, 0);
  for(const auto& t : tri) for(auto v : t) ++first[v + 1];
  std::partial_sum(first.begin(), first.end(), first.begin());
  std::size_t isolated = 0, first_isolated = 0;
  for(std::size_t v = 0; v < nv; ++v)
    if(first[v] == first[v + 1] && isolated++ == 0) first_isolated = v;
  if(isolated > 0)
    return failed(r, ERROR_ISOLATED_VERTEX, std::to_string(isolated)
                  + " unreferenced vertices (first: vertex " + std::to_string(first_isolated) + ")");
  std::vector<std::pair<std::size_t, std::size_t>> link(first[nv]);
  {
    std::vector<std::size_t> fill(first.begin(), first.end() - 1);
    for(const auto& t : tri)
      for(int k = 0; k < 3; ++k)
        link[fill[t[k]]++] = std::make_pair(t[(k + 1) % 3], t[(k + 2) % 3]);
  }
  std::size_t pinched = 0, first_pinched = 0, first_fans = 0;
  for(std::size_t v = 0; v < nv; ++v)
  {
    auto b = link.begin() + first[v], e = link.begin() + first[v + 1];
    std::sort(b, e);
    std::vector<bool> seen(e - b, false);
    std::size_t fans = 0;
    for(std::size_t s = 0; s < seen.size(); ++s)
    {
      if(seen[s]) continue;
      ++fans;
      for(std::size_t k = s; !seen[k];)
      {
        seen[k] = true;
        auto it = std::lower_bound(b, e, std::make_pair(b[k].second, std::size_t(0)));
        if(it == e || it->first != b[k].second) break; // cannot happen when closed
        k = it - b;
      }
    }
    if(fans > 1 && pinched++ == 0) { first_pinched = v; first_fans = fans; }
  }
  if(pinched > 0)
    return failed(r, ERROR_NON_MANIFOLD_VERTEX, std::to_string(pinched)
                  + " non-manifold vertex(es); vertex " + std::to_string(first_pinched)
                  + " has " + std::to_string(first_fans) + " fans of faces");

  return true;
}

inline bool connected_genus_0(std::size_t nv, const std::vector<std::array<std::size_t, 3>>& tri, Validation_report& r)
{
  Union_find uf(nv);
  for(const auto& t : tri) { uf.unite(t[0], t[1]); uf.unite(t[1], t[2]); }
  std::size_t components = 0;
  for(std::size_t v = 0; v < nv; ++v) if(uf.find(v) == v) ++components;
  if(components > 1)
    return failed(r, ERROR_MULTIPLE_COMPONENTS, std::to_string(components) + " components");

  const long chi = long(nv) - long(r.edges) + long(tri.size());
  r.genus = (2 - chi) / 2;
  if(chi != 2)
    return failed(r, ERROR_GENUS, genus_detail(chi));

  return true;
}

template <typename PointRange>
bool no_degenerate_face(const PointRange& points, const std::vector<std::array<std::size_t, 3>>& tri,
                        Validation_report& r)
{
  std::size_t degenerate = 0, first_degenerate = 0;
  for(std::size_t f = 0; f < tri.size(); ++f)
    if(is_degenerate_triangle(points[tri[f][0]], points[tri[f][1]], points[tri[f][2]])
       && degenerate++ == 0)
      first_degenerate = f;
  if(degenerate > 0)
    return failed(r, ERROR_DEGENERATE_FACE, std::to_string(degenerate)
                  + " face(s) with collinear corners (first: face " + std::to_string(first_degenerate) + ")");
  return true;
}

} // namespace internal

/// \ingroup PkgSphericalParameterizationValidation
/// \brief checks that a polygon soup describes a closed, connected, manifold, consistently
/// oriented, genus-0 triangle mesh with finite coordinates and no zero-area face.
///
/// This is the check to run on data read from a file, because a halfedge data structure
/// cannot represent most defects (non-manifold edges, inconsistent orientation).
/// Checks run in the order of the enumerators of <code>#Error_code</code>; the first that fails is reported.
///
/// \tparam PointRange a random access range of points with `x()`, `y()`, `z()`
/// \tparam PolygonRange a random access range of ranges of vertex indices
template <typename PointRange, typename PolygonRange>
Validation_report validate_polygon_soup(const PointRange& points, const PolygonRange& polygons)
{
  Validation_report r;
  r.vertices = points.size();
  r.faces = polygons.size();
  if(points.size() == 0 || polygons.empty())
    return internal::fail(r, ERROR_EMPTY_MESH, std::to_string(points.size()) + " vertices and "
                             + std::to_string(polygons.size()) + " faces");
  std::vector<std::array<std::size_t, 3>> tri;
  if(internal::soup_triangles(points, polygons, tri, r) && internal::closed_oriented_edges(points, tri, r)
     && internal::manifold_vertices(points.size(), tri, r) && internal::connected_genus_0(points.size(), tri, r)
     && internal::no_degenerate_face(points, tri, r))
    r.message = get_error_message(OK);
  return r;
}

/// \ingroup PkgSphericalParameterizationValidation
/// \brief checks that a mesh is a closed, connected, manifold, genus-0 triangle mesh with
/// finite coordinates and no zero-area face.
///
/// \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`
/// \tparam NamedParameters a sequence of named parameters
///
/// \param tm the mesh
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `tm`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `%vertex_descriptor` as key type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <typename TriangleMesh,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
Validation_report validate_triangle_mesh(const TriangleMesh& tm,
                                         const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::face_descriptor face_descriptor;

  auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point),
                              get_const_property_map(CGAL::vertex_point, tm));
  Validation_report r;
  r.vertices = static_cast<std::size_t>(num_vertices(tm));
  r.faces = static_cast<std::size_t>(num_faces(tm));
  r.edges = static_cast<std::size_t>(num_edges(tm));
  if(r.vertices == 0 || r.faces == 0)
    return internal::fail(r, ERROR_EMPTY_MESH, std::to_string(r.vertices) + " vertices and "
                             + std::to_string(r.faces) + " faces");
  std::size_t i = 0;
  for(auto v : vertices(tm))
  {
    if(!internal::is_finite_point(get(vpm, v)))
      return internal::fail(r, ERROR_NON_FINITE_COORDINATE, "vertex " + std::to_string(i));
    if(halfedge(v, tm) == GT::null_halfedge())
      return internal::fail(r, ERROR_ISOLATED_VERTEX, "vertex " + std::to_string(i));
    ++i;
  }
  i = 0;
  for(face_descriptor f : faces(tm))
  {
    if(degree(f, tm) != 3)
      return internal::fail(r, ERROR_NOT_TRIANGLE_MESH, "face " + std::to_string(i) + " has "
                               + std::to_string(degree(f, tm)) + " vertices");
    ++i;
  }
  if(!CGAL::is_closed(tm))
  {
    std::size_t boundary = 0;
    for(halfedge_descriptor h : halfedges(tm)) boundary += is_border(h, tm);
    return internal::fail(r, ERROR_BOUNDARY, std::to_string(boundary) + " border halfedges");
  }

  // A vertex is manifold when circulating from halfedge(v) visits all its incoming halfedges.
  std::size_t incoming = 0, around = 0;
  for(halfedge_descriptor h : halfedges(tm)) { (void)h; ++incoming; }
  for(auto v : vertices(tm)) around += halfedges_around_target(v, tm).size();
  if(around != incoming)
    return internal::fail(r, ERROR_NON_MANIFOLD_VERTEX, std::to_string(incoming - around)
                             + " halfedges are not reached by circulating around their target");

  const std::size_t components = Polygon_mesh_processing::connected_components(
    tm, get(CGAL::dynamic_face_property_t<std::size_t>(), tm),
    CGAL::parameters::face_index_map(get_initialized_face_index_map(tm)));
  if(components > 1)
    return internal::fail(r, ERROR_MULTIPLE_COMPONENTS, std::to_string(components) + " components");

  const long chi = long(r.vertices) - long(r.edges) + long(r.faces);
  r.genus = (2 - chi) / 2;
  if(chi != 2)
    return internal::fail(r, ERROR_GENUS, internal::genus_detail(chi));

  i = 0;
  for(face_descriptor f : faces(tm))
  {
    halfedge_descriptor h = halfedge(f, tm);
    if(internal::is_degenerate_triangle(get(vpm, source(h, tm)), get(vpm, target(h, tm)),
                                        get(vpm, target(next(h, tm), tm))))
      return internal::fail(r, ERROR_DEGENERATE_FACE, "face " + std::to_string(i));
    ++i;
  }
  r.message = get_error_message(OK);
  return r;
}

} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_VALIDATE_H
