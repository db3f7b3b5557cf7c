// Maps a mesh onto the sphere (certified, low area distortion), then finds the surface point of
// a few directions: the face of the map that holds each direction, and the mesh position there
// interpolated with the barycentric coordinates.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/surface_mesh_spherical_parameterization.h>

#include <iostream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Property_map<Mesh::Vertex_index, K::Point_3> Sphere_map;
namespace SMSP = CGAL::Surface_mesh_spherical_parameterization;

int main(int argc, char** argv)
{
  const std::string file = argc > 1 ? argv[1] : "data/spot.off";
  Mesh mesh;
  const SMSP::Validation_report input = SMSP::IO::read_triangle_mesh(file, mesh);
  if(!input.is_valid())
  {
    std::cerr << file << ": " << input.message << std::endl;
    return EXIT_FAILURE;
  }
  Sphere_map sphere = mesh.add_property_map<Mesh::Vertex_index, K::Point_3>("v:smsp_sphere").first;
  const SMSP::Parameterization_result map =
    SMSP::parameterize(mesh, sphere, SMSP::distortion_optimizer(SMSP::Area_preserving_optimizer<>()));
  if(!map.is_valid())
  {
    std::cerr << file << ": " << map.message << std::endl;
    return EXIT_FAILURE;
  }
  // The locator certifies the map again and refuses one that is not bijective.
  const SMSP::Sphere_point_location<Mesh, Sphere_map> locator(mesh, sphere);
  const double directions[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for(const auto& d : directions)
  {
    SMSP::Sphere_point_location<Mesh, Sphere_map>::Location where;
    if(!locator.locate(d[0], d[1], d[2], where))
    {
      std::cerr << "cannot locate: " << get_error_message(locator.status()) << std::endl;
      return EXIT_FAILURE;
    }
    std::cout << "(" << d[0] << ", " << d[1] << ", " << d[2] << ") -> face " << where.face << ", barycentric ("
              << where.barycentric[0] << ", " << where.barycentric[1] << ", " << where.barycentric[2]
              << "), surface point " << locator.interpolate_point(where, mesh.points()) << std::endl;
  }
  return EXIT_SUCCESS;
}
