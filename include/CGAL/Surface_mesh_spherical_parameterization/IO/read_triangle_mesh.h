// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_IO_READ_TRIANGLE_MESH_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_IO_READ_TRIANGLE_MESH_H

/// \file read_triangle_mesh.h

#include <CGAL/Surface_mesh_spherical_parameterization/IO/read_mesh_file_header.h>
#include <CGAL/Surface_mesh_spherical_parameterization/validate.h>
#include <CGAL/Surface_mesh_spherical_parameterization/internal/diagnose_file.h>

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/helpers.h>

#include <fstream>
#include <sstream>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {
namespace IO {

/// \ingroup PkgSphericalParameterizationIO
/// \brief reads a file as a polygon soup, with its size checked against its header first.
///
/// Reading goes through `CGAL::IO::read_polygon_soup()` (OFF, OBJ, PLY, STL, TS, VTP, 3MF), after
/// `read_mesh_file_header()` has checked that the file can hold what its header promises (CGAL's
/// readers allocate what a header or a face's vertex count says). ASCII OFF files are scanned
/// first, one token at a time (CGAL's OFF reader trusts the indices it reads), and read as plain
/// OFF when they carry texture coordinates, colours or normals (CGAL 5.5.1 and 6.1.1 read those
/// at unchecked or unset indices; only the coordinates are kept), and when the
/// reader refuses an OFF or OBJ file, it is scanned to name the defect (non-finite
/// coordinate, index out of range, truncation). The soup is not validated.
///
/// \tparam Point a point type CGAL's readers construct from three coordinates
///
/// \param filename the file to read
/// \param points the vertices, in the order of the file; cleared first
/// \param polygons the faces, as indices into `points`; cleared first
/// \return `OK`, or the reason the file cannot be read (with `vertices` and `faces` when known)
template <typename Point>
Validation_report read_checked_polygon_soup(const std::string& filename, std::vector<Point>& points,
                                            std::vector<std::vector<std::size_t>>& polygons)
{
  points.clear();
  polygons.clear();
  Mesh_file_header header;
  const Validation_report checked = read_mesh_file_header(filename, header);
  if(checked.status != OK) return checked;
  if(header.format == "OFF")
  {
    std::ifstream in(filename);
    const Validation_report scan = internal::scan_off(in);
    if(scan.status != OK) return scan;
  }
  bool read = false;
  try
  {
    std::string plain;
    if(header.format == "OFF" && internal::plain_off_text(filename, plain))
    {
      std::istringstream in(plain);
      read = CGAL::IO::read_OFF(in, points, polygons, CGAL::parameters::verbose(false));
    }
    else
      read = CGAL::IO::read_polygon_soup(filename, points, polygons, CGAL::parameters::verbose(false));
  }
  catch(const std::bad_alloc&)  // a count the checks above cannot see (PLY or OFF colours)
  {
    return internal::fail(Validation_report(), ERROR_MALFORMED_FILE, "a count in the file is too large to be real");
  }
  catch(const std::length_error&)
  {
    return internal::fail(Validation_report(), ERROR_MALFORMED_FILE, "a count in the file is too large to be real");
  }
  if(!read)
  {
    points.clear();
    polygons.clear();
    return internal::diagnose_unreadable_file(filename);
  }
  return Validation_report();
}

/// \ingroup PkgSphericalParameterizationIO
/// \brief reads a file with `read_checked_polygon_soup()`, checks it with `validate_polygon_soup()`,
/// and only if it is a valid closed genus-0 triangle mesh, builds `tm` from it.
///
/// The vertex order of the file is kept.
///
/// \tparam TriangleMesh a model of `MutableFaceGraph` with an internal point property map
///
/// \param filename the file to read
/// \param tm the output mesh, cleared first; left empty on failure
/// \param triangulate if `true`, polygonal faces that form a closed oriented manifold are split
///        into triangles (`CGAL::Polygon_mesh_processing::triangulate_faces()`) before validation;
///        if `false` they are reported as `ERROR_NOT_TRIANGLE_MESH`
/// \return the validation report; `tm` holds the mesh only if its status is `OK`
template <typename TriangleMesh>
Validation_report read_triangle_mesh(const std::string& filename, TriangleMesh& tm, bool triangulate = false)
{
  typedef typename boost::property_traits<
    typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type>::value_type Point;
  clear(tm);
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  const Validation_report read = read_checked_polygon_soup(filename, points, polygons);
  if(read.status != OK) return read;
  Validation_report r = validate_polygon_soup(points, polygons);
  if(triangulate && r.status == ERROR_NOT_TRIANGLE_MESH)
  {
    namespace PMP = CGAL::Polygon_mesh_processing;
    if(!PMP::is_polygon_soup_a_polygon_mesh(polygons))
      return internal::fail(r, ERROR_NOT_TRIANGLE_MESH, "the polygons cannot be triangulated: they do not "
                                                        "form a manifold, consistently oriented mesh");
    PMP::polygon_soup_to_polygon_mesh(points, polygons, tm);
    PMP::triangulate_faces(tm);
    // Validate the triangles as a soup, in the file's vertex order.
    auto vim = CGAL::get_initialized_vertex_index_map(tm);
    polygons.clear();
    for(auto f : faces(tm))
    {
      polygons.emplace_back();
      for(auto v : vertices_around_face(halfedge(f, tm), tm)) polygons.back().push_back(get(vim, v));
    }
    clear(tm);
    r = validate_polygon_soup(points, polygons);
  }
  if(r.is_valid())
    CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, tm);
  return r;
}

} // namespace IO
} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_IO_READ_TRIANGLE_MESH_H
