// The applications of a certified map.
// Point location: vertices, edge points and face interiors of an icosphere located as such;
// random directions located in exactly one face, the same by the tree, by the walk and by brute
// force; the interpolated sphere position points back along the direction; the mesh positions
// interpolated on spot's map; an uncertified map and bad directions refused.
// Remeshing: the icosphere is certified as its own map and resamples to itself; spot resampled
// on an icosphere gives a closed genus-0 mesh whose every vertex lies on spot; an uncertified
// map, a bad sampling and a memory limit refused with nothing written.
#include "test_support.h"

#include <CGAL/Surface_mesh_spherical_parameterization/IO/read_triangle_mesh.h>
#include <CGAL/Surface_mesh_spherical_parameterization/Sphere_point_location.h>
#include <CGAL/Surface_mesh_spherical_parameterization/make_icosphere.h>
#include <CGAL/Surface_mesh_spherical_parameterization/parameterize.h>
#include <CGAL/Surface_mesh_spherical_parameterization/resample_on_sphere.h>
#include <CGAL/Surface_mesh_spherical_parameterization/validate.h>
#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/boost/graph/generators.h>

#include <random>

namespace SMSP = CGAL::Surface_mesh_spherical_parameterization;
typedef Mesh::Property_map<Mesh::Vertex_index, Point_3> Sphere_map;
typedef SMSP::Sphere_point_location<Mesh, Sphere_map> Locator;

