// The command-line tool: maps a closed genus-0 triangle mesh onto the unit sphere and
// certifies the result, maps many meshes in one call, or certifies an embedding made by
// another program (--verify).
//
//   spherical_parameterize [options] INPUT OUTPUT
//   spherical_parameterize [options] --output-dir DIR [--list FILE] [INPUT...]
//   spherical_parameterize --verify MESH SPHERE
//
// Exit code 0 only on a certified success; otherwise a one-line reason on stderr.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/surface_mesh_spherical_parameterization.h>
#include "program_support.h"

#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <sys/resource.h>
#include <unistd.h>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;
typedef Mesh::Vertex_index vertex_descriptor;
namespace SMSP = CGAL::Surface_mesh_spherical_parameterization;
namespace po = boost::program_options;
using json = nlohmann::json;

namespace {

std::atomic<bool> interrupted(false);
void on_interrupt(int) { interrupted = true; }

double seconds_since(std::chrono::steady_clock::time_point t)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

int fail(const std::string& reason)
{
  std::cerr << "spherical_parameterize: " << reason << std::endl;
  return EXIT_FAILURE;
}

json certificate_json(const SMSP::Certificate& c)
{
  return {{"faces", c.faces}, {"positive", c.positive}, {"negative", c.negative},
          {"degenerate", c.degenerate}, {"invalid_positions", c.invalid_positions},
          {"degree", c.degree}, {"bijective", c.is_bijective}, {"verdict", c.verdict()}};
}

json distortion_json(const SMSP::Distortion_measures& d)
{
  auto stat = [](const SMSP::Distortion_statistic& s) { return json{{"mean", s.mean}, {"max", s.max}}; };
  json log_area = stat(d.log_area);
  log_area["area_weighted_mean"] = d.log_area_weighted_mean;
  return {{"angle_degrees", stat(d.angle)}, {"area_ratio", stat(d.area)}, {"edge_length_ratio", stat(d.length)},
          {"log_area", log_area}, {"quasi_conformal", stat(d.quasi_conformal)}};
}

void print_distortion(const char* name, const SMSP::Distortion_measures& d, bool print)
{
  if(!print) return;
  std::cout << name << ": ln-area mean " << d.log_area.mean << " max " << d.log_area.max << "; quasi-conformal mean "
            << d.quasi_conformal.mean << " max " << d.quasi_conformal.max << "; angle mean " << d.angle.mean << " max "
            << d.angle.max << " deg; area ratio mean " << d.area.mean << " max " << d.area.max
            << "; edge length mean " << d.length.mean << " max " << d.length.max << std::endl;
}

json diagnosis_json(const SMSP::Residual_diagnosis& d)
{
  const CGAL::Bbox_3& b = d.region_box;
  return {{"max_residual", d.max_residual},
          {"worst_vertex", d.worst_vertex},
          {"region_vertices", d.region_vertices},
          {"region_box", {b.xmin(), b.ymin(), b.zmin(), b.xmax(), b.ymax(), b.zmax()}},
          {"region_relative_size", d.region_relative_size},
          {"region_shortest_edge", d.region_shortest_edge},
          {"shortest_edge", d.shortest_edge}};
}

void print_certificate(const SMSP::Certificate& c)
{
  std::cout << "certificate: " << c.verdict() << " (faces " << c.faces << ": positive " << c.positive
            << ", negative " << c.negative << ", degenerate " << c.degenerate << "; degree " << c.degree
            << "; exact orientation predicates)" << std::endl;
}

bool write_report(const std::string& file, const json& report)
{
  return file.empty() || write_replacing(file, [&](const std::string& name) {
           std::ofstream out(name);
           out << report.dump(2) << std::endl;
           return bool(out);
         });
}

int verify(const std::string& mesh_file, const std::string& sphere_file, const std::string& report_file)
{
  Mesh mesh;
  const SMSP::Validation_report v = SMSP::IO::read_triangle_mesh(mesh_file, mesh);
  if(!v.is_valid()) return fail(mesh_file + ": " + v.message);
  std::vector<Point_3> sphere_points, mesh_points;
  std::vector<std::vector<std::size_t>> sphere_faces, mesh_faces;
  const SMSP::Validation_report s = SMSP::IO::read_checked_polygon_soup(sphere_file, sphere_points, sphere_faces);
  if(!s.is_valid()) return fail(sphere_file + ": " + s.message);
  SMSP::IO::read_checked_polygon_soup(mesh_file, mesh_points, mesh_faces);
  if(sphere_points.size() != mesh_points.size() || sphere_faces != mesh_faces)
    return fail(sphere_file + ": not the connectivity of " + mesh_file + " (" + std::to_string(sphere_points.size())
                + " vs " + std::to_string(mesh_points.size()) + " vertices, " + std::to_string(sphere_faces.size())
                + " vs " + std::to_string(mesh_faces.size()) + " faces, or faces differ)");
  auto spm = mesh.add_property_map<vertex_descriptor, Point_3>("v:smsp_sphere").first;
  for(vertex_descriptor u : vertices(mesh)) spm[u] = sphere_points[u.idx()];
  const SMSP::Certificate c = SMSP::certify_spherical_embedding(mesh, spm);
  print_certificate(c);
  json report = {{"status", c.is_bijective ? "OK" : "ERROR_NOT_BIJECTIVE"}, {"mesh", mesh_file},
                 {"sphere", sphere_file}, {"certificate", certificate_json(c)},
                 {"distortion", distortion_json(SMSP::measure_distortion(mesh, spm))}};
  if(!write_report(report_file, report)) return fail("cannot write " + report_file);
  return c.is_bijective ? EXIT_SUCCESS : fail(c.verdict());
}

// The pipeline's peak resident memory grows linearly with the mesh: about 7 KB a vertex with
// the optimizer and 6 KB without (measured with `/usr/bin/time` on 3k to 173k vertices), plus
// the program itself. The estimate keeps a margin above that.
std::uintmax_t estimated_bytes(const SMSP::IO::Mesh_file_header& h)
{
  const std::uintmax_t vertices = std::max(h.vertices, h.faces / 2);
  return 64'000'000 + 10'000 * vertices;
}

double memory_limit_mb = 0;

// Beyond the estimate, the limit is the process's data limit, so that an allocation past it
// fails with std::bad_alloc (reported) instead of the process being killed. AddressSanitizer
// maps its shadow memory first, so there the estimate alone is the limit.
void limit_data_segment(double mb)
{
#ifndef __SANITIZE_ADDRESS__
  if(mb <= 0) return;
  rlimit limit{};
  getrlimit(RLIMIT_DATA, &limit);
  const rlim_t bytes = rlim_t(mb * 1e6);
  if(limit.rlim_max == RLIM_INFINITY || bytes < limit.rlim_max) limit.rlim_cur = bytes;
  setrlimit(RLIMIT_DATA, &limit);
#else
  (void)mb;
#endif
}


// What the command line asks for, checked once for all meshes.
struct Settings
{
  std::string weights_name = "tutte", solver_name = "multilevel", method_name = "nullspace", optimize_name = "area";
  SMSP::Weight_type weights = SMSP::Weight_type::TUTTE;
  SMSP::Method method = SMSP::Method::NULLSPACE;
  double max_seconds = std::numeric_limits<double>::infinity();
  double optimize_seconds = std::numeric_limits<double>::infinity();
  double conformal_weight = SMSP::Area_preserving_optimizer<>().conformal_weight();
  bool quiet = false, triangulate = false;
  std::string uncertified_file;  // where the last iterate of a run that is not certified goes
  std::string progress_label;    // which mesh of a batch, for the progress line
};

// Progress on the standard error, after 2 s: on a terminal one line rewritten in place,
// elsewhere a line about once a second.
class Progress_line
{
public:
  explicit Progress_line(const Settings& s) : m_settings(s), m_terminal(isatty(STDERR_FILENO) == 1) {}
  ~Progress_line() { finish(); }

