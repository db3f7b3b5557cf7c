// The default pipeline (parameterize() with a distortion optimizer) against the floor and the
// nullspace map, as a Markdown table: for each mesh, the floor (reading the file and one linear
// conformal step, see linear_conformal_step.h), `--optimize none` (the nullspace map, Tutte
// weights, the default solver: its time and distortion), then for each optimizer the whole
// pipeline's time (read included) and its multiples of the floor and of `none`, which map it
// returned, its Newton steps, the distortion, the certificate, and the peak memory so far.
// With --speedup, a second table: each pipeline again on one thread, its speed-up on all the
// threads, and whether the two maps are the same to the bit. With --loop N, the first mesh
// Loop-subdivided 1 to N times is run after it, and the growth exponent of the first optimizer's
// time over that series is printed (the peak memory column is then each run's own peak, as the
// series grows).
//
//   benchmark_optimize [--modes area,conformal,isometric] [--max-seconds S] [--input-steps N] [--level-steps N]
//                      [--growth G] [--profile] [--speedup] [--loop N] [--shared DIR] [MESH ...]
//
// Without meshes: every .off of DIR (default ../shared/meshes, run from the repository root);
// if DIR is absent, the bundled meshes. Run one at a time, Release build.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/surface_mesh_spherical_parameterization.h>
#include "../../examples/Surface_mesh_spherical_parameterization/program_support.h"
#include "linear_conformal_step.h"
#include "loop_series.h"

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
  return fixed(d.log_area.mean, 3) + " | " + fixed(d.log_area.max, 2) + " | " + fixed(d.quasi_conformal.mean, 3);
}

const char* map_name(SMSP::Returned_map m)
{
  switch(m)
  {
    case SMSP::Returned_map::OPTIMIZER_BUILD: return "build";
    case SMSP::Returned_map::OPTIMIZED_NULLSPACE: return "optimized nullspace";
    case SMSP::Returned_map::NULLSPACE: return "nullspace";
    default: return "none";
  }
}

template <typename Optimizer>
SMSP::Parameterization_result pipeline(Mesh& mesh, Mesh::Property_map<Mesh::Vertex_index, K::Point_3> spm,
                                       const Optimizer& optimizer, double max_seconds)
{
  return SMSP::parameterize(mesh, spm, SMSP::distortion_optimizer(optimizer, CGAL::parameters::maximum_running_time(max_seconds)));
}

// The schedule of the build, from the command line (0: the optimizers' defaults).
struct Schedule
{
  std::size_t input_steps = 0, level_steps = 0;
  double growth = 0;
  bool profile = false;  // print each level of the build
  bool speedup = false;  // run each pipeline again on one thread
};

// The rows of the --speedup table, printed after the main one.
std::vector<std::string> speedup_rows;

// The per-level profile of a build: one row per level optimized by Newton, and the levels between.
void print_profile(const std::string& name, const std::string& mode, const SMSP::Optimization_report& o)
{
  std::cout << "\nProfile of " << name << ", " << mode << ":\n\n| vertices | Newton steps | energy | seconds |\n|---:|---:|---:|---:|\n";
  double between = 0;  // the seconds of the levels that are not optimized by Newton, since the last one
  for(const SMSP::Optimization_level_report& l : o.level_reports)
  {
    between += l.seconds;
    if(l.iterations == 0 && &l != &o.level_reports.back()) continue;
    std::cout << "| " << l.vertices << " | " << l.iterations << " | " << fixed(l.energy, 4) << " | " << fixed(between, 3)
              << " |\n";
    between = 0;
  }
  std::cout << std::endl;
}

template <typename Spm>
SMSP::Parameterization_result pipeline(const std::string& mode, Mesh& mesh, Spm spm, const SMSP::Optimizer_options& options,
                                       double max_seconds)
{
  return mode == "isometric"   ? pipeline(mesh, spm, SMSP::Isometric_optimizer<>(options), max_seconds)
         : mode == "conformal" ? pipeline(mesh, spm, SMSP::Conformal_optimizer<>(options), max_seconds)
                               : pipeline(mesh, spm, SMSP::Area_preserving_optimizer<>(options), max_seconds);
}

