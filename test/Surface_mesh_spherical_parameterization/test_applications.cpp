// The applications of a certified map.
// Point location: vertices, edge points and face interiors of an icosphere located as such;
// random directions located in exactly one face, the same by the tree, by the walk and by brute
// force; the interpolated sphere position points back along the direction; the mesh positions
// interpolated on spot's map; an uncertified map and bad directions refused.
// Remeshing: the icosphere is certified as its own map and resamples to itself; spot resampled
// on an icosphere gives a closed genus-0 mesh whose every vertex lies on spot; an uncertified
// map, a bad sampling and a memory limit refused with nothing written.
// Spherical harmonics: closed forms of degrees 0 to 2, the addition theorem up to degree 40;
// the icosphere's coordinate functions have only degrees 0 and 1, converging with the level;
// spot's reconstruction error falls with the degree; an uncertified map refused.
// Texture coordinates: on spot, no uv triangle of either layout is inverted or wraps around; the
// equirectangular latitudes of an icosphere with antipodal poles are exact; an uncertified map
// and poles that share a face refused, nothing written.
// Correspondence: landmarks that are a known rotation are recovered, and the search finds it
// without them; transfer from a mesh to itself is the identity; landmarks out of range, repeated
// or too few refused.
#include "test_support.h"

#include <CGAL/Surface_mesh_spherical_parameterization/IO/read_triangle_mesh.h>
#include <CGAL/Surface_mesh_spherical_parameterization/Sphere_point_location.h>
#include <CGAL/Surface_mesh_spherical_parameterization/make_icosphere.h>
#include <CGAL/Surface_mesh_spherical_parameterization/parameterize.h>
#include <CGAL/Surface_mesh_spherical_parameterization/resample_on_sphere.h>
#include <CGAL/Surface_mesh_spherical_parameterization/sphere_correspondence.h>
#include <CGAL/Surface_mesh_spherical_parameterization/sphere_uv.h>
#include <CGAL/Surface_mesh_spherical_parameterization/spherical_harmonics.h>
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
#if CGAL_VERSION_NR >= 1060000000
    typedef CGAL::AABB_traits_3<K, Primitive> Traits;
#else
    typedef CGAL::AABB_traits<K, Primitive> Traits;
#endif
    CGAL::AABB_tree<Traits> tree(faces(spot).first, faces(spot).second, spot);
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

// The largest power of degrees 2 to L over that of degree 1, for the icosphere of `level`
// mapped to itself and moved by `shift`; the coefficients in `expansion`.
double icosphere_harmonics(std::size_t level, const K::Vector_3& shift, SMSP::Spherical_harmonic_expansion& expansion)
{
  const Mesh sphere = icosphere(level);
  Mesh moved = sphere;
  for(auto v : vertices(moved)) moved.point(v) = moved.point(v) + shift;
  SMSP_CHECK(SMSP::spherical_harmonic_expansion(sphere, sphere.points(), 6, expansion,
                                                CGAL::parameters::vertex_point_map(moved.points())) == SMSP::OK,
             "icosphere " << level << ": expanded");
  double high = 0;
  for(std::size_t l = 2; l <= 6; ++l) high = (std::max)(high, expansion.power(l));
  return high / expansion.power(1);
}

