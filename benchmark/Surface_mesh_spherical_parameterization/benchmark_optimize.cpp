// The distortion optimizers against the nullspace map they start from, as a Markdown table:
// for each mesh, the nullspace map (Tutte weights, the default solver) and its time, then for
// each optimizer the time of the optimize stage and its multiple of the solve, the ln-area and
// quasi-conformal distortion before and after, the certificate, and the peak memory so far.
//
//   benchmark_optimize [--modes area,isometric] [--max-seconds S] [--input-steps N] [--shared DIR] [MESH ...]
//
// Without meshes: every .off of DIR (default ../shared/meshes, run from the repository root);
// if DIR is absent, the bundled meshes. Run one at a time, Release build.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/surface_mesh_spherical_parameterization.h>
#include "../../examples/Surface_mesh_spherical_parameterization/program_support.h"

#include <boost/program_options.hpp>

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace SMSP = CGAL::Surface_mesh_spherical_parameterization;
namespace po = boost::program_options;

namespace {

double peak_megabytes()
{
  rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_maxrss) / 1024.;
}

std::string measures(const SMSP::Distortion_measures& d)
{
  return fixed(d.log_area.mean, 3) + " | " + fixed(d.log_area.max, 2) + " | " + fixed(d.quasi_conformal.mean, 2);
}

void run(const std::string& file, const std::vector<std::string>& modes, double max_seconds, std::size_t input_steps)
{
  typedef std::chrono::steady_clock Clock;
  Mesh mesh;
  const SMSP::Validation_report v = SMSP::IO::read_triangle_mesh(file, mesh);
  const std::string name = std::filesystem::path(file).filename().string();
  if(!v.is_valid())
  {
    std::cout << "| " << name << " | " << v.message << " |" << std::endl;
    return;
  }
  auto spm = mesh.add_property_map<Mesh::Vertex_index, K::Point_3>("v:smsp_sphere").first;
  const SMSP::Parameterization_result nullspace =
    SMSP::parameterize(mesh, spm, CGAL::parameters::maximum_running_time(max_seconds));
  const std::vector<K::Point_3> start(spm.begin(), spm.end());
  const SMSP::Distortion_measures before = SMSP::measure_distortion(mesh, spm);
  for(const std::string& mode : modes)
  {
    std::copy(start.begin(), start.end(), spm.begin());
    SMSP::Optimizer_options options;
    options.max_seconds = max_seconds;
    if(input_steps > 0) options.max_iterations = input_steps;
    const auto t = Clock::now();
    const SMSP::Optimization_report o =
      mode == "isometric"
        ? (nullspace.certificate.is_bijective
             ? SMSP::Isometric_optimizer<>(options).optimize(mesh, get(CGAL::vertex_index, mesh), mesh.points(), spm)
             : SMSP::Isometric_optimizer<>(options).build(mesh, get(CGAL::vertex_index, mesh), mesh.points(), spm))
        : (nullspace.certificate.is_bijective
             ? SMSP::Area_preserving_optimizer<>(options).optimize(mesh, get(CGAL::vertex_index, mesh), mesh.points(), spm)
             : SMSP::Area_preserving_optimizer<>(options).build(mesh, get(CGAL::vertex_index, mesh), mesh.points(), spm));
    const double seconds = std::chrono::duration<double>(Clock::now() - t).count();
    const bool certified = o.is_valid() && SMSP::certify_spherical_embedding(mesh, spm).is_bijective;
    std::cout << "| " << name << " | " << num_vertices(mesh) << " | " << fixed(nullspace.timings.solve, 2) << " | "
              << (nullspace.is_valid() ? "certified" : "not certified") << " | " << measures(before) << " | " << mode
              << " | " << fixed(seconds, 2) << " | " << fixed(seconds / nullspace.timings.solve, 2) << " | "
              << o.level_iterations << " + " << o.iterations << (o.cancelled ? " (limit)" : "") << " | "
              << (certified ? measures(o.distortion) : std::string(SMSP::get_error_message(o.status)) + " | | ")
              << " | " << fixed(o.distortion.quasi_conformal.max, 1) << " | " << (certified ? "certified" : "no")
              << " | " << fixed(peak_megabytes(), 0) << " |" << std::endl;
  }
}

} // namespace

int main(int argc, char** argv)
{
  keep_freed_memory();
  std::string modes_list = "area,isometric", shared = "../shared/meshes";
  double max_seconds = 300;
  std::size_t input_steps = 0;
  std::vector<std::string> files;
  po::options_description options("benchmark_optimize [options] [MESH ...]");
  options.add_options()("help,h", "print this help")(
    "modes", po::value<std::string>(&modes_list), "optimizers to run: area, isometric (default both)")(
    "max-seconds", po::value<double>(&max_seconds), "time limit of the solve and of each optimization (default 300)")(
    "input-steps", po::value<std::size_t>(&input_steps),
    "most Newton steps on the input mesh (default the optimizers' Optimizer_options::max_iterations)")(
    "shared", po::value<std::string>(&shared), "folder of the development meshes (default ../shared/meshes)");
  po::variables_map vm;
  std::string error;
  if(!parse_command_line(argc, argv, options, files, vm, error))
  {
    std::cerr << "benchmark_optimize: " << error << std::endl;
    return 1;
  }
  if(vm.count("help")) { std::cout << options << std::endl; return 0; }
  std::vector<std::string> modes;
  std::stringstream list(modes_list);
  for(std::string m; std::getline(list, m, ',');)
  {
    if(m != "area" && m != "isometric") { std::cerr << "benchmark_optimize: unknown mode " << m << std::endl; return 1; }
    modes.push_back(m);
  }
  if(files.empty())
  {
    std::string dir = shared;
    if(!std::filesystem::is_directory(dir))
    {
      std::cerr << "benchmark_optimize: " << shared << " not found, running the bundled meshes" << std::endl;
      dir = "examples/Surface_mesh_spherical_parameterization/data";
    }
    for(const auto& entry : std::filesystem::directory_iterator(dir))
      if(entry.path().extension() == ".off") files.push_back(entry.path().string());
    std::sort(files.begin(), files.end(), [](const std::string& a, const std::string& b) {
      return std::filesystem::file_size(a) < std::filesystem::file_size(b);
    });
  }
  std::cout << "| mesh | V | nullspace s | nullspace | start ln-area mean | start ln-area max | start QC mean | optimizer | "
               "optimize s | x solve | Newton steps (levels + input) | ln-area mean | ln-area max | QC mean | QC max | "
               "verdict | peak MB |\n|---|---:|---:|---|---:|---:|---:|---|---:|---:|---|---:|---:|---:|---:|---|---:|"
            << std::endl;
  for(const std::string& f : files) run(f, modes, max_seconds, input_steps);
  return 0;
}
