// The exact certificate says yes on valid embeddings and no on each kind of invalid one.
#include "test_support.h"

#include <CGAL/surface_mesh_spherical_parameterization.h>
#include <CGAL/boost/graph/generators.h>

#include <cmath>

namespace SMSP = CGAL::Surface_mesh_spherical_parameterization;
typedef Mesh::Vertex_index V;

// A bipyramid over a k-gon whose equator vertices sit at angles 2 pi w j / k: a sphere covered
// w times when w > 1 (every face still spans less than 180 degrees).
static Mesh bipyramid(int k, int w)
{
  Mesh m;
  std::vector<V> e;
  for(int j = 0; j < k; ++j)
  {
    const double a = 2 * 3.14159265358979323846 * w * j / k;
    e.push_back(m.add_vertex(Point_3(std::cos(a), std::sin(a), 0)));
  }
  const V n = m.add_vertex(Point_3(0, 0, 1)), s = m.add_vertex(Point_3(0, 0, -1));
  for(int j = 0; j < k; ++j)
  {
    m.add_face(n, e[j], e[(j + 1) % k]);
    m.add_face(s, e[(j + 1) % k], e[j]);
  }
  return m;
}

int main()
{
  // Yes: an icosahedron on the sphere, and the same scaled per vertex by positive factors.
  Mesh ico;
  CGAL::make_icosahedron(ico, Point_3(0, 0, 0), 1.);
  SMSP::Certificate c = SMSP::certify_spherical_embedding(ico, ico.points());
  SMSP_CHECK(c.is_bijective && c.positive == 20 && c.degree == 1, "icosahedron: " << c.verdict());
  Mesh scaled = ico;
  double f = 1e-300;
  for(V v : vertices(scaled)) { const Point_3 p = scaled.point(v); scaled.point(v) = Point_3(f * p.x(), f * p.y(), f * p.z()); f *= 1e50; }
  c = SMSP::certify_spherical_embedding(scaled, scaled.points());
  SMSP_CHECK(c.is_bijective, "per-vertex scaling from 1e-300 to 1e+250 keeps the verdict: " << c.verdict());
  Mesh once = bipyramid(6, 1);
  SMSP_CHECK(SMSP::certify_spherical_embedding(once, once.points()).is_bijective, "hexagonal bipyramid");

  // No: a degree-2 cover with every face positive.
  Mesh twice = bipyramid(7, 2);
  c = SMSP::certify_spherical_embedding(twice, twice.points());
  SMSP_CHECK(!c.is_bijective && c.negative == 0 && c.degenerate == 0 && c.degree == 2, "double cover: " << c.verdict());

  // No: one flipped face. Move a vertex of a fine mesh just across the opposite edge of one face.
  {
    Mesh sphere;
    CGAL::make_icosahedron(sphere, Point_3(0, 0, 0), 1.);
    auto h = halfedge(*faces(sphere).begin(), sphere);
    const V v = target(h, sphere), a = target(next(h, sphere), sphere), b = source(h, sphere);
    const Point_3 pa = sphere.point(a), pb = sphere.point(b), pv = sphere.point(v);
    const Point_3 mid((pa.x() + pb.x()) / 2, (pa.y() + pb.y()) / 2, (pa.z() + pb.z()) / 2);
    sphere.point(v) = Point_3(mid.x() + 0.05 * (mid.x() - pv.x()), mid.y() + 0.05 * (mid.y() - pv.y()),
                              mid.z() + 0.05 * (mid.z() - pv.z()));
    c = SMSP::certify_spherical_embedding(sphere, sphere.points());
    SMSP_CHECK(!c.is_bijective && c.negative == 1, "one flipped face: " << c.verdict());
  }

  // No: a degenerate face (a vertex at the same position as its neighbour).
  {
    Mesh d = ico;
    auto h = *halfedges(d).begin();
    d.point(target(h, d)) = d.point(source(h, d));
    c = SMSP::certify_spherical_embedding(d, d.points());
    SMSP_CHECK(!c.is_bijective && c.degenerate >= 2, "coincident neighbours: " << c.verdict());
  }

  // No: everywhere inverted (a mirror image).
  {
    Mesh mirror = ico;
    for(V v : vertices(mirror)) { const Point_3 p = mirror.point(v); mirror.point(v) = Point_3(-p.x(), p.y(), p.z()); }
    c = SMSP::certify_spherical_embedding(mirror, mirror.points());
    SMSP_CHECK(!c.is_bijective && c.negative == 20 && c.degree == -1, "mirror: " << c.verdict());
  }

  // No: two non-adjacent vertices at the same position (octahedron poles).
  {
    Mesh oct = bipyramid(4, 1);
    V n(4), s(5);
    oct.point(s) = oct.point(n);
    c = SMSP::certify_spherical_embedding(oct, oct.points());
    SMSP_CHECK(!c.is_bijective, "two vertices at one position: " << c.verdict());
  }

  // No: positions at the origin or not finite.
  {
    Mesh bad = ico;
    bad.point(*vertices(bad).begin()) = Point_3(0, 0, 0);
    c = SMSP::certify_spherical_embedding(bad, bad.points());
    SMSP_CHECK(!c.is_bijective && c.invalid_positions == 1, "vertex at the origin: " << c.verdict());
    bad.point(*vertices(bad).begin()) = Point_3(std::numeric_limits<double>::infinity(), 0, 0);
    SMSP_CHECK(!SMSP::certify_spherical_embedding(bad, bad.points()).is_bijective, "infinite position");
  }

  // A sliver that a double determinant gets wrong: three points 1e-17 apart on a great circle.
  {
    Mesh t;
    const V a = t.add_vertex(Point_3(1, 0, 0)), b = t.add_vertex(Point_3(1, 1e-17, 0)),
            cc = t.add_vertex(Point_3(1, 2e-17, 0)), d = t.add_vertex(Point_3(-1, 0, 1));
    t.add_face(a, b, cc);
    t.add_face(a, d, b);
    t.add_face(b, d, cc);
    t.add_face(cc, d, a);
    c = SMSP::certify_spherical_embedding(t, t.points());
    SMSP_CHECK(!c.is_bijective && c.degenerate >= 1, "collinear sliver is degenerate, exactly: " << c.verdict());
  }
  return smsp_finish();
}
