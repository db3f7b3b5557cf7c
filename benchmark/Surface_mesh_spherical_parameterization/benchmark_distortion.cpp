// The paper's comparison as a table: for each mesh and each method (the nullspace method with
// the four weights, and the two baselines), the angle, area and edge-length distortion, the
// inverted faces, the certificate verdict and the time. Markdown on the standard output.
//
//   benchmark_distortion [--max-seconds S] [--max-vertices N] [--shared DIR] [MESH ...]
//
// Without meshes: every .off of DIR (default ../shared/meshes, run from the repository root)
// with at most N vertices (default 50000); if DIR is absent, the bundled meshes. A nullspace
// solve that reaches the time limit is reported as "not converged in S s", with the
// certificate and distortion of its last iterate.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/surface_mesh_spherical_parameterization.h>
#include "../../examples/Surface_mesh_spherical_parameterization/program_support.h"

#include <boost/program_options.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace SMSP = CGAL::Surface_mesh_spherical_parameterization;
namespace po = boost::program_options;

namespace {

// The vertex count of a mesh file's header, or 0 if it cannot be read (such files are listed anyway).
std::size_t header_vertices(const std::string& file)
{
  SMSP::IO::Mesh_file_header header;
  return SMSP::IO::read_mesh_file_header(file, header).is_valid() ? std::size_t(header.vertices) : 0;
}

std::string verdict(const SMSP::Parameterization_result& r, double max_seconds)
{
  if(r.status == SMSP::OK) return "bijective";
  if(r.status == SMSP::ERROR_NOT_CONVERGED)
    return (r.solver.cancelled ? "not converged in " + fixed(max_seconds, 0) + " s" : std::string("not converged"))
           + "; last iterate " + r.certificate.verdict();
  if(r.status == SMSP::ERROR_NOT_BIJECTIVE) return r.certificate.verdict();
  return r.message;
}

// The .off files of `shared` of at most `max_vertices` vertices, smallest first; the bundled
// meshes if `shared` is absent.
std::vector<std::string> default_meshes(const std::string& shared, std::size_t max_vertices)
{
  std::vector<std::string> files;
  std::error_code error;
  if(std::filesystem::is_directory(shared, error))
  {
    std::vector<std::pair<std::size_t, std::string>> sized;
    for(const auto& entry : std::filesystem::directory_iterator(shared, error))
      if(entry.path().extension() == ".off") sized.emplace_back(header_vertices(entry.path().string()), entry.path().string());
    std::sort(sized.begin(), sized.end());
    for(const auto& s : sized)
      if(s.first <= max_vertices) files.push_back(s.second);
      else std::cout << "NOTICE: skipping " << s.second << " (" << s.first << " vertices > " << max_vertices << ")\n";
  }
  else
  {
    std::cout << "NOTICE: " << shared << " not found; using the bundled meshes\n";
    for(const char* m : {"dragknob", "spot"})
      files.push_back(std::string("examples/Surface_mesh_spherical_parameterization/data/") + m + ".off");
  }
  return files;
}

} // namespace

int main(int argc, char** argv)
{
  double max_seconds = 60;
  std::size_t max_vertices = 50000;
  std::string shared = "../shared/meshes";
  std::vector<std::string> files;
  po::options_description visible("benchmark_distortion [options] [MESH ...]\n\nOptions");
  visible.add_options()
    ("help,h", "print this help")
    ("max-seconds", po::value<double>(&max_seconds)->default_value(60), "time limit of each nullspace solve")
    ("max-vertices", po::value<std::size_t>(&max_vertices)->default_value(50000), "skip larger meshes of --shared")
    ("shared", po::value<std::string>(&shared)->default_value(shared), "folder of the development meshes");
  po::variables_map vm;
  std::string error;
  if(!parse_command_line(argc, argv, visible, files, vm, error))
  {
    std::cerr << "benchmark_distortion: " << error << "\n";
    return 1;
  }
  if(vm.count("help")) { std::cout << visible << "\n"; return 0; }

  if(files.empty()) files = default_meshes(shared, max_vertices);

  struct Method { const char* name; SMSP::Method method; SMSP::Weight_type weights; };
  const Method methods[] = {{"tutte", SMSP::Method::NULLSPACE, SMSP::Weight_type::TUTTE},
                            {"cotangent", SMSP::Method::NULLSPACE, SMSP::Weight_type::COTANGENT},
                            {"inverse-length", SMSP::Method::NULLSPACE, SMSP::Weight_type::INVERSE_LENGTH},
                            {"authalic", SMSP::Method::NULLSPACE, SMSP::Weight_type::AUTHALIC},
                            {"stereographic", SMSP::Method::STEREOGRAPHIC, SMSP::Weight_type::TUTTE},
                            {"two-hemispheres", SMSP::Method::TWO_HEMISPHERES, SMSP::Weight_type::TUTTE}};
  std::cout << "| mesh | V | method | angle mean / max (deg) | area mean / max | length mean / max | ln-area mean / max | "
               "QC mean / max | inverted | certificate | time (s) |\n|---|---:|---|---|---|---|---|---|---:|---|---:|"
            << std::endl;
  for(const std::string& file : files)
  {
    Mesh mesh;
    const SMSP::Validation_report v = SMSP::IO::read_triangle_mesh(file, mesh);
    const std::string name = std::filesystem::path(file).filename().string();
    if(!v.is_valid()) { std::cout << "| " << name << " | | | invalid input: " << v.message << " | | | | | | | |" << std::endl; continue; }
    for(const Method& m : methods)
    {
      auto spm = mesh.add_property_map<Mesh::Vertex_index, K::Point_3>("v:smsp_sphere", K::Point_3(0, 0, 1)).first;
      const auto start = std::chrono::steady_clock::now();
      const SMSP::Parameterization_result r = SMSP::parameterize(
        mesh, spm, SMSP::weight_type(m.weights, SMSP::method(m.method)).maximum_running_time(max_seconds));
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const bool measured = r.status == SMSP::OK || r.status == SMSP::ERROR_NOT_BIJECTIVE || r.status == SMSP::ERROR_NOT_CONVERGED;
      std::cout << "| " << name << " | " << num_vertices(mesh) << " | " << m.name << " | ";
      if(measured)
      {
        const SMSP::Distortion_measures d = SMSP::measure_distortion(mesh, spm);
        std::cout << fixed(d.angle.mean, 1) << " / " << fixed(d.angle.max, 1) << " | " << fixed(d.area.mean, 1) << " / "
                  << fixed(d.area.max, 0) << " | " << fixed(d.length.mean, 2) << " / " << fixed(d.length.max, 1) << " | "
                  << fixed(d.log_area.mean, 2) << " / " << fixed(d.log_area.max, 1) << " | " << fixed(d.quasi_conformal.mean, 2)
                  << " / " << fixed(d.quasi_conformal.max, 1) << " | " << r.certificate.negative << " | ";
      }
      else
        std::cout << " | | | | | | ";
      std::cout << verdict(r, max_seconds) << " | " << fixed(seconds, 2) << " |" << std::endl;
      mesh.remove_property_map(spm);
    }
  }
  return 0;
}
