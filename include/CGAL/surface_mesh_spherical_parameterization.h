// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_H

/// \ingroup PkgSphericalParameterizationRef
/// \file CGAL/surface_mesh_spherical_parameterization.h
/// Includes every public header of the package.

#include <CGAL/Surface_mesh_spherical_parameterization/Area_preserving_optimizer.h>
#include <CGAL/Surface_mesh_spherical_parameterization/Block_LDLT.h>
#include <CGAL/Surface_mesh_spherical_parameterization/Conformal_optimizer.h>
#include <CGAL/Surface_mesh_spherical_parameterization/Eigen_pattern_reusing_solver_traits.h>
#include <CGAL/Surface_mesh_spherical_parameterization/Error_code.h>
#include <CGAL/Surface_mesh_spherical_parameterization/IO/Mesh_file_header.h>
#include <CGAL/Surface_mesh_spherical_parameterization/IO/read_mesh_file_header.h>
#include <CGAL/Surface_mesh_spherical_parameterization/IO/read_triangle_mesh.h>
#include <CGAL/Surface_mesh_spherical_parameterization/Isometric_optimizer.h>
#include <CGAL/Surface_mesh_spherical_parameterization/Multilevel_solver.h>
#include <CGAL/Surface_mesh_spherical_parameterization/Optimization_report.h>
#include <CGAL/Surface_mesh_spherical_parameterization/Relaxation_Newton_solver.h>
#include <CGAL/Surface_mesh_spherical_parameterization/Solver_report.h>
#include <CGAL/Surface_mesh_spherical_parameterization/Sphere_point_location.h>
#include <CGAL/Surface_mesh_spherical_parameterization/Stereographic_initializer.h>
#include <CGAL/Surface_mesh_spherical_parameterization/Thread_limit.h>
#include <CGAL/Surface_mesh_spherical_parameterization/Two_hemispheres_initializer.h>
#include <CGAL/Surface_mesh_spherical_parameterization/distortion.h>
#include <CGAL/Surface_mesh_spherical_parameterization/make_icosphere.h>
#include <CGAL/Surface_mesh_spherical_parameterization/named_parameters.h>
#include <CGAL/Surface_mesh_spherical_parameterization/parameterize.h>
#include <CGAL/Surface_mesh_spherical_parameterization/resample_on_sphere.h>
#include <CGAL/Surface_mesh_spherical_parameterization/sphere_correspondence.h>
#include <CGAL/Surface_mesh_spherical_parameterization/sphere_uv.h>
#include <CGAL/Surface_mesh_spherical_parameterization/spherical_harmonics.h>
#include <CGAL/Surface_mesh_spherical_parameterization/residual_diagnosis.h>
#include <CGAL/Surface_mesh_spherical_parameterization/validate.h>
#include <CGAL/Surface_mesh_spherical_parameterization/verify.h>
#include <CGAL/Surface_mesh_spherical_parameterization/version.h>
#include <CGAL/Surface_mesh_spherical_parameterization/weights.h>

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_H
