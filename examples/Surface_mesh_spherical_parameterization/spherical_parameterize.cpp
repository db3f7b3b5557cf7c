// The command-line tool: maps a closed genus-0 triangle mesh onto the unit sphere and
// certifies the result, or certifies an embedding made by another program (--verify).
//
//   spherical_parameterize [options] INPUT OUTPUT
//   spherical_parameterize --verify MESH SPHERE
//
// Exit code 0 only on a certified success; otherwise a one-line reason on stderr.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/surface_mesh_spherical_parameterization.h>

#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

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
  if(file.empty()) return true;
  std::ofstream out(file);
  out << report.dump(2) << std::endl;
  return bool(out);
}

int verify(const std::string& mesh_file, const std::string& sphere_file, const std::string& report_file)
{
  Mesh mesh;
  const SMSP::Validation_report v = SMSP::IO::read_triangle_mesh(mesh_file, mesh);
  if(!v.is_valid()) return fail(mesh_file + ": " + v.message);
  std::vector<Point_3> sphere_points;
  std::vector<std::vector<std::size_t>> sphere_faces, mesh_faces;
  if(!CGAL::IO::read_polygon_soup(sphere_file, sphere_points, sphere_faces, CGAL::parameters::verbose(false)))
    return fail(sphere_file + ": " + SMSP::internal::diagnose_unreadable_file(sphere_file).message);
  std::vector<Point_3> mesh_points;
  CGAL::IO::read_polygon_soup(mesh_file, mesh_points, mesh_faces, CGAL::parameters::verbose(false));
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

} // namespace

int run(int argc, char** argv);

int main(int argc, char** argv)
{
  SMSP::keep_freed_memory();  // fewer page faults (see its documentation)
  try
  {
    return run(argc, argv);
  }
  catch(const std::bad_alloc&)
  {
    return fail("out of memory: the mesh is too large for the memory available");
  }
  catch(const std::exception& e)
  {
    return fail(std::string("internal error: ") + e.what());
  }
}