  bool operator()(const char* stage, const SMSP::Solver_progress& p)
  {
    if(m_settings.quiet || p.seconds < 2) return !interrupted;
    std::ostringstream line;
    line << "  " << m_settings.progress_label << stage << ": ";
    if(p.level_vertices > 0) line << "level of " << p.level_vertices << " vertices, ";
    if(p.energy < HUGE_VAL)  // an optimizer: its Newton steps on the level and their energy
      line << p.newton_iterations << " Newton steps, energy " << p.energy << ", ";
    else if(p.level_vertices == 0 || p.newton_iterations + p.sweeps > 0)
      line << p.sweeps << " sweeps, " << p.newton_iterations << " Newton steps, residual " << p.residual << ", ";
    line << std::fixed << std::setprecision(1) << p.seconds << " s";
    if(m_terminal) std::cerr << "\r\033[K" << line.str() << std::flush;
    else std::cerr << line.str() << std::endl;
    m_shown = true;
    return !interrupted;
  }

  void finish()
  {
    if(m_terminal && m_shown) std::cerr << "\r\033[K" << std::flush;
    m_shown = false;
  }

private:
  const Settings& m_settings;
  bool m_terminal;
  bool m_shown = false;
};

SMSP::Validation_report memory_limit_error(const SMSP::IO::Mesh_file_header& header)
{
  SMSP::Validation_report v;
  v.status = SMSP::ERROR_MEMORY_LIMIT;
  v.message = std::string(SMSP::get_error_message(v.status)) + ": " + std::to_string(header.vertices) + " vertices and "
              + std::to_string(header.faces) + " faces need about " + std::to_string(estimated_bytes(header) / 1000000)
              + " MB, the limit is " + std::to_string(long(memory_limit_mb)) + " MB (--max-memory)";
  return v;
}

// Reads INPUT: header and size, the memory estimate, then the mesh.
SMSP::Validation_report read_input(const Settings& settings, const std::string& file, Mesh& mesh)
{
  SMSP::IO::Mesh_file_header header;
  const SMSP::Validation_report checked = SMSP::IO::read_mesh_file_header(file, header);
  if(!checked.is_valid()) return checked;
  if(memory_limit_mb > 0 && double(estimated_bytes(header)) > memory_limit_mb * 1e6) return memory_limit_error(header);
  return SMSP::IO::read_triangle_mesh(file, mesh, settings.triangulate);
}

SMSP::Parameterization_result solve(const Settings& settings, Mesh& mesh,
                                    Mesh::Property_map<vertex_descriptor, Point_3> spm,
                                    Mesh::Property_map<Mesh::Edge_index, double> wm, Progress_line& progress)
{
  SMSP::Progress_callback solver_progress = [&](const SMSP::Solver_progress& p) { return progress("solving", p); };
  SMSP::Optimizer_options optimizer_options;
  optimizer_options.max_seconds = settings.optimize_seconds;
  optimizer_options.progress = [&](const SMSP::Solver_progress& p) { return progress("optimizing", p); };
  auto with = [&](auto solver) {
    auto np = SMSP::nonlinear_solver(solver, SMSP::weight_type(settings.weights, SMSP::edge_weight_map(wm,
                                       SMSP::progress_callback(solver_progress, SMSP::method(settings.method)))))
                .maximum_running_time(settings.max_seconds);
    if(settings.method != SMSP::Method::NULLSPACE || settings.optimize_name == "none") return SMSP::parameterize(mesh, spm, np);
    if(settings.optimize_name == "isometric")
      return SMSP::parameterize(mesh, spm, SMSP::distortion_optimizer(SMSP::Isometric_optimizer<>(optimizer_options), np));
    if(settings.optimize_name == "conformal")
      return SMSP::parameterize(mesh, spm, SMSP::distortion_optimizer(SMSP::Conformal_optimizer<>(optimizer_options), np));
    SMSP::Area_preserving_optimizer<> area(optimizer_options);
    area.conformal_weight() = settings.conformal_weight;
    return SMSP::parameterize(mesh, spm, SMSP::distortion_optimizer(area, np));
  };
  return settings.solver_name == "multilevel" ? with(SMSP::Multilevel_solver<>()) : with(SMSP::Relaxation_Newton_solver<>());
}

void print_result(const Settings& settings, const std::string& input, const Mesh& mesh,
                  const SMSP::Parameterization_result& r, const SMSP::Distortion_measures& distortion, bool optimized)
{
  std::cout << input << ": " << num_vertices(mesh) << " vertices, " << num_faces(mesh) << " faces, weights "
            << settings.weights_name << " (" << r.weights.replaced << " raised to the floor), method "
            << settings.method_name << std::endl;
  if(r.solved || settings.method != SMSP::Method::NULLSPACE)  // a baseline: the residual at its map
    std::cout << "solver: " << r.solver.sweeps << " relaxation sweeps, " << r.solver.inverse_iterations
              << " inverse iterations, " << r.solver.newton_iterations << " Newton steps, residual "
              << r.solver.residual << ", min alpha " << r.solver.min_alpha << std::endl;
  else
    std::cout << "solver: not run (the optimizer's build is the map)" << std::endl;
  const SMSP::Optimization_report& o = r.optimization;
  if(optimized)
  {
    std::cout << "optimizer (" << settings.optimize_name;
    if(settings.optimize_name == "area") std::cout << ", conformal weight " << settings.conformal_weight;
    std::cout << "): " << get_error_message(o.status) << ", "
              << (o.kept_start                  ? "from the solver's map"
                  : o.from_linear_conformal_map ? "built from the linear conformal map"
                                                : "built coarse to fine")
              << ", " << o.levels << " levels, "
              << o.level_iterations << " + " << o.iterations << " Newton steps, energy ";
    if(o.start_energy < HUGE_VAL) std::cout << o.start_energy << " -> ";
    std::cout << o.energy << (o.cancelled ? " (stopped by the time limit)" : "") << ", " << o.seconds << " s" << std::endl;
  }
  print_certificate(r.certificate);
  print_distortion("distortion before optimizing", o.start_distortion, optimized && o.start_energy < HUGE_VAL);
  print_distortion("distortion", distortion, true);
}

const char* returned_map_name(SMSP::Returned_map m)
{
  switch(m)
  {
    case SMSP::Returned_map::NULLSPACE: return "nullspace";
    case SMSP::Returned_map::OPTIMIZER_BUILD: return "optimizer_build";
    case SMSP::Returned_map::OPTIMIZED_NULLSPACE: return "optimized_nullspace";
    case SMSP::Returned_map::BASELINE: return "baseline";
    default: return "none";
  }
}

json result_json(const Mesh& mesh, const SMSP::Parameterization_result& r, const SMSP::Distortion_measures& distortion,
                 bool optimized)
{
  json report;
  report["status"] = r.is_valid() ? "OK" : "error";
  report["error_code"] = int(r.status);
  report["message"] = r.message;
  report["vertices"] = num_vertices(mesh);
  report["faces"] = num_faces(mesh);
  report["threads"] = SMSP::Thread_limit::available();
  report["weights_replaced"] = r.weights.replaced;
  report["weights_floor"] = r.weights.floor;
  report["returned_map"] = returned_map_name(r.returned_map);
  report["solved"] = r.solved;
  report["iterations"] = {{"relaxation_sweeps", r.solver.sweeps}, {"inverse", r.solver.inverse_iterations},
                          {"newton", r.solver.newton_iterations}};
  report["levels"] = json::array();
  for(const SMSP::Level_report& l : r.solver.levels)
    report["levels"].push_back({{"vertices", l.vertices}, {"failed_insertions", l.failed_insertions},
                                {"relaxation_sweeps", l.sweeps}, {"inverse", l.inverse_iterations},
                                {"newton", l.newton_iterations}, {"unguarded_finishes", l.unguarded_finishes},
                                {"residual", l.residual}, {"seconds", l.seconds}});
  report["residual"] = r.solver.residual;
  report["min_alpha"] = r.solver.min_alpha;
  report["certificate"] = certificate_json(r.certificate);
  report["distortion"] = distortion_json(distortion);
  if(optimized)
  {
    const SMSP::Optimization_report& o = r.optimization;
    report["optimizer"] = {{"status", get_error_message(o.status)}, {"kept_start", o.kept_start},
                           {"from_linear_conformal_map", o.from_linear_conformal_map},
                           {"levels", o.levels}, {"level_iterations", o.level_iterations},
                           {"iterations", o.iterations}, {"cancelled", o.cancelled}, {"seconds", o.seconds},
                           {"start_energy", o.start_energy < HUGE_VAL ? json(o.start_energy) : json(nullptr)},
                           {"energy", o.energy < HUGE_VAL ? json(o.energy) : json(nullptr)}};
    if(o.start_energy < HUGE_VAL) report["distortion_before"] = distortion_json(o.start_distortion);
  }
  return report;
}

// Maps INPUT to OUTPUT; the report holds what happened, and `reason` the one-line reason of a
// failure (empty on a certified success).
json map_mesh(const Settings& settings, const std::string& input, const std::string& output, std::string& reason)
{
  const auto start = std::chrono::steady_clock::now();
  json report = {{"input", input}, {"output", output}, {"weights", settings.weights_name},
                 {"method", settings.method_name}, {"solver", settings.solver_name}, {"optimize", settings.optimize_name}};
  if(settings.optimize_name == "area") report["conformal_weight"] = settings.conformal_weight;
  Mesh mesh;
  const SMSP::Validation_report v = read_input(settings, input, mesh);
  const double read_seconds = seconds_since(start);
  if(!v.is_valid())
  {
    report["status"] = "error";
    report["error_code"] = int(v.status);
    report["message"] = v.message;
    reason = input + ": " + v.message;
    return report;
  }
  auto spm = mesh.add_property_map<vertex_descriptor, Point_3>("v:smsp_sphere", Point_3(0, 0, 0)).first;
  auto wm = mesh.add_property_map<Mesh::Edge_index, double>("e:smsp_weight", 0.).first;
  Progress_line progress(settings);
  const SMSP::Parameterization_result r = solve(settings, mesh, spm, wm, progress);
  progress.finish();
  const bool optimized = settings.method == SMSP::Method::NULLSPACE && settings.optimize_name != "none";

  const auto d0 = std::chrono::steady_clock::now();
  const SMSP::Distortion_measures distortion = SMSP::measure_distortion(mesh, spm);
  const double distortion_seconds = seconds_since(d0);
  // OUTPUT holds a certified map only; the last iterate of another goes where asked.
  const auto w0 = std::chrono::steady_clock::now();
  const std::string destination = r.is_valid() ? output : settings.uncertified_file;
  bool written = false;
  if(r.returned_map != SMSP::Returned_map::NONE && !destination.empty())
  {
    Mesh sphere = mesh;
    for(vertex_descriptor u : vertices(sphere)) sphere.point(u) = spm[u];
    written = write_replacing(destination, [&](const std::string& name) {
      return CGAL::IO::write_polygon_mesh(name, sphere, CGAL::parameters::stream_precision(17));
    });
  }
  const double write_seconds = seconds_since(w0);

  print_result(settings, input, mesh, r, distortion, optimized);
  report.update(result_json(mesh, r, distortion, optimized));
  // Where a solve that did not converge fails, and how small the map is there.
  if(r.status == SMSP::ERROR_NOT_CONVERGED)
  {
    const SMSP::Residual_diagnosis diagnosis = SMSP::diagnose_residual(mesh, spm, wm);
    std::cout << "diagnosis: " << diagnosis.summary() << std::endl;
    report["diagnosis"] = diagnosis_json(diagnosis);
  }
  std::cout << "time: " << seconds_since(start) << " s" << std::endl;
  report["timings_seconds"] = {{"read_and_check_file", read_seconds}, {"validate", r.timings.validate},
                               {"weights", r.timings.weights}, {"initial", r.timings.initial},
                               {"solve", r.timings.solve}, {"certify", r.timings.certify},
                               {"distortion", distortion_seconds}, {"write", write_seconds},
                               {"total", seconds_since(start)}};
  if(optimized) report["timings_seconds"]["optimize"] = r.timings.optimize;
  if(!r.is_valid())
    reason = "NOT CERTIFIED: " + r.message
             + (written ? " (last iterate written to " + destination + ")" : " (" + output + " not written)");
  else if(!written)
    reason = "cannot write " + output;
  return report;
}

// Several meshes: one JSON line each in the report (default DIR/report.jsonl), then a summary
// line; a failed mesh does not stop the others; exit code 0 only if all are certified.
int map_batch(Settings settings, const std::vector<std::string>& inputs, const std::string& dir, std::string report_file)
{
  if(inputs.empty()) return fail("no input mesh (arguments or --list)");
  if(report_file.empty()) report_file = dir + "/report.jsonl";
  std::string error;
  if(!make_output_directory(dir, error)) return fail(error);
  std::ofstream report(report_file);
  if(!report) return fail("cannot write " + report_file);
  const auto start = std::chrono::steady_clock::now();
  std::size_t certified = 0, done = 0;
  json failed = json::array();
  for(const std::string& input : inputs)
  {
    if(interrupted) break;
    const std::size_t slash = input.find_last_of('/');
    std::string stem = input.substr(slash == std::string::npos ? 0 : slash + 1);
    stem = stem.substr(0, stem.find_last_of('.'));
    settings.progress_label = "[" + std::to_string(done + 1) + "/" + std::to_string(inputs.size()) + "] ";
    std::string reason;
    const json r = map_mesh(settings, input, dir + "/" + stem + "_sphere.off", reason);
    ++done;
    report << r.dump() << std::endl;
    if(reason.empty()) ++certified;
    else
    {
      std::cerr << "spherical_parameterize: " << reason << std::endl;
      failed.push_back(input);
    }
  }
  const json summary = {{"summary", {{"meshes", inputs.size()}, {"done", done}, {"certified", certified},
                                     {"failed", failed}, {"interrupted", bool(interrupted)},
                                     {"seconds", seconds_since(start)}}}};
  report << summary.dump() << std::endl;
  std::cout << "summary: " << certified << " of " << inputs.size() << " meshes certified"
            << (interrupted ? " (interrupted)" : "") << ", " << seconds_since(start) << " s; report " << report_file
            << std::endl;
  return report && certified == inputs.size() ? EXIT_SUCCESS : EXIT_FAILURE;
}

// The names in a list file: one per line; blank lines and lines starting with '#' skipped.
bool read_list(const std::string& file, std::vector<std::string>& names)
{
  std::ifstream in(file);
  if(!in) return false;
  for(std::string line; std::getline(in, line);)
  {
    line.erase(line.find_last_not_of(" \t\r") + 1);
    if(!line.empty() && line[0] != '#') names.push_back(line);
  }
  return true;
}

// Names to the enumerators; the reason of a wrong name or value, or empty.
std::string check_names(Settings& s)
{
  if(!weight_type_from_name(s.weights_name, s.weights))
    return "unknown weights '" + s.weights_name + "' (tutte, cotangent, inverse-length, authalic)";
  if(s.optimize_name != "area" && s.optimize_name != "conformal" && s.optimize_name != "isometric"
     && s.optimize_name != "none")
    return "unknown optimization '" + s.optimize_name + "' (area, conformal, isometric, none)";
  if(!(s.conformal_weight >= 0) || !std::isfinite(s.conformal_weight))
    return "the conformal weight must be finite and at least 0";
  if(s.solver_name != "multilevel" && s.solver_name != "relaxation-newton")
    return "unknown solver '" + s.solver_name + "' (multilevel, relaxation-newton)";
  if(s.method_name == "nullspace") s.method = SMSP::Method::NULLSPACE;
  else if(s.method_name == "stereographic") s.method = SMSP::Method::STEREOGRAPHIC;
  else if(s.method_name == "two-hemispheres") s.method = SMSP::Method::TWO_HEMISPHERES;
  else return "unknown method '" + s.method_name + "' (nullspace, stereographic, two-hemispheres)";
  return "";
}

} // namespace

