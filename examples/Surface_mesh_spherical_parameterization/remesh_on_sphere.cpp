// Remeshes a closed genus-0 mesh through its certified spherical map: the surface resampled on
// the icosphere of level K (10 * 4^K + 2 vertices), written to OUT, and its Hausdorff distance
// to the input.
//
//   remesh_on_sphere [--level K] [--optimize none|area|conformal|isometric] [--max-memory MB] IN OUT
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh_spherical_parameterization/make_icosphere.h>
#include <CGAL/Surface_mesh_spherical_parameterization/resample_on_sphere.h>
#include "mapped_mesh.h"
#include "program_support.h"

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

namespace SMSP = CGAL::Surface_mesh_spherical_parameterization;
namespace PMP = CGAL::Polygon_mesh_processing;

int main(int argc, char** argv)
{
  namespace po = boost::program_options;
  std::size_t level = 6;
  std::string optimize = "area";
  double memory_limit_mb = default_memory_limit_mb();
  po::options_description options("remesh_on_sphere [options] IN OUT");
  options.add_options()("help,h", "this help")
    ("level", po::value<std::size_t>(&level)->default_value(level), "icosphere level: 10 * 4^level + 2 vertices")
    ("optimize", po::value<std::string>(&optimize)->default_value(optimize), "distortion optimizer: none, area, conformal or isometric")
    ("max-memory", po::value<double>(&memory_limit_mb)->default_value(memory_limit_mb, "3/4 of the RAM"),
     "memory limit in MB for the resampling, 0 for none");
  std::vector<std::string> files;
  po::variables_map vm;
  std::string error;
  if(!parse_command_line(argc, argv, options, files, vm, error) || vm.count("help") || files.size() != 2
     || !optimizer_name_is_known(optimize))
  {
    std::cerr << (error.empty() ? "" : error + "\n") << options;
    return vm.count("help") ? EXIT_SUCCESS : EXIT_FAILURE;
  }
  const std::size_t limit = memory_limit_mb > 0 ? std::size_t(memory_limit_mb * 1e6) : std::size_t(-1);
  const std::size_t vertices = SMSP::icosphere_vertices(level);
  if(vertices == 0 || SMSP::resampling_memory_estimate(vertices) > limit)
  {
    std::cerr << "level " << level << ": "
              << (vertices == 0 ? "more vertices than a mesh can index"
                                : std::to_string(vertices) + " vertices need about "
                                    + std::to_string(SMSP::resampling_memory_estimate(vertices) / 1000000)
                                    + " MB, the limit is " + std::to_string(limit / 1000000) + " MB (--max-memory)")
              << std::endl;
    return EXIT_FAILURE;
  }

  Mapped_mesh mapped;
  if(!check_writable(files[1], error) || !read_and_map(files[0], optimize, mapped, error))
  {
    std::cerr << error << std::endl;
    return EXIT_FAILURE;
  }
  const Mesh& mesh = mapped.mesh;
  const Sphere_map sphere = mapped.sphere;

  Mesh icosphere, remeshed;
  const SMSP::Error_code made = SMSP::make_icosphere(level, icosphere, SMSP::memory_limit(limit));
  const SMSP::Resampling_report resampled =
    made == SMSP::OK ? SMSP::resample_on_sphere(mesh, sphere, icosphere, remeshed, SMSP::memory_limit(limit))
                     : SMSP::Resampling_report{made, SMSP::get_error_message(made)};
  if(!resampled.is_valid())
  {
    std::cerr << "resampling: " << resampled.message << std::endl;
    return EXIT_FAILURE;
  }
  if(!write_replacing(files[1], [&](const std::string& file) {
       return CGAL::IO::write_polygon_mesh(file, remeshed, CGAL::parameters::stream_precision(17));
     }))
  {
    std::cerr << files[1] << ": cannot write the file" << std::endl;
    return EXIT_FAILURE;
  }
  const double diagonal = bounding_box_diagonal(mesh);
  const double hausdorff = PMP::bounded_error_symmetric_Hausdorff_distance<CGAL::Sequential_tag>(mesh, remeshed, 1e-4 * diagonal);
  std::cout << "remeshed: " << resampled.vertices << " vertices, " << resampled.faces << " faces" << std::endl
            << "hausdorff: " << hausdorff << " (" << fixed(100 * hausdorff / diagonal, 3)
            << "% of the bounding box diagonal)" << std::endl;
  return EXIT_SUCCESS;
}
