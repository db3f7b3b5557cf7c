#include "mapped_mesh.h"

#include <CGAL/Surface_mesh_spherical_parameterization/Area_preserving_optimizer.h>
#include <CGAL/Surface_mesh_spherical_parameterization/IO/read_triangle_mesh.h>
#include <CGAL/Surface_mesh_spherical_parameterization/Isometric_optimizer.h>
#include <CGAL/Surface_mesh_spherical_parameterization/parameterize.h>

#include <iostream>

bool read_and_map(const std::string& file, const std::string& optimize, Mapped_mesh& m, std::string& error)
{
  namespace SMSP = CGAL::Surface_mesh_spherical_parameterization;
  const SMSP::Validation_report input = SMSP::IO::read_triangle_mesh(file, m.mesh);
  if(!input.is_valid())
  {
    error = file + ": " + input.message;
    return false;
  }
  m.sphere = m.mesh.add_property_map<Mesh::Vertex_index, K::Point_3>("v:smsp_sphere").first;
  const SMSP::Parameterization_result map =
    optimize == "area" ? SMSP::parameterize(m.mesh, m.sphere, SMSP::distortion_optimizer(SMSP::Area_preserving_optimizer<>()))
    : optimize == "isometric" ? SMSP::parameterize(m.mesh, m.sphere, SMSP::distortion_optimizer(SMSP::Isometric_optimizer<>()))
                              : SMSP::parameterize(m.mesh, m.sphere);
  std::cout << file << ": " << map.message << std::endl;
  error = map.is_valid() ? std::string() : file + ": " + map.message;
  return map.is_valid();
}
