#include "mapped_mesh.h"

#include <CGAL/Surface_mesh_spherical_parameterization/Area_preserving_optimizer.h>
#include <CGAL/Surface_mesh_spherical_parameterization/Conformal_optimizer.h>
#include <CGAL/Surface_mesh_spherical_parameterization/IO/read_triangle_mesh.h>
#include <CGAL/Surface_mesh_spherical_parameterization/Isometric_optimizer.h>
#include <CGAL/Surface_mesh_spherical_parameterization/parameterize.h>

#include <iostream>
#include <limits>

namespace SMSP = CGAL::Surface_mesh_spherical_parameterization;

SMSP::Error_code map_to_sphere(Mesh& mesh, Sphere_map sphere, const std::string& method, SMSP::Weight_type weights,
                               const std::string& optimize, double max_seconds, std::string& message)
{
  const SMSP::Method m = method == "stereographic"     ? SMSP::Method::STEREOGRAPHIC
                         : method == "two-hemispheres" ? SMSP::Method::TWO_HEMISPHERES
                                                       : SMSP::Method::NULLSPACE;
  const auto np = SMSP::weight_type(weights, SMSP::method(m)).maximum_running_time(max_seconds);
  const SMSP::Parameterization_result r =
    optimize == "area" ? SMSP::parameterize(mesh, sphere, SMSP::distortion_optimizer(SMSP::Area_preserving_optimizer<>(), np))
    : optimize == "conformal" ? SMSP::parameterize(mesh, sphere, SMSP::distortion_optimizer(SMSP::Conformal_optimizer<>(), np))
    : optimize == "isometric" ? SMSP::parameterize(mesh, sphere, SMSP::distortion_optimizer(SMSP::Isometric_optimizer<>(), np))
                              : SMSP::parameterize(mesh, sphere, np);
  message = r.message;
  return r.status;
}

bool read_and_map(const std::string& file, const std::string& optimize, Mapped_mesh& m, std::string& error)
{
  const SMSP::Validation_report input = SMSP::IO::read_triangle_mesh(file, m.mesh);
  if(!input.is_valid())
  {
    error = file + ": " + input.message;
    return false;
  }
  m.sphere = m.mesh.add_property_map<Mesh::Vertex_index, K::Point_3>("v:smsp_sphere").first;
  std::string message;
  const bool certified = map_to_sphere(m.mesh, m.sphere, "nullspace", SMSP::Weight_type::TUTTE, optimize,
                                       std::numeric_limits<double>::infinity(), message) == SMSP::OK;
  std::cout << file << ": " << message << std::endl;
  error = certified ? std::string() : file + ": " + message;
  return certified;
}
