// A downstream program: maps an octahedron onto the sphere through the installed (or added)
// package, and exits 0 only if the map is certified.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/surface_mesh_spherical_parameterization.h>

#include <iostream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace SMSP = CGAL::Surface_mesh_spherical_parameterization;

int main()
{
  Mesh m;
  Mesh::Vertex_index v[6];
  const double p[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 2, 0}, {0, -2, 0}, {0, 0, 3}, {0, 0, -3}};
  for(int i = 0; i < 6; ++i) v[i] = m.add_vertex(K::Point_3(p[i][0], p[i][1], p[i][2]));
  const int f[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  for(const auto& t : f) m.add_face(v[t[0]], v[t[1]], v[t[2]]);
  auto spm = m.add_property_map<Mesh::Vertex_index, K::Point_3>("v:sphere").first;
  const SMSP::Parameterization_result r = SMSP::parameterize(m, spm);
  std::cout << "downstream: " << r.message << std::endl;
  return r.is_valid() && r.certificate.is_bijective ? 0 : 1;
}
