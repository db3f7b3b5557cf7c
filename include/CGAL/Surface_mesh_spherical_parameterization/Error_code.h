// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_ERROR_CODE_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_ERROR_CODE_H

/// \file Error_code.h

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {

/// \ingroup PkgSphericalParameterizationEnums
/// \brief status codes returned by every stage of the package.
///
/// Each code has one message, returned by `get_error_message()`.
enum Error_code
{
  OK = 0,                          ///< success
  ERROR_CANNOT_READ_FILE,          ///< the file does not exist or cannot be opened
  ERROR_EMPTY_FILE,                ///< the file has no content
  ERROR_MALFORMED_FILE,            ///< the file is truncated or cannot be parsed
  ERROR_EMPTY_MESH,                ///< the mesh has no vertices or no faces
  ERROR_NON_FINITE_COORDINATE,     ///< a vertex coordinate is NaN or infinite
  ERROR_INDEX_OUT_OF_RANGE,        ///< a face refers to a vertex that does not exist
  ERROR_NOT_TRIANGLE_MESH,         ///< some face is not a triangle
  ERROR_REPEATED_VERTEX_IN_FACE,   ///< a face uses the same vertex twice
  ERROR_BOUNDARY,                  ///< the mesh is not closed
  ERROR_NON_MANIFOLD_EDGE,         ///< an edge has more than two incident faces
  ERROR_INCONSISTENT_ORIENTATION,  ///< two adjacent faces traverse their common edge in the same direction
  ERROR_NON_MANIFOLD_VERTEX,       ///< the faces around a vertex do not form a single fan
  ERROR_ISOLATED_VERTEX,           ///< a vertex is used by no face
  ERROR_MULTIPLE_COMPONENTS,       ///< the mesh has more than one connected component
  ERROR_GENUS,                     ///< the mesh is closed but its genus is not 0
  ERROR_DEGENERATE_FACE,           ///< a face has zero area (its three corners are collinear)
  ERROR_INVALID_WEIGHTS,           ///< an edge weight is not finite or not positive
  ERROR_INVALID_PARAMETER,         ///< a parameter or an input map is inconsistent with the mesh
  ERROR_LINEAR_SOLVER,             ///< the sparse linear solver failed
  ERROR_NOT_CONVERGED,             ///< the nonlinear solver stopped before reaching the tolerance
  ERROR_NOT_BIJECTIVE,             ///< the exact certificate rejected the embedding
  ERROR_FILE_TOO_SHORT,            ///< the file is shorter than the counts in its header require
  ERROR_MEMORY_LIMIT,              ///< the mesh needs more memory than the limit allows
  NUMBER_OF_ERROR_CODES            ///< not a status: the number of codes
};

/// \ingroup PkgSphericalParameterizationEnums
/// \brief returns the message of an error code, or `"unknown error code"` for any other value.
inline const char* get_error_message(int code)
{
  static const char* const messages[] = {
    "success",
    "cannot open the file",
    "the file is empty",
    "the file is truncated or malformed",
    "the mesh has no vertices or no faces",
    "a vertex coordinate is not finite (NaN or infinity)",
    "a face refers to a vertex index that does not exist",
    "the mesh has faces that are not triangles",
    "a face uses the same vertex more than once",
    "the mesh has a boundary (it is not closed)",
    "the mesh has a non-manifold edge (more than two incident faces)",
    "the faces are not consistently oriented",
    "the mesh has a non-manifold vertex (its faces form more than one fan)",
    "the mesh has vertices that belong to no face",
    "the mesh has more than one connected component",
    "the mesh is not of genus 0",
    "the mesh has a zero-area face",
    "an edge weight is not finite or not positive",
    "an invalid parameter was given",
    "the sparse linear solver failed",
    "the nonlinear solver did not converge",
    "the spherical embedding is not bijective (exact certificate failed)",
    "the file is shorter than its header promises",
    "the mesh is too large for the memory limit"
  };
  static_assert(sizeof(messages) / sizeof(*messages) == NUMBER_OF_ERROR_CODES,
                "one message per error code");
  if(code < 0 || code >= NUMBER_OF_ERROR_CODES)
    return "unknown error code";
  return messages[code];
}

} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_ERROR_CODE_H
