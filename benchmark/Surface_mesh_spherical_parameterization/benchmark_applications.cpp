// The applications on certified spherical maps, per mesh.
// Point location on the map of the area optimizer: the time to build the locator (certificate,
// AABB tree and cell grid), then queries per millisecond in random order without hint (the walk
// from the face of the direction's cell), and with the previous answer as hint along coherent
// directions (a latitude-longitude grid row by row, as a resampling onto an image visits them)
// and in random order.
// Then, on the nullspace map alone and on the area optimizer's: remeshing on the icosphere of
// --level (Hausdorff distance to the mesh), spherical harmonics up to --degree (the distance
// from the vertices to the expansion), and the texture layouts (inverted uv triangles).
//
//   benchmark_applications [--queries N] [--level K] [--degree L] [MESH ...]
//
// Without meshes: spot, horse, armadillo and armadillo_loop1 of ../shared/meshes if present,
// else the bundled ones.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>  // before distance.h, which needs it
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Surface_mesh_spherical_parameterization/IO/read_triangle_mesh.h>
#include <CGAL/Surface_mesh_spherical_parameterization/Sphere_point_location.h>
#include <CGAL/Surface_mesh_spherical_parameterization/make_icosphere.h>
#include <CGAL/Surface_mesh_spherical_parameterization/resample_on_sphere.h>
#include <CGAL/Surface_mesh_spherical_parameterization/sphere_uv.h>
#include <CGAL/Surface_mesh_spherical_parameterization/spherical_harmonics.h>
#include "../../examples/Surface_mesh_spherical_parameterization/mapped_mesh.h"
#include "../../examples/Surface_mesh_spherical_parameterization/program_support.h"

#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

typedef CGAL::Surface_mesh_spherical_parameterization::Sphere_point_location<Mesh, Sphere_map> Locator;
namespace SMSP = CGAL::Surface_mesh_spherical_parameterization;
namespace po = boost::program_options;

namespace {

double since(std::chrono::steady_clock::time_point t)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// Queries per millisecond of locating every direction, with the previous answer as hint or
// without; the number located is returned in `located`.
double throughput(const Locator& locator, const std::vector<K::Vector_3>& directions, bool walk, std::size_t& located)
{
  Locator::Location l;
  locator.locate(directions[0].x(), directions[0].y(), directions[0].z(), l);
  located = 0;
  const auto start = std::chrono::steady_clock::now();
  for(const K::Vector_3& d : directions)
    located += walk ? locator.locate(d.x(), d.y(), d.z(), l.face, l) : locator.locate(d.x(), d.y(), d.z(), l);
  return double(directions.size()) / (1000 * since(start));
}

// One row of the second table: what the applications give on the map in `sphere`.
void applications_row(std::ostream& out, const std::string& name, const Mesh& mesh, Sphere_map sphere, const std::string& map_name,
                      std::size_t level, std::size_t degree)
{
  const double diagonal = bounding_box_diagonal(mesh);
  auto start = std::chrono::steady_clock::now();
  Mesh sampling, remeshed;
  SMSP::make_icosphere(level, sampling);
  const SMSP::Resampling_report resampled = SMSP::resample_on_sphere(mesh, sphere, sampling, remeshed);
  const double remesh_seconds = since(start);
  const double hausdorff = resampled.is_valid()
    ? CGAL::Polygon_mesh_processing::bounded_error_symmetric_Hausdorff_distance<CGAL::Sequential_tag>(mesh, remeshed, 1e-4 * diagonal)
    : HUGE_VAL;
  start = std::chrono::steady_clock::now();
  SMSP::Spherical_harmonic_expansion expansion;
  SMSP::spherical_harmonic_expansion(mesh, sphere, degree, expansion);
  const std::vector<SMSP::Reconstruction_error> errors = SMSP::reconstruction_errors(mesh, sphere, mesh.points(), expansion);
  const double harmonics_seconds = since(start);
  Mesh copy = mesh;
  auto uv = copy.add_property_map<Mesh::Halfedge_index, K::Point_2>("h:uv").first;
  auto copied_sphere = copy.add_property_map<Mesh::Vertex_index, K::Point_3>("v:smsp_sphere").first;
  const SMSP::Uv_report cube = SMSP::sphere_uv(copy, copied_sphere, SMSP::Uv_layout::CUBE, uv);
  const SMSP::Uv_report equirectangular = SMSP::sphere_uv(copy, copied_sphere, SMSP::Uv_layout::EQUIRECTANGULAR, uv);
  auto inverted = [](const SMSP::Uv_report& r) { return r.status == SMSP::OK ? std::to_string(r.inverted_faces) : r.message; };
  out << "| " << name << " | " << map_name << " | " << fixed(100 * hausdorff / diagonal, 3) << " | " << fixed(remesh_seconds, 2)
            << " | " << fixed(100 * errors[degree].rms / diagonal, 3) << " | " << fixed(100 * errors[degree].max / diagonal, 2)
            << " | " << fixed(harmonics_seconds, 2) << " | " << inverted(cube) << " | " << inverted(equirectangular) << " |"
            << std::endl;
}

} // namespace