// The pipeline again on one thread, against `seconds` on all of them with the map in `spm`.
template <typename Spm>
void speedup_row(const std::string& name, const std::string& mode, Mesh& mesh, Spm spm,
                 const SMSP::Optimizer_options& options, double max_seconds, double seconds)
{
  const int threads = SMSP::Thread_limit::available();
  auto one = mesh.add_property_map<Mesh::Vertex_index, K::Point_3>("v:smsp_one_thread").first;
  const auto t = std::chrono::steady_clock::now();
  {
    SMSP::Thread_limit limit(1);
    pipeline(mode, mesh, one, options, max_seconds);
  }
  const double one_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  bool same = true;
  for(Mesh::Vertex_index v : vertices(mesh)) same = same && one[v] == spm[v];
  mesh.remove_property_map(one);
  speedup_rows.push_back("| " + name + " | " + mode + " | " + std::to_string(threads) + " | " + fixed(seconds, 2) + " | "
                         + fixed(one_seconds, 2) + " | " + fixed(one_seconds / seconds, 2) + " | " + (same ? "yes" : "no")
                         + " |");
}

// Runs the pipelines on `file`; returns its vertices and the first optimizer's seconds (0 if
// not certified).
std::pair<double, double> run(const std::string& file, const std::vector<std::string>& modes, double max_seconds,
                              const Schedule& schedule)
{
  std::pair<double, double> first(0, 0);
  typedef std::chrono::steady_clock Clock;
  auto since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
  Mesh mesh;
  auto t = Clock::now();
  const SMSP::Validation_report v = SMSP::IO::read_triangle_mesh(file, mesh);
  const double read_seconds = since(t);
  const std::string name = std::filesystem::path(file).filename().string();
  if(!v.is_valid())
  {
    std::cout << "| " << name << " | " << v.message << " |" << std::endl;
    return first;
  }
  const double floor = read_seconds + linear_conformal_step_seconds(mesh);
  auto spm = mesh.add_property_map<Mesh::Vertex_index, K::Point_3>("v:smsp_sphere").first;
  t = Clock::now();
  const SMSP::Parameterization_result nullspace =
    SMSP::parameterize(mesh, spm, CGAL::parameters::maximum_running_time(max_seconds));
  const double none_seconds = since(t);
  const SMSP::Distortion_measures before = SMSP::measure_distortion(mesh, spm);
  for(const std::string& mode : modes)
  {
    SMSP::Optimizer_options options;
    if(schedule.input_steps > 0) options.max_iterations = schedule.input_steps;
    if(schedule.level_steps > 0) options.max_level_iterations = schedule.level_steps;
    if(schedule.growth > 0) options.growth = schedule.growth;
    t = Clock::now();
    const SMSP::Parameterization_result r = pipeline(mode, mesh, spm, options, max_seconds);
    const double seconds = read_seconds + since(t);
    if(schedule.speedup) speedup_row(name, mode, mesh, spm, options, max_seconds, seconds - read_seconds);
    const SMSP::Optimization_report& o = r.optimization;
    const bool optimized = r.is_valid() && r.returned_map != SMSP::Returned_map::NULLSPACE;
    std::cout << "| " << name << " | " << num_vertices(mesh) << " | " << fixed(floor, 3) << " | "
              << fixed(read_seconds + none_seconds, 2) << " | " << (nullspace.is_valid() ? "certified" : "not certified")
              << " | " << measures(before) << " | " << mode << " | " << fixed(seconds, 2) << " | "
              << fixed(seconds / floor, 1) << " | " << fixed(seconds / (read_seconds + none_seconds), 2) << " | "
              << map_name(r.returned_map) << " | " << o.level_iterations << " + " << o.iterations
              << (o.cancelled ? " (limit)" : "") << " | "
              << (optimized ? measures(o.distortion) : std::string(SMSP::get_error_message(o.status)) + " | | ")
              << " | " << fixed(o.distortion.quasi_conformal.max, 1) << " | "
              << (r.is_valid() ? "certified" : "no") << " | " << fixed(peak_megabytes(), 0) << " |" << std::endl;
    if(schedule.profile) print_profile(name, mode, o);
    if(&mode == &modes.front()) first = {double(num_vertices(mesh)), r.is_valid() ? seconds : 0.};
  }
  return first;
}