void test_spherical_harmonics()
{
  const double pi = 3.14159265358979323846;
  std::mt19937 random(11);
  std::normal_distribution<double> normal;
  std::size_t closed_forms = 0, addition = 0;
  const std::size_t n = 200;
  std::vector<double> y;
  for(std::size_t i = 0; i < n; ++i)
  {
    K::Vector_3 d(normal(random), normal(random), normal(random));
    SMSP::spherical_harmonics(40, d.x(), d.y(), d.z(), y);
    d = d / std::sqrt(d.squared_length());
    const double a = d.x(), b = d.y(), c = d.z(), k1 = std::sqrt(3 / (4 * pi)), k2 = std::sqrt(15 / pi);
    const double expected[9] = {0.5 / std::sqrt(pi), k1 * b, k1 * c, k1 * a, k2 / 2 * a * b, k2 / 2 * b * c,
                                std::sqrt(5 / pi) / 4 * (3 * c * c - 1), k2 / 2 * a * c, k2 / 4 * (a * a - b * b)};
    bool same = true;
    for(int k = 0; k < 9; ++k) same = same && std::abs(y[k] - expected[k]) < 1e-14;
    closed_forms += same;
    bool sums = true;
    for(std::size_t l = 0; l <= 40; ++l)
    {
      double sum = 0;
      for(std::size_t k = l * l; k < (l + 1) * (l + 1); ++k) sum += y[k] * y[k];
      sums = sums && std::abs(sum - (2. * l + 1) / (4 * pi)) < 1e-11 * (2. * l + 1);
    }
    addition += sums;
  }
  SMSP_CHECK(closed_forms == n, "harmonics of degree 0 to 2 equal their closed forms at " << closed_forms << " of " << n);
  SMSP_CHECK(addition == n, "the addition theorem holds to degree 40 at " << addition << " of " << n);

  // The coordinate functions of a sphere: x = sqrt(4 pi / 3) Y_11, the shift in degree 0.
  SMSP::Spherical_harmonic_expansion coarse, fine;
  const K::Vector_3 shift(1, 2, 3);
  const double coarse_high = icosphere_harmonics(4, shift, coarse), fine_high = icosphere_harmonics(5, shift, fine);
  const double c1 = std::sqrt(4 * pi / 3), c0 = std::sqrt(4 * pi);
  SMSP_CHECK(fine_high < 1e-9 && fine_high < coarse_high / 8,
             "icosphere: the power of degrees 2 to 6 over that of degree 1 is " << coarse_high << " at level 4, "
                                                                               << fine_high << " at level 5");
  SMSP_CHECK(std::abs(fine.coefficients[3][0] - c1) < 1e-3 * c1 && std::abs(fine.coefficients[1][1] - c1) < 1e-3 * c1
               && std::abs(fine.coefficients[2][2] - c1) < 1e-3 * c1,
             "icosphere: x, y, z are sqrt(4 pi / 3) times Y_11, Y_1-1, Y_10 (" << fine.coefficients[3][0] << ")");
  SMSP_CHECK(std::abs(fine.coefficients[0][0] - c0) < 1e-3 * c0 && std::abs(fine.coefficients[0][2] - 3 * c0) < 3e-3 * c0,
             "icosphere moved by (1, 2, 3): degree 0 holds the shift (" << fine.coefficients[0][0] << ", "
                                                                        << fine.coefficients[0][2] << ")");

  // Spot: the error falls with the degree; an uncertified map is refused.
  Mesh spot;
  SMSP::IO::read_triangle_mesh("data/spot.off", spot);
  auto spm = spot.add_property_map<Mesh::Vertex_index, Point_3>("v:sphere").first;
  SMSP::parameterize(spot, spm);
  SMSP::Spherical_harmonic_expansion expansion;
  SMSP_CHECK(SMSP::spherical_harmonic_expansion(spot, spm, 16, expansion) == SMSP::OK, "spot: expanded");
  const std::vector<SMSP::Reconstruction_error> e = SMSP::reconstruction_errors(spot, spm, spot.points(), expansion);
  SMSP_CHECK(e.size() == 17 && e[16].rms < e[4].rms && e[4].rms < e[1].rms && e[1].rms < e[0].rms,
             "spot: RMS error " << e[0].rms << ", " << e[1].rms << ", " << e[4].rms << ", " << e[16].rms
                                << " at degrees 0, 1, 4, 16");
  const std::array<double, 3> p = expansion.evaluate(spm[*vertices(spot).begin()].x(), spm[*vertices(spot).begin()].y(),
                                                     spm[*vertices(spot).begin()].z(), 16);
  const double d = std::sqrt(CGAL::squared_distance(Point_3(p[0], p[1], p[2]), spot.point(*vertices(spot).begin())));
  SMSP_CHECK(d <= e[16].max, "spot: evaluate() agrees with the errors (" << d << " <= " << e[16].max << ")");
  SMSP_CHECK(SMSP::spherical_harmonic_expansion(spot, spot.points(), 4, expansion) == SMSP::ERROR_NOT_BIJECTIVE
               && expansion.degree == 16,
             "an uncertified map refused, the expansion untouched");
}