int run(int argc, char** argv);

int main(int argc, char** argv)
{
  keep_freed_memory();  // fewer page faults (see its documentation)
  try
  {
    return run(argc, argv);
  }
  catch(const std::bad_alloc&)
  {
    return fail("out of memory: the mesh is too large for the memory available"
                + (memory_limit_mb > 0 ? " (--max-memory " + std::to_string(long(memory_limit_mb)) + " MB)" : std::string()));
  }
  catch(const std::exception& e)
  {
    return fail(std::string("internal error: ") + e.what());
  }
}

int run(int argc, char** argv)
{
  Settings settings;
  std::string report_file, output_dir, list_file;
  std::vector<std::string> files;
  bool verify_mode = false;
  int threads = 0;
  po::options_description visible("spherical_parameterize [options] INPUT OUTPUT\n"
                                  "spherical_parameterize [options] --output-dir DIR [--list FILE] [INPUT...]\n"
                                  "spherical_parameterize --verify MESH SPHERE\n\n"
                                  "Maps a closed genus-0 triangle mesh onto the unit sphere (Gotsman, Gu and\n"
                                  "Sheffer 2003) and certifies it bijective with exact predicates. INPUT: any\n"
                                  "file CGAL reads (OFF, OBJ, PLY, STL, ...); OUTPUT: the sphere mesh, same vertex\n"
                                  "order, OFF, OBJ or PLY by extension. Exit code 0 only on a certified success\n"
                                  "(of every mesh, with --output-dir).\n\nOptions");
  visible.add_options()
    ("help,h", "print this help")
    ("weights,w", po::value<std::string>(&settings.weights_name)->default_value("tutte"),
     "edge weights: tutte | cotangent | inverse-length | authalic")
    ("solver", po::value<std::string>(&settings.solver_name)->default_value("multilevel"),
     "nonlinear solver of the nullspace method: multilevel (coarse to fine from the tetrahedron) | "
     "relaxation-newton (from the stereographic map)")
    ("method,m", po::value<std::string>(&settings.method_name)->default_value("nullspace"),
     "nullspace | stereographic | two-hemispheres (a baseline of the paper alone, no solve)")
    ("report,r", po::value<std::string>(&report_file), "write a JSON report: status, timings, iterations, "
     "residual, certificate, distortion (with --output-dir: one JSON line per mesh and a summary line, "
     "default DIR/report.jsonl)")
    ("output-dir,o", po::value<std::string>(&output_dir), "map every INPUT (and every file of --list) into "
     "DIR/NAME_sphere.off, going on after a mesh that fails")
    ("list", po::value<std::string>(&list_file), "a file naming one input mesh per line (with --output-dir)")
    ("verify", po::bool_switch(&verify_mode), "certify SPHERE as an embedding of MESH (made by any program)")
    ("triangulate", po::bool_switch(&settings.triangulate), "split polygonal faces into triangles instead of rejecting them")
    ("optimize", po::value<std::string>(&settings.optimize_name)->default_value("area"),
     "lower the distortion, keeping the map certified: area (area preserving) | conformal (angle "
     "preserving) | isometric (symmetric Dirichlet: angles and areas) | none (the nullspace map)")
    ("optimize-seconds", po::value<double>(&settings.optimize_seconds), "time limit for the optimization")
    ("conformal-weight",
     po::value<double>(&settings.conformal_weight)
       ->default_value(settings.conformal_weight, as_typed(settings.conformal_weight)),
     "with --optimize area: the weight of the conformal term; larger keeps angles better and areas less well")
    ("max-seconds", po::value<double>(&settings.max_seconds), "time limit for the whole run (build, solve, optimization)")
    ("max-memory", po::value<double>(&memory_limit_mb)->default_value(default_memory_limit_mb(), "3/4 of the RAM"),
     "memory limit in MB (0: none): a mesh whose estimate exceeds it is refused before it is read, and an "
     "allocation past it ends the run with a message")
    ("threads", po::value<int>(&threads)->default_value(0, "0: all cores"),
     "the most threads to use; the map is the same on any number")
    ("write-uncertified", po::value<std::string>(&settings.uncertified_file),
     "if the map is not certified, write its last iterate to this file (OUTPUT holds certified maps only)")
    ("quiet,q", po::bool_switch(&settings.quiet), "no progress output");
  po::variables_map vm;
  std::string error;
  if(!parse_command_line(argc, argv, visible, files, vm, error)) return fail("bad command line: " + error + " (see --help)");
  if(vm.count("help")) { std::cout << visible << std::endl; return EXIT_SUCCESS; }
  const bool batch = !output_dir.empty();
  if(!batch && files.size() != 2) return fail("expected two files, INPUT and OUTPUT, or --output-dir (see --help)");
  if(!list_file.empty() && !batch) return fail("--list needs --output-dir");
  if(verify_mode) return batch ? fail("--verify takes MESH and SPHERE, not --output-dir") : verify(files[0], files[1], report_file);
  const std::string wrong = check_names(settings);
  if(!wrong.empty()) return fail(wrong);
  if(!vm["conformal-weight"].defaulted() && settings.optimize_name != "area")
    return fail("--conformal-weight applies to --optimize area only");
  if(threads < 0) return fail("--threads must be 0 (all cores) or more");
  std::optional<SMSP::Thread_limit> thread_limit;
  if(threads > 0) thread_limit.emplace(threads);
  if(!list_file.empty() && !read_list(list_file, files)) return fail("cannot read the list " + list_file);
  if(batch && !settings.uncertified_file.empty()) return fail("--write-uncertified takes one INPUT, not --output-dir");
  // Every output checked before the work.
  for(const std::string& file : {batch ? std::string() : files[1], report_file, settings.uncertified_file})
    if(!file.empty() && !check_writable(file, error)) return fail(error);

  std::signal(SIGINT, on_interrupt);
  limit_data_segment(memory_limit_mb);
  if(batch) return map_batch(settings, files, output_dir, report_file);
  std::string reason;
  const json report = map_mesh(settings, files[0], files[1], reason);
  if(!write_report(report_file, report)) return fail("cannot write " + report_file);
  return reason.empty() ? EXIT_SUCCESS : fail(reason);
}
