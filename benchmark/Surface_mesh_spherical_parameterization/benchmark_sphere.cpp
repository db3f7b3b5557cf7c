// Prints one table row per mesh and weight: vertices, time per stage, total, the time of one
// linear conformal step (a cotangent Laplacian factored and solved) and the total over it, peak
// memory, iterations, residual, verdict and distortion. Each run is a child process (this program
// with --single), so that peak memory is per run.
//
//   benchmark_sphere [--weights tutte,inverse-length,...] [--solver multilevel|relaxation-newton]
//                    [--backend block-ldlt,ldlt,lu,cholmod,umfpack] [--inverse-iterations K] [--max-seconds S]
//                    [--loop N] [--profile] [MESH ...]
//
// --backend compares the sparse linear solvers of the Newton steps (CHOLMOD and UMFPACK only
// if CMake found SuiteSparse: SMSP_HAS_SUITESPARSE).
// Without meshes: the 12 development meshes of ../shared/meshes if present, else the bundled
// ones. --loop N adds N Loop subdivisions of the first mesh (a scaling series) and prints the
// growth exponent of the total time. --profile prints, after the table, where the work of each
// run went: per level, factorizations, back-solves, sweeps, Newton steps, seconds, and the
// residual after each Newton step.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/surface_mesh_spherical_parameterization.h>
#include "../../examples/Surface_mesh_spherical_parameterization/program_support.h"
#include "linear_conformal_step.h"
#include "loop_series.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
#ifdef SMSP_HAS_SUITESPARSE
#include <Eigen/CholmodSupport>
#include <Eigen/UmfPackSupport>
#endif

#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace SMSP = CGAL::Surface_mesh_spherical_parameterization;
namespace po = boost::program_options;
using json = nlohmann::json;

