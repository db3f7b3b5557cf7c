// libFuzzer target: the whole input path. The first byte picks the format (OFF, OBJ, PLY,
// STL), the rest is the file. Reading, validation and, for small valid meshes, the full
// parameterization must never crash, and must never report an uncertified success.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/surface_mesh_spherical_parameterization.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <unistd.h>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace SMSP = CGAL::Surface_mesh_spherical_parameterization;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if(size < 1) return 0;
  static const char* const extensions[] = {".off", ".obj", ".ply", ".stl"};
  const std::string file = "/tmp/smsp_fuzz_" + std::to_string(getpid()) + extensions[data[0] % 4];
  {
    std::ofstream out(file, std::ios::binary);
    out.write(reinterpret_cast<const char*>(data + 1), std::streamsize(size - 1));
  }
  Mesh mesh;
  const SMSP::Validation_report r = SMSP::IO::read_triangle_mesh(file, mesh);
  std::remove(file.c_str());
  if(r.message.empty()) std::abort();                       // every outcome has a message
  if(!r.is_valid()) return 0;
  if(!SMSP::validate_triangle_mesh(mesh).is_valid()) std::abort();  // the two validators agree
  if(num_vertices(mesh) > 200) return 0;
  auto spm = mesh.add_property_map<Mesh::Vertex_index, K::Point_3>("v:s").first;
  const SMSP::Parameterization_result p =
    SMSP::parameterize(mesh, spm, CGAL::parameters::number_of_iterations(2000).maximum_running_time(0.5));
  if(p.is_valid() && !(p.certificate.is_bijective && p.solver.residual <= 1e-10)) std::abort();
  return 0;
}
