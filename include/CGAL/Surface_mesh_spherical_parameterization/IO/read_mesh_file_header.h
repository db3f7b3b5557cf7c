// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_IO_READ_MESH_FILE_HEADER_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_IO_READ_MESH_FILE_HEADER_H

/// \file read_mesh_file_header.h

#include <CGAL/Surface_mesh_spherical_parameterization/IO/Mesh_file_header.h>
#include <CGAL/Surface_mesh_spherical_parameterization/internal/diagnose_file.h>
#include <CGAL/Surface_mesh_spherical_parameterization/internal/mesh_file_formats.h>
#include <CGAL/Surface_mesh_spherical_parameterization/validate.h>

#include <fstream>
#include <string>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {
namespace IO {

/// \ingroup PkgSphericalParameterizationIO
/// \brief reads what a mesh file promises, and checks that the file is large enough to hold it,
/// in time proportional to the file and memory independent of what the header claims.
///
/// The formats are told by the extension: OFF (ASCII with the keywords `[ST][C][N][4][n]OFF`,
/// and `OFF BINARY`), PLY (ASCII and binary), STL (ASCII and binary) and OBJ. For a format
/// with counts, the smallest file that holds them (a binary OFF vertex takes 12 bytes and a
/// triangle 16; an ASCII number at least 2 bytes with its separator) must not exceed the file
/// size. The vertex count of each face of a binary OFF file without colours, and of each list
/// of a PLY file, is checked against the bytes left too. `read_triangle_mesh()` calls this
/// function before anything is allocated.
///
/// \param filename the file
/// \param header filled with the format, the counts and the sizes
/// \return `OK`; `ERROR_CANNOT_READ_FILE` or `ERROR_EMPTY_FILE`; `ERROR_FILE_TOO_SHORT` with a
///         message naming what was promised and the file size; or `ERROR_MALFORMED_FILE` for a
///         negative or unreadable count
inline Validation_report read_mesh_file_header(const std::string& filename, Mesh_file_header& header)
{
  header = Mesh_file_header();
  std::ifstream in(filename, std::ios::binary);
  if(!in) return internal::fail(Validation_report(), ERROR_CANNOT_READ_FILE, "'" + filename + "'");
  in.seekg(0, std::ios::end);
  header.file_size = std::uintmax_t(in.tellg());
  in.seekg(0);
  if(header.file_size == 0)
    return internal::fail(Validation_report(), ERROR_EMPTY_FILE, "'" + filename + "' has 0 bytes");
  const std::string ext = internal::extension_of(filename);
  if(ext == "off") return internal::check_off(in, header);
  if(ext == "ply") return internal::check_ply(in, header);
  if(ext == "stl") return internal::check_stl(in, header);
  if(ext == "obj") return internal::count_obj(in, header);
  header.format = ext;
  return Validation_report();
}

} // namespace IO
} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_IO_READ_MESH_FILE_HEADER_H