namespace {

double since(std::chrono::steady_clock::time_point t)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

SMSP::Weight_type parse_weights(const std::string& name)
{
  SMSP::Weight_type w;
  if(!weight_type_from_name(name, w)) throw std::runtime_error("unknown weights " + name);
  return w;
}

typedef CGAL::Eigen_sparse_matrix<double>::EigenType Sparse;
template <typename EigenSolver> using Traits = SMSP::Eigen_pattern_reusing_solver_traits<EigenSolver>;

// The nonlinear solver and its linear backend named on the command line.
template <typename Run>
SMSP::Parameterization_result with_solver(const std::string& solver, const std::string& backend,
                                          std::size_t inverse_iterations, Run run)
{
  auto pick = [&](auto traits) {
    typedef decltype(traits) T;
    if(solver == "relaxation-newton") return run(SMSP::Relaxation_Newton_solver<T>(SMSP::Solver_options(), traits));
    SMSP::Multilevel_solver<T> multilevel(SMSP::Solver_options(), traits);
    multilevel.inverse_iterations() = inverse_iterations;
    return run(multilevel);
  };
  if(backend == "lu") return pick(Traits<Eigen::SparseLU<Sparse, Eigen::COLAMDOrdering<int> > >());
#ifdef SMSP_HAS_SUITESPARSE
  if(backend == "cholmod")
  {
    // CHOLMOD's default ordering here is AMD; its METIS nested dissection halves the flops of
    // the factorization (armadillo_loop1: 4.1e9 instead of 8.1e9) but takes 2.9 s to compute,
    // which the traits spend only when the pattern changes.
    Traits<Eigen::CholmodSimplicialLDLT<Sparse> > cholmod;
    cholmod.solver().cholmod().nmethods = 1;
    cholmod.solver().cholmod().method[0].ordering = CHOLMOD_METIS;
    return pick(cholmod);
  }
  if(backend == "umfpack") return pick(Traits<Eigen::UmfPackLU<Sparse> >());
#endif
  if(backend == "ldlt") return pick(Traits<Eigen::SimplicialLDLT<Sparse> >());
  if(backend != "block-ldlt") throw std::runtime_error("backend " + backend + " not available in this build");
  return pick(Traits<SMSP::Block_LDLT>());
}

// One run, in this process; prints one JSON line.
int single(const std::string& file, const std::string& weights, const std::string& solver, const std::string& backend,
           std::size_t inverse_iterations, double max_seconds)
{
  const auto start = std::chrono::steady_clock::now();
  Mesh mesh;
  const SMSP::Validation_report v = SMSP::IO::read_triangle_mesh(file, mesh);
  const double read = since(start);
  json row = {{"mesh", file}, {"weights", weights}, {"solver", solver}, {"backend", backend}, {"read", read}};
  if(!v.is_valid())
  {
    row["verdict"] = v.message;
    std::cout << row.dump() << std::endl;
    return 0;
  }
  auto spm = mesh.add_property_map<Mesh::Vertex_index, K::Point_3>("v:smsp_sphere").first;
  auto wm = mesh.add_property_map<Mesh::Edge_index, double>("e:smsp_weight", 0.).first;
  const SMSP::Parameterization_result r = with_solver(solver, backend, inverse_iterations, [&](auto s) {
    return SMSP::parameterize(mesh, spm, SMSP::nonlinear_solver(s, SMSP::weight_type(parse_weights(weights),
                                                                 SMSP::edge_weight_map(wm).maximum_running_time(max_seconds))));
  });
  const double total = since(start);
  const SMSP::Distortion_measures d = SMSP::measure_distortion(mesh, spm);
  rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  const double laplacian = linear_conformal_step_seconds(mesh);  // after the peak is read: not part of it
  std::ostringstream levels;
  for(const SMSP::Level_report& l : r.solver.levels)
    levels << (levels.tellp() > 0 ? " " : "") << l.vertices << ":" << l.inverse_iterations << "/"
           << l.newton_iterations << "/" << l.sweeps << "/" << l.unguarded_finishes;
  row.update({{"vertices", num_vertices(mesh)}, {"validate", r.timings.validate}, {"weights_time", r.timings.weights},
              {"initial", r.timings.initial}, {"solve", r.timings.solve}, {"certify", r.timings.certify},
              {"total", total}, {"laplacian", laplacian}, {"peak_mb", usage.ru_maxrss / 1024.}, {"sweeps", r.solver.sweeps},
              {"newton", r.solver.newton_iterations}, {"residual", r.solver.residual}, {"levels", levels.str()},
              {"verdict", r.is_valid() ? "certified" : (r.certificate.is_bijective ? "bijective, not converged" : r.certificate.verdict())},
              {"angle", d.angle.mean}, {"area", d.area.mean}, {"length", d.length.mean},
              {"log_area_mean", d.log_area.mean}, {"log_area_max", d.log_area.max}, {"qc", d.quasi_conformal.mean}});
  if(r.status == SMSP::ERROR_NOT_CONVERGED) row["diagnosis"] = SMSP::diagnose_residual(mesh, spm, wm).summary();
  row["profile"] = json::array();
  for(const SMSP::Level_report& l : r.solver.levels)
    row["profile"].push_back({{"vertices", l.vertices}, {"factorizations", l.factorizations}, {"back_solves", l.back_solves},
                              {"sweeps", l.sweeps}, {"inverse", l.inverse_iterations}, {"newton", l.newton_iterations},
                              {"seconds", l.seconds}, {"residual", l.residual}, {"steps", l.step_residuals}});
  std::cout << row.dump() << std::endl;
  return 0;
}

json run_child(const std::string& self, const std::string& file, const std::string& weights, const std::string& solver,
               const std::string& backend, std::size_t inverse_iterations, double max_seconds)
{
  const std::string command = "'" + self + "' --single '" + file + "' --weights " + weights + " --solver " + solver
                              + " --backend " + backend + " --inverse-iterations " + std::to_string(inverse_iterations)
                              + " --max-seconds " + std::to_string(max_seconds);
  FILE* pipe = popen(command.c_str(), "r");
  std::string out;
  char buffer[4096];
  while(pipe && fgets(buffer, sizeof(buffer), pipe)) out += buffer;
  const int status = pipe ? pclose(pipe) : -1;
  // The row is the last line of the output that starts with a brace.
  std::size_t brace = out.rfind("\n{\"");
  brace = brace != std::string::npos ? brace + 1 : (out.compare(0, 2, "{\"") == 0 ? 0 : std::string::npos);
  if(status != 0 || brace == std::string::npos)
    return {{"mesh", file}, {"weights", weights}, {"solver", solver}, {"backend", backend},
            {"verdict", "child process failed (status " + std::to_string(status) + ")"}};
  return json::parse(out.substr(brace));
}

std::string base_name(const std::string& path)
{
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// Where the work of a run went, level by level, and the residual after each Newton step.
void print_profile(const json& r)
{
  if(!r.contains("profile")) return;
  std::cout << "\nProfile of " << base_name(r["mesh"]) << ", " << r["weights"].get<std::string>() << ", "
            << r["backend"].get<std::string>() << " (levels coarse to fine):\n\n"
               "| level vertices | factorizations | back-solves | sweeps | inverse | Newton | seconds | residual | residual after each Newton step |\n"
               "|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
  double coarse_seconds = 0, input_seconds = 0;
  long factorizations = 0, back_solves = 0;
  const json& levels = r["profile"];
  for(std::size_t k = 0; k < levels.size(); ++k)
  {
    const json& l = levels[k];
    std::ostringstream steps;
    steps << std::setprecision(2);
    for(const json& x : l["steps"]) steps << (steps.tellp() > 0 ? " " : "") << x.get<double>();
    std::cout << "| " << l["vertices"] << " | " << l["factorizations"] << " | " << l["back_solves"] << " | " << l["sweeps"]
              << " | " << l["inverse"] << " | " << l["newton"] << " | " << std::fixed << std::setprecision(3)
              << l["seconds"].get<double>() << std::defaultfloat << " | " << std::setprecision(3)
              << (l["residual"].is_number() ? l["residual"].get<double>() : -1.) << " | " << steps.str() << " |\n";
    (k + 1 == levels.size() ? input_seconds : coarse_seconds) += l["seconds"].get<double>();
    factorizations += l["factorizations"].get<long>();
    back_solves += l["back_solves"].get<long>();
  }
  std::cout << "\nTotal: " << factorizations << " factorizations, " << back_solves << " back-solves; the coarser levels "
            << std::setprecision(3) << coarse_seconds << " s, the input level " << input_seconds << " s." << std::endl;
}

void print_row(const json& r)
{
  // JSON has no infinity or NaN: nlohmann writes them as null, printed here as "-".
  auto num = [&](const char* key, int precision) {
    std::ostringstream s;
    if(r.contains(key) && r[key].is_number()) s << std::fixed << std::setprecision(precision) << r[key].get<double>();
    else s << "-";
    return s.str();
  };
  std::ostringstream res;
  if(r.contains("residual") && r["residual"].is_number())
    res << std::scientific << std::setprecision(1) << r["residual"].get<double>();
  std::ostringstream times_laplacian;  // the total as a multiple of one linear conformal step
  if(r.contains("laplacian") && r["laplacian"].is_number() && r["laplacian"].get<double>() > 0)
    times_laplacian << std::fixed << std::setprecision(1) << r["total"].get<double>() / r["laplacian"].get<double>();
  else times_laplacian << "-";
  const double bytes_per_vertex = r.contains("vertices") ? r["peak_mb"].get<double>() * 1048576. / r["vertices"].get<double>() : 0;
  std::cout << "| " << base_name(r["mesh"]) << " | " << (r.contains("vertices") ? std::to_string(r["vertices"].get<long>()) : "-")
            << " | " << r["weights"].get<std::string>() << " | " << r["solver"].get<std::string>() << " / "
            << r["backend"].get<std::string>() << " | " << num("read", 2) << " | " << num("validate", 2) << " | "
            << num("weights_time", 2) << " | " << num("initial", 2) << " | " << num("solve", 2) << " | " << num("certify", 2)
            << " | " << num("total", 2) << " | " << num("laplacian", 4) << " | " << times_laplacian.str() << " | "
            << num("peak_mb", 0) << " | " << std::fixed << std::setprecision(0) << bytes_per_vertex << " | " << (r.contains("sweeps") ? std::to_string(r["sweeps"].get<long>()) : "-") << " | "
            << (r.contains("newton") ? std::to_string(r["newton"].get<long>()) : "-") << " | "
            << (r.contains("levels") ? r["levels"].get<std::string>() : "-") << " | " << res.str() << " | "
            << r["verdict"].get<std::string>() << " | " << num("angle", 1) << " | " << num("area", 2) << " | "
            << num("length", 2) << " | " << num("log_area_mean", 2) << " / " << num("log_area_max", 1) << " | "
            << num("qc", 2) << " |" << std::endl;
}

// The 12 development meshes of ../shared/meshes, else the bundled ones.
std::vector<std::string> default_meshes()
{
  std::vector<std::string> files;
  const std::string shared = "../shared/meshes/";
  std::ifstream probe(shared + "README.md");
  if(probe)
    for(const char* m : {"dragknob", "knight", "hand", "triceratops", "spot", "fandisk", "fsaverage5_lh_pial",
                         "bunny_closed", "armadillo", "horse", "igea", "armadillo_loop1"})
      files.push_back(shared + m + ".off");
  else
  {
    std::cout << "NOTICE: ../shared/meshes not found; benchmarking the bundled meshes" << std::endl;
    for(const char* m : {"dragknob", "spot"}) files.push_back(std::string("examples/Surface_mesh_spherical_parameterization/data/") + m + ".off");
  }
  return files;
}

std::vector<std::string> split_list(const std::string& list)
{
  std::vector<std::string> items;
  for(std::stringstream ws(list); ws.good();) { std::string w; std::getline(ws, w, ','); items.push_back(w); }
  return items;
}

// What every run of the table is given.
struct Runs
{
  std::string program;
  std::vector<std::string> weights, backends;
  std::string solver;
  std::size_t inverse_iterations;
  double max_seconds;
  bool profile;
};

// The table: each file with each weight and backend in a child process, then the profiles, the
// diagnoses of the runs that did not converge and the growth exponent over the Loop series (the
// first file and `subdivided`, with the first weight and backend).
void run_all(const Runs& runs, const std::vector<std::string>& files, const std::vector<std::string>& subdivided)
{
  std::cout << "Per level: vertices:inverse iterations/Newton steps/relaxation sweeps/unguarded finishes kept, coarse to fine.\n"
               "Laplacian s: one linear conformal step (the cotangent Laplacian assembled, factored by Eigen's SimplicialLDLT,\n"
               "solved for x, y, z), after the run in the same process; x Laplacian: the total over it.\n\n"
               "| mesh | V | weights | solver / backend | read s | validate s | weights s | initial s | solve s | certify s | total s | "
               "Laplacian s | x Laplacian | peak MB | bytes/vertex | sweeps | Newton | per level | residual | verdict | "
               "angle dist. deg | area dist. | length dist. | ln-area mean / max | QC mean |\n"
               "|---|---:|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|---|---:|---:|---:|---|---:|" << std::endl;
  std::vector<std::pair<double, double>> series;  // (vertices, total seconds) of the Loop series
  bool series_certified = true;
  std::vector<std::string> diagnoses;  // of the runs that did not converge, printed after the table
  std::vector<json> profiles;          // with --profile, printed after the table
  for(const std::string& f : files)
    for(const std::string& w : runs.weights)
      for(const std::string& b : runs.backends)
      {
        const json r = run_child(runs.program, f, w, runs.solver, b, runs.inverse_iterations, runs.max_seconds);
        print_row(r);
        if(runs.profile) profiles.push_back(r);
        if(r.contains("diagnosis"))
          diagnoses.push_back(r["mesh"].get<std::string>() + ", " + w + ", " + b + ": " + r["diagnosis"].get<std::string>());
        if(!subdivided.empty() && w == runs.weights.front() && b == runs.backends.front() && r.contains("vertices")
           && (f == files.front() || std::find(subdivided.begin(), subdivided.end(), f) != subdivided.end()))
        {
          series.emplace_back(r["vertices"].get<double>(), r["total"].get<double>());
          series_certified = series_certified && r["verdict"] == "certified";
        }
      }
  for(const json& r : profiles) print_profile(r);
  if(!diagnoses.empty())
  {
    std::cout << "\nWhere the runs that did not converge stopped (the residual's region on the input mesh, the map's shortest edges):\n";
    for(const std::string& d : diagnoses) std::cout << "- " << d << "\n";
  }
  if(series.size() >= 2)
    std::cout << "growth exponent of the total time over the Loop series (" << runs.weights.front() << ", " << series.size()
              << " meshes, least squares): " << std::setprecision(3) << growth_exponent(series)
              << (series_certified ? "" : " -- not a measure of the solver's growth: some runs were not certified (time limit)")
              << std::endl;
}

} // namespace

int main(int argc, char** argv)
{
  keep_freed_memory();  // as the tool does
  std::string weights_list = "tutte,inverse-length,authalic,cotangent", single_file, solver = "multilevel",
              backends_list = "block-ldlt";
  double max_seconds = 600;
  int loops = 0;
  bool profile = false;
  std::size_t inverse_iterations = 0;
  std::vector<std::string> files;
  po::options_description options("benchmark_sphere [options] [MESH ...]");
  options.add_options()("help,h", "print this help")
    ("weights", po::value<std::string>(&weights_list), "comma-separated weight types")
    ("solver", po::value<std::string>(&solver), "multilevel | relaxation-newton")
    ("backend", po::value<std::string>(&backends_list), "comma-separated linear solvers: block-ldlt, ldlt, lu"
#ifdef SMSP_HAS_SUITESPARSE
     ", cholmod, umfpack"
#endif
    )
    ("max-seconds", po::value<double>(&max_seconds), "time limit of each solve")
    ("inverse-iterations", po::value<std::size_t>(&inverse_iterations),
     "Laplacian inverse iterations per level of the multilevel solver (default 0)")
    ("loop", po::value<int>(&loops), "Loop subdivisions of the first mesh for a scaling series")
    ("single", po::value<std::string>(&single_file), "run one mesh in this process (used internally)")
    ("profile", po::bool_switch(&profile), "after the table, per run and per level: factorizations, back-solves, "
     "sweeps, Newton steps, seconds, the residual after each Newton step")
;
  po::variables_map vm;
  std::string error;
  if(!parse_command_line(argc, argv, options, files, vm, error)) { std::cerr << error << std::endl; return EXIT_FAILURE; }
  if(vm.count("help")) { std::cout << options << std::endl; return EXIT_SUCCESS; }
  if(!single_file.empty()) return single(single_file, weights_list, solver, backends_list, inverse_iterations, max_seconds);

  if(files.empty()) files = default_meshes();
  std::vector<std::string> subdivided;  // written to the temporary directory, removed at the end
  if(loops > 0)
  {
    subdivided = loop_series<K::Point_3>(files.front(), loops);
    if(subdivided.empty()) { std::cerr << "cannot read " << files.front() << std::endl; return EXIT_FAILURE; }
    files.insert(files.end(), subdivided.begin(), subdivided.end());
  }
  const Runs runs{argv[0], split_list(weights_list), split_list(backends_list), solver, inverse_iterations, max_seconds, profile};
  run_all(runs, files, subdivided);
  remove_files(subdivided);
  return EXIT_SUCCESS;
}
