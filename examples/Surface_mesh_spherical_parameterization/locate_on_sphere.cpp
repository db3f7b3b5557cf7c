// Maps a mesh onto the sphere (certified, low area distortion), then finds the surface point of
// a few directions: the face of the map that holds each direction, and the mesh position there
// interpolated with the barycentric coordinates.
#include "mapped_mesh.h"

#include <CGAL/Surface_mesh_spherical_parameterization/Sphere_point_location.h>

#include <iostream>

namespace SMSP = CGAL::Surface_mesh_spherical_parameterization;

int main(int argc, char** argv)
{
  const std::string file = argc > 1 ? argv[1] : "data/spot.off";
  // The mesh and its certified map with the area-preserving optimizer (mapped_mesh.cpp: read,
  // then SMSP::parameterize() with SMSP::distortion_optimizer(SMSP::Area_preserving_optimizer<>())).
  Mapped_mesh m;
  std::string error;
  if(!read_and_map(file, "area", m, error))
  {
    std::cerr << error << std::endl;
    return EXIT_FAILURE;
  }
  const Mesh& mesh = m.mesh;
  const Sphere_map& sphere = m.sphere;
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
