// What the application examples share: a mesh read and mapped, with the distortion optimizer of
// their --optimize option (`none`, `area` or `isometric`); not part of the package.
#ifndef SMSP_MAPPED_MESH_H
#define SMSP_MAPPED_MESH_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/surface_mesh_spherical_parameterization.h>

#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Property_map<Mesh::Vertex_index, K::Point_3> Sphere_map;

inline bool optimizer_name_is_known(const std::string& name)
{
  return name == "none" || name == "area" || name == "isometric";
}

template <typename TriangleMesh, typename VertexSphereMap>
CGAL::Surface_mesh_spherical_parameterization::Parameterization_result
parameterize_with_optimizer(const TriangleMesh& mesh, VertexSphereMap sphere, const std::string& name)
{
  namespace SMSP = CGAL::Surface_mesh_spherical_parameterization;
  if(name == "area") return SMSP::parameterize(mesh, sphere, SMSP::distortion_optimizer(SMSP::Area_preserving_optimizer<>()));
  if(name == "isometric") return SMSP::parameterize(mesh, sphere, SMSP::distortion_optimizer(SMSP::Isometric_optimizer<>()));
  return SMSP::parameterize(mesh, sphere);
}

// A mesh and its certified map.
struct Mapped_mesh
{
  Mesh mesh;
  Sphere_map sphere;
  CGAL::Surface_mesh_spherical_parameterization::Parameterization_result result;
};

// Reads `file` and maps it, printing the map's verdict; false with the reason in `error`.
inline bool read_and_map(const std::string& file, const std::string& optimize, Mapped_mesh& m, std::string& error)
{
  namespace SMSP = CGAL::Surface_mesh_spherical_parameterization;
  const SMSP::Validation_report input = SMSP::IO::read_triangle_mesh(file, m.mesh);
  if(!input.is_valid())
  {
    error = file + ": " + input.message;
    return false;
  }
  m.sphere = m.mesh.add_property_map<Mesh::Vertex_index, K::Point_3>("v:smsp_sphere").first;
  m.result = parameterize_with_optimizer(m.mesh, m.sphere, optimize);
  std::cout << file << ": " << m.result.message << std::endl;
  error = m.result.is_valid() ? std::string() : file + ": " + m.result.message;
  return m.result.is_valid();
}

#endif
