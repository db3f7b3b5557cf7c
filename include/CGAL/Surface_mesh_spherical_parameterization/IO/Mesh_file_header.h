// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_IO_MESH_FILE_HEADER_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_IO_MESH_FILE_HEADER_H

/// \file Mesh_file_header.h

#include <cstdint>
#include <string>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {
namespace IO {

/// \ingroup PkgSphericalParameterizationIO
/// \brief what a mesh file promises, filled by `read_mesh_file_header()` before anything of
/// that size is allocated.
///
/// OFF, PLY and binary STL state their counts in a header. OBJ states none: its `v` and `f`
/// lines are counted. ASCII STL stores three corners per facet, merged into vertices only when
/// read: `vertices` is then the number a closed genus-0 mesh with `faces` triangles has.
struct Mesh_file_header
{
  std::string format;            ///< `"OFF"`, `"OFF BINARY"`, `"OBJ"`, `"PLY ascii"`, `"PLY binary"`, `"STL ascii"`, `"STL binary"`, or the extension of a format that is not checked
  bool has_counts = false;       ///< `true` if the header states the counts (OFF, PLY, binary STL)
  std::uintmax_t vertices = 0;   ///< number of vertices promised (or counted)
  std::uintmax_t faces = 0;      ///< number of faces promised (or counted)
  std::uintmax_t file_size = 0;  ///< size of the file in bytes
  std::uintmax_t minimum_size = 0;  ///< the fewest bytes a file of this format with these counts has
};

} // namespace IO
} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_IO_MESH_FILE_HEADER_H