namespace {

Mesh icosphere(std::size_t level)
{
  Mesh m;
  SMSP_CHECK(SMSP::make_icosphere(level, m) == SMSP::OK && num_vertices(m) == SMSP::icosphere_vertices(level),
             "icosphere of level " << level << ": " << num_vertices(m) << " vertices");
  return m;
}

// Every face that holds d (brute force, exact).
std::size_t faces_holding(const Mesh& m, Sphere_map spm, const K::Vector_3& d)
{
  std::size_t n = 0;
  for(auto f : faces(m))
  {
    bool in = true;
    for(auto h : halfedges_around_face(halfedge(f, m), m))
      in = in && CGAL::orientation(Point_3(CGAL::ORIGIN), spm[source(h, m)], spm[target(h, m)], CGAL::ORIGIN + d)
                   != CGAL::NEGATIVE;
    n += in;
  }
  return n;
}

void test_point_location()
{
  // The icosphere, mapped onto itself.
  {
    const Mesh m = icosphere(2);
    const Sphere_map spm = m.points();
    const Locator locator(m, spm);
    SMSP_CHECK(locator.status() == SMSP::OK, "icosphere: certified");
    Locator::Location l;
    std::size_t vertices_found = 0, edges_found = 0, faces_found = 0;
    for(auto v : vertices(m))
    {
      const bool ok = locator.locate(spm[v].x(), spm[v].y(), spm[v].z(), l);
      const int k = ok ? int(std::find(l.vertices.begin(), l.vertices.end(), v) - l.vertices.begin()) : 3;
      vertices_found += ok && l.type == SMSP::Location_type::VERTEX && k < 3 && l.barycentric[k] == 1.;
    }
    for(auto e : edges(m))
    {
      // The sum of two unit vectors lies on the great circle of their edge: exactly on it only
      // if the sum is exact, so the test asks for the edge or the face next to it.
      const Point_3 a = spm[source(halfedge(e, m), m)], b = spm[target(halfedge(e, m), m)];
      const K::Vector_3 d = (a - CGAL::ORIGIN) + (b - CGAL::ORIGIN);
      edges_found += locator.locate(d.x(), d.y(), d.z(), l) && l.type != SMSP::Location_type::VERTEX
                     && std::find(l.vertices.begin(), l.vertices.end(), source(halfedge(e, m), m)) != l.vertices.end()
                     && std::find(l.vertices.begin(), l.vertices.end(), target(halfedge(e, m), m)) != l.vertices.end();
    }
    for(auto f : faces(m))
    {
      K::Vector_3 d(0, 0, 0);
      for(auto v : vertices_around_face(halfedge(f, m), m)) d = d + (spm[v] - CGAL::ORIGIN);
      faces_found += locator.locate(d.x(), d.y(), d.z(), l) && l.face == f && l.type == SMSP::Location_type::FACE
                     && std::abs(l.barycentric[0] - 1. / 3) < 1e-12 && std::abs(l.barycentric[1] - 1. / 3) < 1e-12;
    }
    SMSP_CHECK(vertices_found == num_vertices(m), "icosphere: " << vertices_found << " of " << num_vertices(m)
                                                                << " vertices located as vertices");
    SMSP_CHECK(edges_found == num_edges(m), "icosphere: " << edges_found << " of " << num_edges(m) << " edge points");
    SMSP_CHECK(faces_found == num_faces(m), "icosphere: " << faces_found << " of " << num_faces(m) << " face centres");
  }

  // Spot's certified map: random directions, three ways; interpolation.
  {
    Mesh m;
    SMSP_CHECK(SMSP::IO::read_triangle_mesh("data/spot.off", m).is_valid(), "spot: read");
    auto spm = m.add_property_map<Mesh::Vertex_index, Point_3>("v:sphere").first;
    SMSP_CHECK(SMSP::parameterize(m, spm).is_valid(), "spot: certified map");
    const Locator locator(m, spm);
    SMSP_CHECK(locator.status() == SMSP::OK && locator.certificate().is_bijective, "spot: locator certified");
    std::mt19937 random(7);
    std::normal_distribution<double> normal;
    std::size_t agree = 0, single = 0, points_back = 0, on_mesh = 0;
    const std::size_t n = 2000;
    Locator::Location previous;
    locator.locate(0, 0, 1, previous);
    for(std::size_t i = 0; i < n; ++i)
    {
      const K::Vector_3 d(normal(random), normal(random), normal(random));
      Locator::Location by_tree, by_walk;
      const bool t = locator.locate(d.x(), d.y(), d.z(), by_tree);
      const bool w = locator.locate(d.x(), d.y(), d.z(), previous.face, by_walk);
      agree += t && w && (by_tree.face == by_walk.face || by_tree.type != SMSP::Location_type::FACE);
      single += faces_holding(m, spm, d) == 1 && by_tree.type == SMSP::Location_type::FACE;
      // The interpolated sphere position lies on the ray of d.
      const Point_3 p = locator.interpolate_point(by_tree, spm);
      const K::Vector_3 q = p - CGAL::ORIGIN;
      points_back += std::sqrt(CGAL::cross_product(q, d).squared_length()) <= 1e-12 * std::sqrt(q.squared_length() * d.squared_length())
                     && q * d > 0;
      // The mesh position interpolated lies on the face's mesh triangle.
      const Point_3 x = locator.interpolate_point(by_tree, m.points());
      const double s = by_tree.barycentric[0] + by_tree.barycentric[1] + by_tree.barycentric[2];
      on_mesh += std::abs(s - 1) < 1e-12
                 && CGAL::squared_distance(x, K::Triangle_3(m.point(by_tree.vertices[0]), m.point(by_tree.vertices[1]),
                                                            m.point(by_tree.vertices[2]))) < 1e-20;
      previous = by_walk;
    }
    SMSP_CHECK(agree == n, "spot: tree and walk agree on " << agree << " of " << n);
    SMSP_CHECK(single == n, "spot: " << single << " of " << n << " random directions in exactly one face");
    SMSP_CHECK(points_back == n, "spot: " << points_back << " of " << n << " interpolated positions on the ray");
    SMSP_CHECK(on_mesh == n, "spot: " << on_mesh << " of " << n << " interpolated mesh points on their triangle");
    // A scalar attribute: the height, linear in the barycentric coordinates.
    auto height = m.add_property_map<Mesh::Vertex_index, double>("v:height").first;
    for(auto v : vertices(m)) height[v] = m.point(v).z();
    Locator::Location l;
    locator.locate(1, 2, 3, l);
    SMSP_CHECK(std::abs(locator.interpolate(l, height) - locator.interpolate_point(l, m.points()).z()) < 1e-12,
               "spot: a scalar attribute interpolates as the points do");

    // Bad input: a map that is not certified, zero and non-finite directions.
    SMSP_CHECK(!locator.locate(0, 0, 0, l) && !locator.locate(std::nan(""), 0, 1, l)
                 && !locator.locate(HUGE_VAL, 0, 1, l),
               "spot: zero and non-finite directions refused");
    const Locator bad(m, m.points());
    SMSP_CHECK(bad.status() == SMSP::ERROR_NOT_BIJECTIVE && !bad.locate(0, 0, 1, l) && !bad.locate(0, 0, 1, *faces(m).begin(), l),
               "the mesh itself as a sphere map: refused (" << bad.certificate().verdict() << ")");
  }
}

void test_remeshing()
{
  // The icosphere is its own certified map, and resamples to itself.
  const Mesh sphere = icosphere(3);
  SMSP_CHECK(SMSP::validate_triangle_mesh(sphere).is_valid() && SMSP::certify_spherical_embedding(sphere, sphere.points()).is_bijective,
             "icosphere: closed genus 0, and certified as its own map");
  {
    Mesh same;
    const SMSP::Resampling_report r = SMSP::resample_on_sphere(sphere, sphere.points(), sphere, same);
    double moved = 0;
    for(auto v : vertices(sphere)) moved = (std::max)(moved, std::sqrt(CGAL::squared_distance(sphere.point(v), same.point(v))));
    SMSP_CHECK(r.is_valid() && r.vertices == num_vertices(sphere) && r.faces == num_faces(sphere) && moved < 1e-14,
               "icosphere resampled on itself: " << r.message << ", vertices moved by " << moved);
  }

  // Spot on an icosphere: a closed genus-0 mesh on spot's surface.
  Mesh spot;
  SMSP_CHECK(SMSP::IO::read_triangle_mesh("data/spot.off", spot).is_valid(), "spot: read");
  auto spm = spot.add_property_map<Mesh::Vertex_index, Point_3>("v:sphere").first;
  SMSP_CHECK(SMSP::parameterize(spot, spm).is_valid(), "spot: certified map");
  {
    Mesh remeshed;
    const SMSP::Resampling_report r = SMSP::resample_on_sphere(spot, spm, sphere, remeshed);
    typedef CGAL::AABB_face_graph_triangle_primitive<Mesh> Primitive;
    CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>> tree(faces(spot).first, faces(spot).second, spot);
    std::size_t on_spot = 0;
    for(auto v : vertices(remeshed)) on_spot += tree.squared_distance(remeshed.point(v)) < 1e-24;
    SMSP_CHECK(r.is_valid() && SMSP::validate_triangle_mesh(remeshed).is_valid() && r.vertices == num_vertices(sphere),
               "spot resampled: " << r.message << ", closed genus 0");
    SMSP_CHECK(on_spot == num_vertices(remeshed), "spot resampled: " << on_spot << " of " << num_vertices(remeshed)
                                                                      << " vertices on spot's surface");
    SMSP_CHECK(r.walk_steps < 4 * num_vertices(sphere), "spot resampled: " << r.walk_steps << " walk steps for "
                                                                            << num_vertices(sphere) << " directions");
  }

  // Bad input: nothing written.
  Mesh tetrahedron, out;
  CGAL::make_tetrahedron(Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(0, 1, 0), Point_3(0, 0, 1), out);
  SMSP::Resampling_report r = SMSP::resample_on_sphere(spot, spot.points(), sphere, out);
  SMSP_CHECK(r.status == SMSP::ERROR_NOT_BIJECTIVE && num_vertices(out) == 4,
             "an uncertified map refused, nothing written: " << r.message);
  Mesh bad_sampling = sphere;
  bad_sampling.point(*vertices(bad_sampling).begin()) = Point_3(0, 0, 0);
  r = SMSP::resample_on_sphere(spot, spm, bad_sampling, out);
  SMSP_CHECK(r.status == SMSP::ERROR_INVALID_PARAMETER && num_vertices(out) == 4,
             "a sampling direction at the origin refused: " << r.message);
  r = SMSP::resample_on_sphere(spot, spm, sphere, out, SMSP::memory_limit(std::size_t(1) << 20));
  SMSP_CHECK(r.status == SMSP::ERROR_MEMORY_LIMIT && num_vertices(out) == 4, "a memory limit of 1 MB: " << r.message);
  SMSP_CHECK(SMSP::make_icosphere(14, out) == SMSP::ERROR_MEMORY_LIMIT && num_vertices(out) == 4
               && SMSP::make_icosphere(9, out, SMSP::memory_limit(std::size_t(1) << 30)) == SMSP::ERROR_MEMORY_LIMIT
               && num_vertices(out) == 4,
             "icospheres past the indices or the memory limit refused, nothing written");
}

} // namespace

int main()
{
  test_point_location();
  test_remeshing();
  return smsp_finish();
}
