// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_SPHERE_POINT_LOCATION_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_SPHERE_POINT_LOCATION_H

/// \file Sphere_point_location.h

#include <CGAL/Surface_mesh_spherical_parameterization/Error_code.h>
#include <CGAL/Surface_mesh_spherical_parameterization/verify.h>

#include <CGAL/AABB_tree.h>
#include <CGAL/version.h>
// CGAL 6.0 renamed the AABB traits and primitives with a _3 suffix (the old headers warn).
#if CGAL_VERSION_NR >= 1060000000
#include <CGAL/AABB_traits_3.h>
#include <CGAL/AABB_triangle_primitive_3.h>
#else
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_triangle_primitive.h>
#endif
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <array>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {

namespace internal {

// A direction a locator accepts: finite and not zero.
inline bool is_direction(double x, double y, double z)
{
  return std::isfinite(x) && std::isfinite(y) && std::isfinite(z) && (x != 0 || y != 0 || z != 0);
}

} // namespace internal

/// \ingroup PkgSphericalParameterizationApplications
/// \brief where a direction lies in a spherical triangulation: in the interior of a face, on an
/// edge, or on a vertex.
enum class Location_type
{
  FACE,    ///< in the interior of the face
  EDGE,    ///< on an edge of the face: one barycentric coordinate is exactly 0
  VERTEX   ///< on a vertex of the face: two barycentric coordinates are exactly 0
};

/// \ingroup PkgSphericalParameterizationApplications
/// \brief the result of `Sphere_point_location::locate()`.
///
/// The barycentric coordinates are those of the point where the ray from the origin in the
/// direction meets the face's chord triangle (the flat triangle of its three sphere
/// positions), in the order of the vertices around `halfedge(face)`: the radial projection of
/// the chord triangle is the spherical triangle, so they parameterize it.
template <typename TriangleMesh>
struct Sphere_location
{
  /// the face type of the mesh
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  /// the vertex type of the mesh
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;

  face_descriptor face;                       ///< a face whose spherical triangle holds the direction
  std::array<vertex_descriptor, 3> vertices;  ///< its vertices, around `halfedge(face)`
  std::array<double, 3> barycentric = {{0, 0, 0}};  ///< non-negative, summing to 1
  Location_type type = Location_type::FACE;   ///< decided exactly
};

/// \ingroup PkgSphericalParameterizationApplications
/// \brief locates unit directions in a certified spherical triangulation: the face that holds
/// each, exactly (orientation predicates about the origin), and its barycentric coordinates.
///
/// Construction certifies the map (`certify_spherical_embedding()`) and, if it is bijective,
/// builds an AABB tree over the chord triangles and a grid of cells on the faces of the cube
/// (about one cell per face of the map), each with a face of the map near its centre. A
/// direction d lies in the spherical triangle (a, b, c) exactly when the three orientations of
/// (O, a, b, d), (O, b, c, d) and (O, c, a, d) are not negative. `locate()` walks to such a
/// face, crossing each time an edge whose great circle separates the face from d: from the face
/// of d's cell, or from a hint face (faster for queries that follow one another, as in a
/// resampling in order). A walk that takes too long hands over to the tree, which finds a chord
/// triangle that the ray from the origin along d meets, confirmed by the same predicates.
///
/// The mesh and the sphere map are referred to, not copied: they must outlive the locator and
/// stay unchanged.
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam VertexSphereMap a model of `ReadablePropertyMap` from vertices to points with `x()`,
///         `y()`, `z()` (the sphere positions)
template <typename TriangleMesh, typename VertexSphereMap>
class Sphere_point_location
{
  typedef Exact_predicates_inexact_constructions_kernel K;
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  typedef typename std::vector<K::Triangle_3>::const_iterator Triangle_iterator;
#if CGAL_VERSION_NR >= 1060000000
  typedef CGAL::AABB_triangle_primitive_3<K, Triangle_iterator> Primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits_3<K, Primitive>> Tree;
#else
  typedef CGAL::AABB_triangle_primitive<K, Triangle_iterator> Primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>> Tree;
#endif

public:
  /// the location type
  typedef Sphere_location<TriangleMesh> Location;

  /// certifies the map and, if it is bijective, builds the search structure.
  Sphere_point_location(const TriangleMesh& tm, VertexSphereMap spm) : m_tm(tm), m_spm(spm)
  {
    m_certificate = certify_spherical_embedding(tm, spm);
    if(!m_certificate.is_bijective) return;
    for(face_descriptor f : faces(tm))
    {
      const halfedge_descriptor h = halfedge(f, tm);
      m_faces.push_back(f);
      m_triangles.emplace_back(point(target(prev(h, tm), tm)), point(target(h, tm)), point(target(next(h, tm), tm)));
    }
    m_tree.insert(m_triangles.cbegin(), m_triangles.cend());
    m_tree.build();
    // The grid, cell after cell in rows, each cell's face found by a walk from the one before.
    m_grid = std::size_t(std::ceil(std::sqrt(double(m_faces.size()) / 6)));
    m_cells.reserve(6 * m_grid * m_grid);
    Location l;
    locate_by_tree(K::Vector_3(1, 0, 0), l);
    for(int cube_face = 0; cube_face < 6; ++cube_face)
      for(std::size_t j = 0; j < m_grid; ++j)
        for(std::size_t i = 0; i < m_grid; ++i)
        {
          const K::Vector_3 centre = cell_centre(cube_face, i, j);
          if(!walk(centre, l.face, l, nullptr)) locate_by_tree(centre, l);
          m_cells.push_back(l.face);
        }
  }

  /// `OK` if the map is certified bijective, else `ERROR_NOT_BIJECTIVE` (and `locate()`
  /// always fails).
  Error_code status() const { return m_certificate.is_bijective ? OK : ERROR_NOT_BIJECTIVE; }

  /// the certificate of the map.
  const Certificate& certificate() const { return m_certificate; }

  /// locates the direction (x, y, z), of any non-zero length, by a walk from the face of its
  /// grid cell. Returns `false` if the map is not certified or the direction is zero or not
  /// finite.
  bool locate(double x, double y, double z, Location& location) const
  {
    if(status() != OK || !internal::is_direction(x, y, z)) return false;
    const K::Vector_3 d(x, y, z);
    return walk(d, m_cells[cell(d)], location, nullptr) || locate_by_tree(d, location);
  }

  /// locates the direction (x, y, z) by walking from the face `hint`. Returns `false` as
  /// `locate()` without hint does. If `steps` is not null, the number of faces the walk
  /// crossed is added to `*steps`.
  bool locate(double x, double y, double z, face_descriptor hint, Location& location,
              std::size_t* steps = nullptr) const
  {
    if(status() != OK || !internal::is_direction(x, y, z)) return false;
    const K::Vector_3 d(x, y, z);
    return walk(d, hint, location, steps) || locate_by_tree(d, location);
  }

  /// the value at `location` of a per-vertex attribute of an arithmetic type (`double`, an
  /// Eigen vector, ...): the barycentric combination of its values at the face's vertices.
  template <typename VertexAttributeMap>
  typename boost::property_traits<VertexAttributeMap>::value_type
  interpolate(const Location& location, VertexAttributeMap attribute) const
  {
    return location.barycentric[0] * get(attribute, location.vertices[0])
           + location.barycentric[1] * get(attribute, location.vertices[1])
           + location.barycentric[2] * get(attribute, location.vertices[2]);
  }

  /// the point at `location` of a per-vertex point attribute (for example the mesh's own
  /// positions): `CGAL::barycenter()` of the face's three points.
  template <typename VertexPointMap>
  typename boost::property_traits<VertexPointMap>::value_type
  interpolate_point(const Location& location, VertexPointMap vpm) const
  {
    return CGAL::barycenter(get(vpm, location.vertices[0]), location.barycentric[0], get(vpm, location.vertices[1]),
                            location.barycentric[1], get(vpm, location.vertices[2]), location.barycentric[2]);
  }

private:
  K::Point_3 point(typename boost::graph_traits<TriangleMesh>::vertex_descriptor v) const
  {
    const auto& p = get(m_spm, v);
    return K::Point_3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }

  // The face that holds d, by the tree: the ray meets a chord triangle exactly when d is in the
  // closed cone of its face, so the first triangle found holds d; the others are asked only if
  // the predicates disagree.
  bool locate_by_tree(const K::Vector_3& d, Location& location) const
  {
    const K::Ray_3 ray(K::Point_3(ORIGIN), d);
    const auto hit = m_tree.any_intersected_primitive(ray);
    if(hit && contains(m_faces[std::size_t(*hit - m_triangles.cbegin())], d, location)) return true;
    std::vector<typename Tree::Primitive_id> hits;
    m_tree.all_intersected_primitives(ray, std::back_inserter(hits));
    for(const auto& id : hits)
      if(contains(m_faces[std::size_t(id - m_triangles.cbegin())], d, location)) return true;
    return false;
  }

  // The walk from `f` to the face that holds d; false if it takes more steps than a walk across
  // the map should (on a sphere a walk can circle).
  bool walk(const K::Vector_3& d, face_descriptor f, Location& location, std::size_t* steps) const
  {
    const std::size_t limit = 4 * std::size_t(std::sqrt(double(m_faces.size()))) + 64;
    for(std::size_t step = 0; step < limit; ++step)
    {
      halfedge_descriptor out = halfedge(f, m_tm);
      bool inside = true;
      // The edges are tried from a different one at each step, so that the walk does not
      // cycle on a degenerate configuration.
      for(std::size_t k = 0; k < step % 3; ++k) out = next(out, m_tm);
      for(int k = 0; k < 3; ++k, out = next(out, m_tm))
        if(orient(point(source(out, m_tm)), point(target(out, m_tm)), d) == NEGATIVE)
        {
          f = face(opposite(out, m_tm), m_tm);
          inside = false;
          if(steps) ++*steps;
          break;
        }
      if(inside) return contains(f, d, location);
    }
    return false;
  }

  // The grid: on cube face c (axis c % 3, positive for c < 3), cell (i, j) of m_grid x m_grid
  // in the gnomonic coordinates of the two other axes.
  K::Vector_3 cell_centre(int c, std::size_t i, std::size_t j) const
  {
    double d[3];
    d[c % 3] = c < 3 ? 1 : -1;
    d[(c + 1) % 3] = 2 * (double(i) + 0.5) / double(m_grid) - 1;
    d[(c + 2) % 3] = 2 * (double(j) + 0.5) / double(m_grid) - 1;
    return K::Vector_3(d[0], d[1], d[2]);
  }

  std::size_t cell(const K::Vector_3& d) const
  {
    const double v[3] = {d.x(), d.y(), d.z()};
    int axis = 0;
    for(int k = 1; k < 3; ++k)
      if(std::abs(v[k]) > std::abs(v[axis])) axis = k;
    const double depth = std::abs(v[axis]);
    auto index = [this](double s) {
      return (std::min)(m_grid - 1, std::size_t((std::max)(0., (s + 1) / 2 * double(m_grid))));
    };
    const int c = v[axis] >= 0 ? axis : axis + 3;
    return (std::size_t(c) * m_grid + index(v[(axis + 2) % 3] / depth)) * m_grid + index(v[(axis + 1) % 3] / depth);
  }

  // Exact orientation of (O, a, b, O + d).
  static Orientation orient(const K::Point_3& a, const K::Point_3& b, const K::Vector_3& d)
  {
    return CGAL::orientation(K::Point_3(ORIGIN), a, b, K::Point_3(ORIGIN) + d);
  }

  // Whether the spherical triangle of f holds d, exactly, and if so its location.
  bool contains(face_descriptor f, const K::Vector_3& d, Location& location) const
  {
    const halfedge_descriptor h = halfedge(f, m_tm);
    const typename Location::vertex_descriptor v[3] = {target(prev(h, m_tm), m_tm), target(h, m_tm),
                                                       target(next(h, m_tm), m_tm)};
    const K::Point_3 p[3] = {point(v[0]), point(v[1]), point(v[2])};
    // The coordinate of corner k is zero when d is on the great circle of the opposite edge.
    Orientation side[3];
    int zeros = 0;
    for(int k = 0; k < 3; ++k)
    {
      side[k] = orient(p[(k + 1) % 3], p[(k + 2) % 3], d);
      if(side[k] == NEGATIVE) return false;
      zeros += side[k] == COPLANAR;
    }
    location.face = f;
    for(int k = 0; k < 3; ++k) location.vertices[k] = v[k];
    // Cone coordinates d = sum w_k p_k, normalized to sum 1: w_k is the volume of (d, and the
    // other two corners) over that of the three corners.
    double w[3], sum = 0;
    for(int k = 0; k < 3; ++k)
    {
      const K::Vector_3 a = p[(k + 1) % 3] - ORIGIN, b = p[(k + 2) % 3] - ORIGIN;
      w[k] = side[k] == COPLANAR ? 0. : (std::max)(0., CGAL::to_double(CGAL::cross_product(a, b) * d));
      sum += w[k];
    }
    for(int k = 0; k < 3; ++k) location.barycentric[k] = sum > 0 ? w[k] / sum : (side[k] == COPLANAR ? 0. : 1.);
    location.type = zeros == 0 ? Location_type::FACE : zeros == 1 ? Location_type::EDGE : Location_type::VERTEX;
    return true;
  }

  const TriangleMesh& m_tm;
  VertexSphereMap m_spm;
  Certificate m_certificate;
  std::vector<face_descriptor> m_faces;
  std::vector<K::Triangle_3> m_triangles;
  Tree m_tree;
  std::size_t m_grid = 0;                // cells per side of a cube face
  std::vector<face_descriptor> m_cells;  // a face near the centre of each cell
};

} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_SPHERE_POINT_LOCATION_H