void test_sphere_uv()
{
  typedef Mesh::Property_map<Mesh::Halfedge_index, K::Point_2> Uv_map;
  Mesh spot;
  SMSP::IO::read_triangle_mesh("data/spot.off", spot);
  auto spm = spot.add_property_map<Mesh::Vertex_index, Point_3>("v:sphere").first;
  SMSP::parameterize(spot, spm);
  Uv_map uv = spot.add_property_map<Mesh::Halfedge_index, K::Point_2>("h:uv", K::Point_2(-1, -1)).first;
  for(SMSP::Uv_layout layout : {SMSP::Uv_layout::CUBE, SMSP::Uv_layout::EQUIRECTANGULAR})
  {
    const bool cube = layout == SMSP::Uv_layout::CUBE;
    const SMSP::Uv_report r = SMSP::sphere_uv(spot, spm, layout, uv);
    // No wrap: the corners of a face within one tile (cube) or less than half a turn apart.
    std::size_t wrapped = 0, outside = 0;
    for(auto f : faces(spot))
    {
      double low[2] = {HUGE_VAL, HUGE_VAL}, high[2] = {-HUGE_VAL, -HUGE_VAL};
      for(auto h : halfedges_around_face(halfedge(f, spot), spot))
      {
        const double c[2] = {uv[h].x(), uv[h].y()};
        for(int k = 0; k < 2; ++k) low[k] = (std::min)(low[k], c[k]), high[k] = (std::max)(high[k], c[k]);
      }
      wrapped += cube ? std::floor(3 * low[0]) != std::floor(3 * high[0])
                          || std::floor(2 * low[1]) != std::floor(2 * high[1])
                      : high[0] - low[0] >= 0.5;
      outside += low[0] < 0 || high[0] > (cube ? 1 : 2) || low[1] < 0 || high[1] > 1;
    }
    SMSP_CHECK(r.is_valid() && r.inverted_faces == 0 && wrapped == 0 && outside == 0
                 && r.texture_vertices > num_vertices(spot),
               "spot, " << r.message << "; " << wrapped << " wrapped around, " << outside << " outside the square");
  }
  // Bad input: nothing written.
  Uv_map untouched = spot.add_property_map<Mesh::Halfedge_index, K::Point_2>("h:untouched", K::Point_2(-1, -1)).first;
  SMSP::Uv_report r = SMSP::sphere_uv(spot, spot.points(), SMSP::Uv_layout::CUBE, untouched);
  const Mesh::Vertex_index v0 = *vertices(spot).begin(), v1 = target(halfedge(v0, spot), spot);
  SMSP_CHECK(r.status == SMSP::ERROR_NOT_BIJECTIVE && untouched[*halfedges(spot).begin()] == K::Point_2(-1, -1),
             "an uncertified map refused, nothing written: " << r.message);
  r = SMSP::sphere_uv(spot, spm, SMSP::Uv_layout::EQUIRECTANGULAR, untouched, SMSP::north_pole(v0, SMSP::south_pole(v1)));
  SMSP_CHECK(r.status == SMSP::ERROR_INVALID_PARAMETER && untouched[*halfedges(spot).begin()] == K::Point_2(-1, -1),
             "poles that share a face refused: " << r.message);

  // The icosphere with antipodal poles: v is 1/2 + latitude / pi exactly.
  const Mesh sphere = icosphere(3);
  auto d = [&sphere](Mesh::Vertex_index v) { return sphere.point(v) - CGAL::ORIGIN; };
  Mesh::Vertex_index north = *vertices(sphere).begin(), south = north;
  for(auto v : vertices(sphere))
    if(d(v) * d(north) < d(south) * d(north)) south = v;
  Mesh with_uv = sphere;
  Uv_map suv = with_uv.add_property_map<Mesh::Halfedge_index, K::Point_2>("h:uv").first;
  r = SMSP::sphere_uv(with_uv, with_uv.points(), SMSP::Uv_layout::EQUIRECTANGULAR, suv,
                      SMSP::north_pole(north, SMSP::south_pole(south)));
  double worst = 0;
  const double pi = 3.14159265358979323846;
  for(auto h : halfedges(with_uv))
    if(!is_border(h, with_uv))
      worst = (std::max)(worst, std::abs(std::sin(pi * (suv[h].y() - 0.5)) - d(target(h, with_uv)) * d(north)));
  SMSP_CHECK(r.is_valid() && worst < 1e-12, "icosphere, antipodal poles: " << r.message << "; latitudes off by " << worst);
}

