// libFuzzer target: the certificate on arbitrary sphere positions (raw doubles, NaN, infinities,
// denormals included) for a bipyramid of 3..18 equator vertices. Checks its invariants: counts
// add up, a "bijective" verdict means all faces positive and degree 1, and the verdict does not
// change when each vertex is scaled by a power of two (exact in floating point).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_spherical_parameterization/verify.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace SMSP = CGAL::Surface_mesh_spherical_parameterization;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if(size < 1) return 0;
  const int k = 3 + data[0] % 16;
  const std::size_t nv = std::size_t(k) + 2;
  if(size < 1 + nv * 25) return 0;
  Mesh m;
  std::vector<Mesh::Vertex_index> v;
  const std::uint8_t* p = data + 1;
  std::vector<int> exponent;
  for(std::size_t i = 0; i < nv; ++i, p += 25)
  {
    double c[3];
    std::memcpy(c, p, 24);
    v.push_back(m.add_vertex(K::Point_3(c[0], c[1], c[2])));
    exponent.push_back(int(p[24] % 17) - 8);
  }
  const auto n = v[std::size_t(k)], s = v[std::size_t(k) + 1];
  for(int j = 0; j < k; ++j)
  {
    m.add_face(n, v[std::size_t(j)], v[std::size_t((j + 1) % k)]);
    m.add_face(s, v[std::size_t((j + 1) % k)], v[std::size_t(j)]);
  }
  const SMSP::Certificate c = SMSP::certify_spherical_embedding(m, m.points());
  if(c.faces != 2 * std::size_t(k) || c.positive + c.negative + c.degenerate != c.faces) std::abort();
  if(c.is_bijective && (c.negative != 0 || c.degenerate != 0 || c.degree != 1 || c.invalid_positions != 0))
    std::abort();
  // Power-of-two scaling is exact when nothing overflows or underflows.
  bool exact = true;
  for(auto u : vertices(m))
    for(int d = 0; d < 3; ++d)
    {
      const double x = m.point(u)[d];
      exact = exact && std::isfinite(x) && (x == 0 || (std::abs(x) > 1e-290 && std::abs(x) < 1e290));
    }
  if(!exact) return 0;
  for(auto u : vertices(m))
  {
    const double f = std::ldexp(1., exponent[u.idx()]);
    const K::Point_3 q = m.point(u);
    m.point(u) = K::Point_3(f * q.x(), f * q.y(), f * q.z());
  }
  const SMSP::Certificate d = SMSP::certify_spherical_embedding(m, m.points());
  if(d.is_bijective != c.is_bijective || d.positive != c.positive || d.negative != c.negative) std::abort();
  return 0;
}