int run(int argc, char** argv)
{
  std::string weights_name = "tutte", solver_name = "multilevel", method_name = "nullspace", optimize_name = "area",
              report_file;
  std::vector<std::string> files;
  bool verify_mode = false;
  po::options_description visible("spherical_parameterize [options] INPUT OUTPUT\n"
                                  "spherical_parameterize --verify MESH SPHERE\n\n"
                                  "Maps a closed genus-0 triangle mesh onto the unit sphere (Gotsman, Gu and\n"
                                  "Sheffer 2003) and certifies it bijective with exact predicates. INPUT: any\n"
                                  "file CGAL reads (OFF, OBJ, PLY, STL, ...); OUTPUT: the sphere mesh, same vertex\n"
                                  "order, OFF, OBJ or PLY by extension. Exit code 0 only on a certified success.\n\nOptions");
  visible.add_options()
    ("help,h", "print this help")
    ("weights,w", po::value<std::string>(&weights_name)->default_value("tutte"),
     "edge weights: tutte | cotangent | inverse-length | authalic")
    ("solver", po::value<std::string>(&solver_name)->default_value("multilevel"),
     "nonlinear solver of the nullspace method: multilevel (coarse to fine from the tetrahedron) | "
     "relaxation-newton (from the stereographic map)")
    ("method,m", po::value<std::string>(&method_name)->default_value("nullspace"),
     "nullspace | stereographic | two-hemispheres (a baseline of the paper alone, no solve)")
    ("report,r", po::value<std::string>(&report_file), "write a JSON report: status, timings, iterations, "
     "residual, certificate, distortion")
    ("verify", po::bool_switch(&verify_mode), "certify SPHERE as an embedding of MESH (made by any program)")
    ("triangulate", "split polygonal faces into triangles instead of rejecting them")
    ("optimize", po::value<std::string>(&optimize_name)->default_value("area"),
     "after the solve, lower the distortion, keeping the map certified: area (area preserving) | "
     "isometric (symmetric Dirichlet: angles and areas) | none (the nullspace map)")
    ("optimize-seconds", po::value<double>(), "time limit for the optimization")
    ("max-seconds", po::value<double>(), "time limit for the solver")
    ("quiet,q", "no progress output");
  po::options_description hidden;
  hidden.add_options()("files", po::value<std::vector<std::string>>(&files));
  po::options_description all;
  all.add(visible).add(hidden);
  po::positional_options_description positional;
  positional.add("files", -1);
  po::variables_map vm;
  try
  {
    po::store(po::command_line_parser(argc, argv).options(all).positional(positional).run(), vm);
    po::notify(vm);
  }
  catch(const std::exception& e) { return fail(std::string("bad command line: ") + e.what() + " (see --help)"); }
  if(vm.count("help")) { std::cout << visible << std::endl; return EXIT_SUCCESS; }
  if(files.size() != 2) return fail("expected two files, INPUT and OUTPUT (see --help)");
  if(verify_mode) return verify(files[0], files[1], report_file);

  SMSP::Weight_type weights;
  if(weights_name == "tutte") weights = SMSP::Weight_type::TUTTE;
  else if(weights_name == "cotangent") weights = SMSP::Weight_type::COTANGENT;
  else if(weights_name == "inverse-length") weights = SMSP::Weight_type::INVERSE_LENGTH;
  else if(weights_name == "authalic") weights = SMSP::Weight_type::AUTHALIC;
  else return fail("unknown weights '" + weights_name + "' (tutte, cotangent, inverse-length, authalic)");
  if(optimize_name != "area" && optimize_name != "isometric" && optimize_name != "none")
    return fail("unknown optimization '" + optimize_name + "' (area, isometric, none)");
  if(solver_name != "multilevel" && solver_name != "relaxation-newton")
    return fail("unknown solver '" + solver_name + "' (multilevel, relaxation-newton)");
  SMSP::Method method;
  if(method_name == "nullspace") method = SMSP::Method::NULLSPACE;
  else if(method_name == "stereographic") method = SMSP::Method::STEREOGRAPHIC;
  else if(method_name == "two-hemispheres") method = SMSP::Method::TWO_HEMISPHERES;
  else return fail("unknown method '" + method_name + "' (nullspace, stereographic, two-hemispheres)");

  const auto start = std::chrono::steady_clock::now();
  Mesh mesh;
  const SMSP::Validation_report v = SMSP::IO::read_triangle_mesh(files[0], mesh, vm.count("triangulate") > 0);
  const double read_seconds = seconds_since(start);
  json report = {{"input", files[0]}, {"output", files[1]}, {"weights", weights_name}, {"method", method_name},
                 {"solver", solver_name}, {"optimize", optimize_name}};
  if(!v.is_valid())
  {
    report["status"] = "error";
    report["message"] = v.message;
    write_report(report_file, report);
    return fail(files[0] + ": " + v.message);
  }

  std::signal(SIGINT, on_interrupt);
  const bool quiet = vm.count("quiet") > 0;
  SMSP::Progress_callback progress = [quiet](const SMSP::Solver_progress& p) {
    if(!quiet && p.seconds >= 2)
      std::cerr << "  solving: " << p.sweeps << " sweeps, " << p.newton_iterations << " Newton steps, residual "
                << p.residual << ", " << p.seconds << " s" << std::endl;
    return !interrupted;
  };
  auto spm = mesh.add_property_map<vertex_descriptor, Point_3>("v:smsp_sphere", Point_3(0, 0, 0)).first;
  auto wm = mesh.add_property_map<Mesh::Edge_index, double>("e:smsp_weight", 0.).first;
  const double max_seconds = vm.count("max-seconds") ? vm["max-seconds"].as<double>()
                                                     : std::numeric_limits<double>::infinity();
  SMSP::Optimizer_options optimizer_options;
  optimizer_options.max_seconds = vm.count("optimize-seconds") ? vm["optimize-seconds"].as<double>()
                                                                : std::numeric_limits<double>::infinity();
  optimizer_options.progress = [quiet](const SMSP::Solver_progress& p) {
    if(!quiet && p.seconds >= 2) std::cerr << "  optimizing: " << p.seconds << " s" << std::endl;
    return !interrupted;
  };
  auto solve = [&](auto solver) {
    auto np = SMSP::nonlinear_solver(solver, SMSP::weight_type(weights, SMSP::edge_weight_map(wm, SMSP::progress_callback(
                                                                  progress, SMSP::method(method)))))
                .maximum_running_time(max_seconds);
    if(method != SMSP::Method::NULLSPACE || optimize_name == "none") return SMSP::parameterize(mesh, spm, np);
    if(optimize_name == "isometric")
      return SMSP::parameterize(mesh, spm, SMSP::distortion_optimizer(SMSP::Isometric_optimizer<>(optimizer_options), np));
    return SMSP::parameterize(mesh, spm, SMSP::distortion_optimizer(SMSP::Area_preserving_optimizer<>(optimizer_options), np));
  };
  const SMSP::Parameterization_result r =
    solver_name == "multilevel" ? solve(SMSP::Multilevel_solver<>()) : solve(SMSP::Relaxation_Newton_solver<>());
  const bool optimized = method == SMSP::Method::NULLSPACE && optimize_name != "none";

  const auto d0 = std::chrono::steady_clock::now();
  const SMSP::Distortion_measures distortion = SMSP::measure_distortion(mesh, spm);
  const double distortion_seconds = seconds_since(d0);

  const auto w0 = std::chrono::steady_clock::now();
  bool written = false;
  if(r.validation.is_valid())
  {
    Mesh sphere = mesh;
    for(vertex_descriptor u : vertices(sphere)) sphere.point(u) = spm[u];
    written = CGAL::IO::write_polygon_mesh(files[1], sphere, CGAL::parameters::stream_precision(17));
  }
  const double write_seconds = seconds_since(w0);

  std::cout << files[0] << ": " << num_vertices(mesh) << " vertices, " << num_faces(mesh) << " faces, weights "
            << weights_name << " (" << r.weights.replaced << " raised to the floor), method " << method_name << std::endl;
  std::cout << "solver: " << r.solver.sweeps << " relaxation sweeps, " << r.solver.inverse_iterations
            << " inverse iterations, " << r.solver.newton_iterations << " Newton steps, residual "
            << r.solver.residual << ", min alpha " << r.solver.min_alpha << std::endl;
  const SMSP::Optimization_report& o = r.optimization;
  if(optimized)
    std::cout << "optimizer (" << optimize_name << "): " << get_error_message(o.status) << ", "
              << (o.kept_start ? "from the solver's map" : "built coarse to fine") << ", " << o.levels << " levels, "
              << o.level_iterations << " + " << o.iterations << " Newton steps, energy " << o.start_energy << " -> "
              << o.energy << (o.cancelled ? " (stopped by the time limit)" : "") << ", " << o.seconds << " s" << std::endl;
  print_certificate(r.certificate);
  print_distortion(optimized ? "distortion before optimizing" : "", o.start_distortion, optimized && o.start_energy < HUGE_VAL);
  print_distortion("distortion", distortion, true);
  // Where a solve that did not converge fails, and how small the map is there.
  if(r.status == SMSP::ERROR_NOT_CONVERGED)
  {
    const SMSP::Residual_diagnosis diagnosis = SMSP::diagnose_residual(mesh, spm, wm);
    std::cout << "diagnosis: " << diagnosis.summary() << std::endl;
    report["diagnosis"] = diagnosis_json(diagnosis);
  }
  std::cout << "time: " << seconds_since(start) << " s" << std::endl;

  report["status"] = r.is_valid() ? "OK" : "error";
  report["error_code"] = int(r.status);
  report["message"] = r.message;
  report["vertices"] = num_vertices(mesh);
  report["faces"] = num_faces(mesh);
  report["weights_replaced"] = r.weights.replaced;
  report["weights_floor"] = r.weights.floor;
  report["timings_seconds"] = {{"read_and_check_file", read_seconds}, {"validate", r.timings.validate},
                               {"weights", r.timings.weights}, {"initial", r.timings.initial},
                               {"solve", r.timings.solve}, {"certify", r.timings.certify},
                               {"distortion", distortion_seconds}, {"write", write_seconds},
                               {"total", seconds_since(start)}};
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
    report["timings_seconds"]["optimize"] = r.timings.optimize;
    report["optimizer"] = {{"status", get_error_message(o.status)}, {"kept_start", o.kept_start},
                           {"levels", o.levels}, {"level_iterations", o.level_iterations},
                           {"iterations", o.iterations}, {"cancelled", o.cancelled}, {"seconds", o.seconds},
                           {"start_energy", o.start_energy < HUGE_VAL ? json(o.start_energy) : json(nullptr)},
                           {"energy", o.energy < HUGE_VAL ? json(o.energy) : json(nullptr)}};
    if(o.start_energy < HUGE_VAL) report["distortion_before"] = distortion_json(o.start_distortion);
  }
  if(!write_report(report_file, report)) return fail("cannot write " + report_file);
  if(!r.is_valid()) return fail("NOT CERTIFIED: " + r.message + (written ? " (last iterate written to " + files[1] + ")" : ""));
  if(!written) return fail("cannot write " + files[1]);
  return EXIT_SUCCESS;
}
