// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_VERSION_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_VERSION_H

/// \file version.h
/// The package's version; the top-level CMakeLists.txt reads it from here, and the changes of
/// each version are listed in `package_info/Surface_mesh_spherical_parameterization/CHANGES.md`.

/// \ingroup PkgSphericalParameterizationRef
/// the version as a string, "MAJOR.MINOR.PATCH"
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_VERSION "0.14.0"
/// \ingroup PkgSphericalParameterizationRef
/// the version as a number, 10000 * MAJOR + 100 * MINOR + PATCH
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_VERSION_NR 1400

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_VERSION_H
