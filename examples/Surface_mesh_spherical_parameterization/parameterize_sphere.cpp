// Maps a closed genus-0 mesh onto the unit sphere and prints the certificate.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/surface_mesh_spherical_parameterization.h>

#include <iostream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace SMSP = CGAL::Surface_mesh_spherical_parameterization;

int main(int argc, char** argv)
{
  const std::string file = argc > 1 ? argv[1] : "data/dragknob.off";
  Mesh mesh;
  const SMSP::Validation_report input = SMSP::IO::read_triangle_mesh(file, mesh);
  if(!input.is_valid())
  {
    std::cerr << file << ": " << input.message << std::endl;
    return EXIT_FAILURE;
  }
  auto sphere = mesh.add_property_map<Mesh::Vertex_index, K::Point_3>("v:smsp_sphere").first;
  const SMSP::Parameterization_result result =
    SMSP::parameterize(mesh, sphere, SMSP::weight_type(SMSP::Weight_type::INVERSE_LENGTH));
  std::cout << file << ": " << result.message << std::endl
            << "  " << result.solver.sweeps << " sweeps, " << result.solver.newton_iterations
            << " Newton steps, " << result.certificate.positive << " of " << result.certificate.faces
            << " faces positive, degree " << result.certificate.degree << std::endl;
  return result.is_valid() ? EXIT_SUCCESS : EXIT_FAILURE;
}