void test_correspondence()
{
  Mesh spot;
  SMSP::IO::read_triangle_mesh("data/spot.off", spot);
  auto spm = spot.add_property_map<Mesh::Vertex_index, Point_3>("v:sphere").first;
  SMSP::parameterize(spot, spm);
  // B: the same mesh, its map turned by a known rotation.
  const Eigen::Matrix3d R0 = Eigen::AngleAxisd(2.0, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  auto turned = spot.add_property_map<Mesh::Vertex_index, Point_3>("v:turned").first;
  for(auto v : vertices(spot))
  {
    const Eigen::Vector3d d = R0 * Eigen::Vector3d(spm[v].x(), spm[v].y(), spm[v].z());
    turned[v] = Point_3(d.x(), d.y(), d.z());
  }
  auto angle_to_R0 = [&R0](const SMSP::Sphere_rotation& r) {
    Eigen::Matrix3d R;
    for(int i = 0; i < 3; ++i)
      for(int j = 0; j < 3; ++j) R(i, j) = r.matrix[i][j];
    return Eigen::AngleAxisd(R * R0.transpose()).angle();
  };
  const std::vector<std::pair<std::size_t, std::size_t>> landmarks = {{10, 10}, {500, 500}, {2000, 2000}, {2900, 2900}};
  const SMSP::Sphere_rotation by_landmarks = SMSP::rotation_from_landmarks(spot, spm, spot, turned, landmarks);
  SMSP_CHECK(by_landmarks.is_valid() && angle_to_R0(by_landmarks) < 1e-12 && by_landmarks.residual < 1e-12,
             "landmarks: the known rotation recovered to " << angle_to_R0(by_landmarks) << " rad; " << by_landmarks.message);
  const SMSP::Sphere_rotation searched = SMSP::best_sphere_rotation(spot, spm, spot, turned);
  SMSP_CHECK(searched.is_valid() && angle_to_R0(searched) < 0.2 * 3.14159265358979323846 / 180,
             "search: the known rotation found to " << angle_to_R0(searched) * 180 / 3.14159265358979323846
                                                     << " degrees; " << searched.message);

  // Transfer from the mesh to itself, through the turned map: the identity.
  auto position = spot.add_property_map<Mesh::Vertex_index, Eigen::Vector3d>("v:position").first;
  auto transferred = spot.add_property_map<Mesh::Vertex_index, Eigen::Vector3d>("v:transferred").first;
  for(auto v : vertices(spot)) position[v] = Eigen::Vector3d(spot.point(v).x(), spot.point(v).y(), spot.point(v).z());
  double moved = 0;
  const SMSP::Error_code t = SMSP::transfer_attribute(spot, spm, position, spot, turned, by_landmarks, transferred);
  for(auto v : vertices(spot)) moved = (std::max)(moved, (transferred[v] - position[v]).norm());
  SMSP_CHECK(t == SMSP::OK && moved < 1e-9, "transfer to itself: values moved by " << moved);

  // Bad input.
  const std::vector<std::pair<std::size_t, std::size_t>> out_of_range = {{1, 1}, {2, 2}, {3, 2930}},
                                                         repeated = {{1, 1}, {2, 2}, {1, 3}}, too_few = {{1, 1}, {2, 2}};
  const SMSP::Sphere_rotation r1 = SMSP::rotation_from_landmarks(spot, spm, spot, turned, out_of_range),
                              r2 = SMSP::rotation_from_landmarks(spot, spm, spot, turned, repeated),
                              r3 = SMSP::rotation_from_landmarks(spot, spm, spot, turned, too_few),
                              r4 = SMSP::rotation_from_landmarks(spot, spot.points(), spot, turned, landmarks);
  SMSP_CHECK(r1.status == SMSP::ERROR_INVALID_PARAMETER && r2.status == SMSP::ERROR_INVALID_PARAMETER
               && r3.status == SMSP::ERROR_INVALID_PARAMETER && r4.status == SMSP::ERROR_NOT_BIJECTIVE,
             "landmarks refused: " << r1.message << " / " << r2.message << " / " << r3.message << " / " << r4.message);
  auto untouched = spot.add_property_map<Mesh::Vertex_index, Eigen::Vector3d>("v:untouched", Eigen::Vector3d(7, 7, 7)).first;
  SMSP_CHECK(SMSP::transfer_attribute(spot, spot.points(), position, spot, turned, by_landmarks, untouched) == SMSP::ERROR_NOT_BIJECTIVE
               && SMSP::transfer_attribute(spot, spm, position, spot, turned, r1, untouched) == SMSP::ERROR_INVALID_PARAMETER
               && untouched[*vertices(spot).begin()] == Eigen::Vector3d(7, 7, 7),
             "transfer through an uncertified map or an invalid rotation refused, nothing written");
}

} // namespace

int main()
{
  test_point_location();
  test_remeshing();
  test_spherical_harmonics();
  test_sphere_uv();
  test_correspondence();
  return smsp_finish();
}
