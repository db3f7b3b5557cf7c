// Maps a closed genus-0 mesh onto the unit sphere and prints the certificate; then maps it again
// with the area-preserving optimizer, which lowers the distortion while the map stays certified,
// and prints the distortion before and after.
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

  // The nullspace map, here with inverse-length weights.
  const SMSP::Parameterization_result result =
    SMSP::parameterize(mesh, sphere, SMSP::weight_type(SMSP::Weight_type::INVERSE_LENGTH));
  std::cout << file << ": " << result.message << std::endl
            << "  " << result.solver.sweeps << " sweeps, " << result.solver.newton_iterations
            << " Newton steps, " << result.certificate.positive << " of " << result.certificate.faces
            << " faces positive, degree " << result.certificate.degree << std::endl;
  if(!result.is_valid()) return EXIT_FAILURE;

  const SMSP::Distortion_measures nullspace = SMSP::measure_distortion(mesh, sphere);

  // A map of low distortion: the area-preserving optimizer builds it coarse to fine, in place of
  // the nullspace solve (SMSP::Isometric_optimizer<>() balances angles and areas instead).
  const SMSP::Parameterization_result low =
    SMSP::parameterize(mesh, sphere, SMSP::distortion_optimizer(SMSP::Area_preserving_optimizer<>()));
  const SMSP::Optimization_report& o = low.optimization;
  std::cout << file << " with the area-preserving optimizer: " << low.message << std::endl
            << "  ln-area mean " << nullspace.log_area.mean << " (nullspace map) -> " << o.distortion.log_area.mean
            << ", max " << nullspace.log_area.max << " -> " << o.distortion.log_area.max << std::endl
            << "  quasi-conformal mean " << nullspace.quasi_conformal.mean << " -> "
            << o.distortion.quasi_conformal.mean << ", in " << o.seconds << " s" << std::endl;
  return low.is_valid() ? EXIT_SUCCESS : EXIT_FAILURE;
}