int main(int argc, char** argv)
{
  std::size_t queries = 100000, level = 6, degree = 16;
  std::vector<std::string> files;
  po::options_description options("benchmark_applications [options] [MESH ...]");
  options.add_options()("help,h", "print this help")
    ("queries", po::value<std::size_t>(&queries)->default_value(queries), "directions located per mesh and method")
    ("level", po::value<std::size_t>(&level)->default_value(level), "icosphere level of the remeshing")
    ("degree", po::value<std::size_t>(&degree)->default_value(degree), "largest degree of the spherical harmonics");
  po::variables_map vm;
  std::string error;
  if(!parse_command_line(argc, argv, options, files, vm, error)) { std::cerr << error << std::endl; return 1; }
  if(vm.count("help")) { std::cout << options << std::endl; return 0; }
  if(files.empty())
  {
    const std::string shared = "../shared/meshes/";
    std::ifstream probe(shared + "README.md");
    if(probe)
      for(const char* m : {"spot", "horse", "armadillo", "armadillo_loop1"}) files.push_back(shared + m + ".off");
    else
    {
      std::cout << "NOTICE: ../shared/meshes not found; benchmarking the bundled meshes" << std::endl;
      for(const char* m : {"dragknob", "spot"}) files.push_back(std::string("examples/Surface_mesh_spherical_parameterization/data/") + m + ".off");
    }
  }
  // Coherent directions: a latitude-longitude grid, row after row, each row in the direction
  // opposite to the one before (a resampling onto an image); random ones: normal samples.
  std::vector<K::Vector_3> grid, random;
  std::mt19937 generator(1);
  std::normal_distribution<double> normal;
  const std::size_t columns = std::size_t(std::sqrt(2. * double(queries))), rows = (queries + columns - 1) / columns;
  for(std::size_t i = 0; i < rows; ++i)
    for(std::size_t j = 0; j < columns && grid.size() < queries; ++j)
    {
      const double theta = M_PI * (double(i) + 0.5) / double(rows);
      const double phi = 2 * M_PI * (double(i % 2 == 0 ? j : columns - 1 - j) + 0.5) / double(columns);
      grid.emplace_back(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
    }
  for(std::size_t i = 0; i < queries; ++i) random.emplace_back(normal(generator), normal(generator), normal(generator));
  keep_freed_memory();
  std::vector<std::string> application_rows;
  std::cout << "Point location on the area optimizer's map\n\n| mesh | faces | map | build s | no hint, random order queries/ms | hint, grid order queries/ms | hint, random order queries/ms | located |\n"
               "|---|---:|---|---:|---:|---:|---:|---:|" << std::endl;
  for(const std::string& file : files)
  {
    Mesh mesh;
    const SMSP::Validation_report v = SMSP::IO::read_triangle_mesh(file, mesh);
    if(!v.is_valid()) { std::cout << "| " << file << " | - | " << v.message << " |" << std::endl; continue; }
    Sphere_map sphere = mesh.add_property_map<Mesh::Vertex_index, K::Point_3>("v:smsp_sphere").first;
    const std::size_t slash = file.find_last_of('/');
    const std::string name = file.substr(slash == std::string::npos ? 0 : slash + 1);
    // The applications on the nullspace map first, their rows printed after the first table.
    std::ostringstream row;
    const double no_limit = std::numeric_limits<double>::infinity();
    std::string message;
    if(map_to_sphere(mesh, sphere, "nullspace", SMSP::Weight_type::TUTTE, "none", no_limit, message) == SMSP::OK)
      applications_row(row, name, mesh, sphere, "nullspace", level, degree);
    const bool certified =
      map_to_sphere(mesh, sphere, "nullspace", SMSP::Weight_type::TUTTE, "area", no_limit, message) == SMSP::OK;
    if(certified) applications_row(row, name, mesh, sphere, "area optimizer", level, degree);
    application_rows.push_back(row.str());
    const auto start = std::chrono::steady_clock::now();
    const Locator locator(mesh, sphere);
    const double build = since(start);
    std::size_t by_tree = 0, by_grid = 0, by_random = 0;
    const double tree = throughput(locator, random, false, by_tree);
    const double walk_grid = throughput(locator, grid, true, by_grid);
    const double walk_random = throughput(locator, random, true, by_random);
    std::cout << "| " << name << " | " << num_faces(mesh) << " | "
              << (certified ? "certified, area optimizer" : message) << " | " << fixed(build, 3) << " | "
              << fixed(tree, 0) << " | " << fixed(walk_grid, 0) << " | " << fixed(walk_random, 0) << " | "
              << by_tree + by_grid + by_random << " of " << 3 * queries << " |" << std::endl;
  }
  std::cout << "\nApplications (Tutte weights; remeshing on the icosphere of level " << level << ", "
            << SMSP::icosphere_vertices(level) << " vertices; harmonics up to degree " << degree
            << "; distances in % of the bounding-box diagonal)\n\n"
               "| mesh | map | remesh Hausdorff % | remesh s | harmonics RMS % | harmonics max % | harmonics s | "
               "cube uv inverted | equirectangular uv inverted |\n"
               "|---|---|---:|---:|---:|---:|---:|---:|---:|" << std::endl;
  for(const std::string& row : application_rows) std::cout << row;
  return 0;
}
