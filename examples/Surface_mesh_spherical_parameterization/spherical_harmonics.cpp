// Expands the coordinate functions of a closed genus-0 mesh in spherical harmonics over its
// certified spherical map, and prints how far the expansion truncated at each degree is from the
// mesh; --output writes the mesh rebuilt from the harmonics up to the largest degree.
//
//   spherical_harmonics [--degree L] [--optimize none|area|conformal|isometric] [--output OUT] IN
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Real_timer.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh_spherical_parameterization/spherical_harmonics.h>
#include "mapped_mesh.h"
#include "program_support.h"

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

namespace SMSP = CGAL::Surface_mesh_spherical_parameterization;

int main(int argc, char** argv)
{
  namespace po = boost::program_options;
  std::size_t degree = 16;
  std::string optimize = "area", output;
  po::options_description options("spherical_harmonics [options] IN");
  options.add_options()("help,h", "this help")
    ("degree", po::value<std::size_t>(&degree)->default_value(degree), "largest degree L: (L + 1)^2 harmonics")
    ("optimize", po::value<std::string>(&optimize)->default_value(optimize), "distortion optimizer: none, area, conformal or isometric")
    ("output", po::value<std::string>(&output), "the mesh rebuilt up to degree L");
  std::vector<std::string> files;
  po::variables_map vm;
  std::string error;
  if(!parse_command_line(argc, argv, options, files, vm, error) || vm.count("help") || files.size() != 1
     || !optimizer_name_is_known(optimize) || degree > 1000)
  {
    std::cerr << (error.empty() ? degree > 1000 ? "the degree is at most 1000\n" : "" : error + "\n") << options;
    return vm.count("help") ? EXIT_SUCCESS : EXIT_FAILURE;
  }
  Mapped_mesh mapped;
  if((!output.empty() && !check_writable(output, error)) || !read_and_map(files[0], optimize, mapped, error))
  {
    std::cerr << error << std::endl;
    return EXIT_FAILURE;
  }
  const Mesh& mesh = mapped.mesh;
  const Sphere_map sphere = mapped.sphere;

  CGAL::Real_timer timer;
  timer.start();
  SMSP::Spherical_harmonic_expansion expansion;
  SMSP::spherical_harmonic_expansion(mesh, sphere, degree, expansion);
  const std::vector<SMSP::Reconstruction_error> errors = SMSP::reconstruction_errors(mesh, sphere, mesh.points(), expansion);
  timer.stop();
  const double diagonal = bounding_box_diagonal(mesh);
  std::cout << (degree + 1) * (degree + 1) << " harmonics in " << fixed(timer.time(), 2) << " s; distance from the "
            << mesh.number_of_vertices() << " vertices, in % of the bounding box diagonal:" << std::endl
            << std::endl
            << "| degree | RMS | max |" << std::endl
            << "|---:|---:|---:|" << std::endl;
  for(std::size_t l = 0; l <= degree; l = l == degree ? l + 1 : (std::min)(degree, l == 0 ? 1 : 2 * l))
    std::cout << "| " << l << " | " << fixed(100 * errors[l].rms / diagonal, 3) << " | "
              << fixed(100 * errors[l].max / diagonal, 3) << " |" << std::endl;

  if(!output.empty())
  {
    Mesh rebuilt = mesh;
    for(Mesh::Vertex_index v : vertices(rebuilt))
    {
      const std::array<double, 3> p = expansion.evaluate(sphere[v].x(), sphere[v].y(), sphere[v].z(), degree);
      rebuilt.point(v) = K::Point_3(p[0], p[1], p[2]);
    }
    if(!write_replacing(output, [&](const std::string& file) {
         return CGAL::IO::write_polygon_mesh(file, rebuilt, CGAL::parameters::stream_precision(17));
       }))
    {
      std::cerr << output << ": cannot write the file" << std::endl;
      return EXIT_FAILURE;
    }
  }
  return EXIT_SUCCESS;
}