// Every .off of `shared`, or of the bundled meshes if it is absent, smallest first.
std::vector<std::string> default_meshes(const std::string& shared)
{
  std::string dir = shared;
  if(!std::filesystem::is_directory(dir))
  {
    std::cerr << "benchmark_optimize: " << shared << " not found, running the bundled meshes" << std::endl;
    dir = "examples/Surface_mesh_spherical_parameterization/data";
  }
  std::vector<std::string> files;
  for(const auto& entry : std::filesystem::directory_iterator(dir))
    if(entry.path().extension() == ".off") files.push_back(entry.path().string());
  std::sort(files.begin(), files.end(), [](const std::string& a, const std::string& b) {
    return std::filesystem::file_size(a) < std::filesystem::file_size(b);
  });
  return files;
}

// Runs every file, then the first one's Loop series, whose growth exponent it prints.
void run_all(const std::vector<std::string>& files, int loops, const std::vector<std::string>& modes, double max_seconds,
             const Schedule& schedule)
{
  const std::vector<std::string> subdivided = loops > 0 ? loop_series<K::Point_3>(files.front(), loops) : std::vector<std::string>();
  std::vector<std::pair<double, double>> series;  // (vertices, seconds) of the first mesh and its subdivisions
  bool series_certified = true;
  auto add = [&](const std::pair<double, double>& r) {
    series_certified = series_certified && r.second > 0;
    if(r.second > 0) series.push_back(r);
  };
  for(std::size_t k = 0; k < files.size(); ++k)
  {
    const std::pair<double, double> r = run(files[k], modes, max_seconds, schedule);
    if(k == 0 && loops > 0) add(r);
  }
  for(const std::string& f : subdivided) add(run(f, modes, max_seconds, schedule));
  remove_files(subdivided);
  if(series.size() >= 2)
    std::cout << "\ngrowth exponent of the " << modes.front() << " pipeline's time over the Loop series (" << series.size()
              << " meshes, least squares): " << fixed(growth_exponent(series), 3)
              << (series_certified ? "" : " (some runs were not certified and are left out)") << std::endl;
}

} // namespace

int main(int argc, char** argv)
{
  keep_freed_memory();
  std::string modes_list = "area,conformal,isometric", shared = "../shared/meshes";
  double max_seconds = 300;
  Schedule schedule;
  std::vector<std::string> files;
  int loops = 0;
  po::options_description options("benchmark_optimize [options] [MESH ...]");
  options.add_options()("help,h", "print this help")(
    "modes", po::value<std::string>(&modes_list), "optimizers to run: area, conformal, isometric (default all three)")(
    "max-seconds", po::value<double>(&max_seconds), "time limit of each run of parameterize() (default 300)")(
    "input-steps", po::value<std::size_t>(&schedule.input_steps),
    "most Newton steps on the input mesh (default the optimizers' Optimizer_options::max_iterations)")(
    "level-steps", po::value<std::size_t>(&schedule.level_steps),
    "most Newton steps on each level below (default Optimizer_options::max_level_iterations)")(
    "growth", po::value<double>(&schedule.growth),
    "growth of the levels optimized by Newton (default Optimizer_options::growth)")(
    "profile", po::bool_switch(&schedule.profile), "print the build's levels: vertices, steps, energy, seconds")(
    "speedup", po::bool_switch(&schedule.speedup),
    "run each pipeline again on one thread: its speed-up on all the threads, and the same map?")(
    "loop", po::value<int>(&loops), "then the first mesh Loop-subdivided 1 to N times: a scaling series")(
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
    if(m != "area" && m != "conformal" && m != "isometric") { std::cerr << "benchmark_optimize: unknown mode " << m << std::endl; return 1; }
    modes.push_back(m);
  }
  if(files.empty()) files = default_meshes(shared);
  std::cout << "| mesh | V | floor s | none s | none | nullspace ln-area mean | nullspace ln-area max | nullspace QC mean | "
               "optimizer | default s | x floor | x none | map | Newton steps (levels + input) | ln-area mean | "
               "ln-area max | QC mean | QC max | verdict | peak MB |\n"
               "|---|---:|---:|---:|---|---:|---:|---:|---|---:|---:|---:|---|---|---:|---:|---:|---:|---|---:|"
            << std::endl;
  run_all(files, loops, modes, max_seconds, schedule);
  if(schedule.speedup)
  {
    std::cout << "\n| mesh | optimizer | threads | s (read excluded) | 1 thread s | speed-up | same map |\n"
                 "|---|---|---:|---:|---:|---:|---|\n";
    for(const std::string& row : speedup_rows) std::cout << row << "\n";
  }
  return 0;
}
