// The input and the certificate, each on bundled files, on files mutated from a bundled mesh and
// on meshes built in memory:
// - validation: every error code of the input path (and ../shared/meshes/bad when present);
// - weights: values computed by hand on a small mesh, and the policy for non-positive ones;
// - certificate: yes on valid embeddings and no on each kind of invalid one.
#include "test_support.h"

#include <CGAL/surface_mesh_spherical_parameterization.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>

#include <cmath>
#include <map>
#include <sstream>
#include <vector>

namespace SMSP = CGAL::Surface_mesh_spherical_parameterization;

static SMSP::Validation_report read(const std::string& file)
{
  Mesh m;
  return SMSP::IO::read_triangle_mesh(file, m);
}

static void expect_file(const std::string& file, SMSP::Error_code code, const std::string& detail = "")
{
  const SMSP::Validation_report r = read(file);
  std::cout << file << ": " << r.message << std::endl;
  SMSP_CHECK(r.status == code, file << " gives code " << r.status << ", expected " << code);
  SMSP_CHECK(detail.empty() || r.message.find(detail) != std::string::npos, file << " message lacks '" << detail << "'");
}

// Writes `text` to a scratch file and returns its name.
static std::string scratch(const std::string& name, const std::string& text)
{
  std::ofstream(name) << text;
  return name;
}

static void check_validation()
{
  std::ifstream in("data/dragknob.off");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string knob = buffer.str();
  std::vector<std::string> lines;
  {
    std::istringstream ls(knob);
    for(std::string l; std::getline(ls, l);) lines.push_back(l);
  }
  auto join = [](const std::vector<std::string>& v, std::size_t from, std::size_t to) {
    std::string s;
    for(std::size_t i = from; i < to && i < v.size(); ++i) s += v[i] + "\n";
    return s;
  };
  const std::size_t nv = 161, nf = 318;  // dragknob.off: header on lines 0-1, then vertices, faces

  expect_file("data/dragknob.off", SMSP::OK);
  expect_file("data/does_not_exist.off", SMSP::ERROR_CANNOT_READ_FILE);
  expect_file("data/bad_empty.off", SMSP::ERROR_EMPTY_FILE);
  expect_file("data/bad_header_only.off", SMSP::ERROR_EMPTY_MESH);
  expect_file("data/bad_index_out_of_range_tet.off", SMSP::ERROR_INDEX_OUT_OF_RANGE, "vertex 4");
  expect_file("data/bad_boundary_mushroom.off", SMSP::ERROR_BOUNDARY, "64 of");
  expect_file("data/bad_genus3_elephant.off", SMSP::ERROR_GENUS, "genus 3");
  expect_file("data/bad_nonmanifold_edge_cubes.off", SMSP::ERROR_NON_MANIFOLD_EDGE, "4 faces");
  expect_file("data/bad_nonmanifold_vertex_two_tets.off", SMSP::ERROR_NON_MANIFOLD_VERTEX, "2 fans");
  expect_file("data/bad_inconsistent_orientation_tet.off", SMSP::ERROR_INCONSISTENT_ORIENTATION);
  expect_file("data/bad_quads_only_cube.off", SMSP::ERROR_NOT_TRIANGLE_MESH, "6 of 6");

  // Mutations of dragknob.off.
  {
    std::vector<std::string> v = lines;
    v[2] = "nan 0 0";
    expect_file(scratch("nan.off", join(v, 0, v.size())), SMSP::ERROR_NON_FINITE_COORDINATE, "vertex 0");
    v[2] = "0 inf 0";
    expect_file(scratch("inf.off", join(v, 0, v.size())), SMSP::ERROR_NON_FINITE_COORDINATE, "vertex 0");
    expect_file(scratch("truncated.off", join(lines, 0, 2 + nv + nf / 2)), SMSP::ERROR_MALFORMED_FILE, "truncated");
    expect_file(scratch("garbage.off", "OFF\n3 1 0\n0 0 zero\n1 0 0\n0 1 0\n3 0 1 2\n"), SMSP::ERROR_MALFORMED_FILE,
                "not a number");
    expect_file(scratch("short.off", "OFF\n3 1 0\n0 0 zero\n"), SMSP::ERROR_FILE_TOO_SHORT,
                "the OFF header promises 3 vertices and 1 faces, which take at least 34 bytes; the file has 19 bytes");
    // Not a keyword, for the header check and the scan alike (the scan once read it as one).
    expect_file(scratch("at_off.off", "@OFF\n3 1e90 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"), SMSP::ERROR_MALFORMED_FILE,
                "no valid OFF header");
    expect_file(scratch("unknown.xyz", "1 2 3\n"), SMSP::ERROR_MALFORMED_FILE, "unsupported");

    std::vector<std::string> flipped = lines;
    std::istringstream face(flipped[2 + nv]);
    int k, a, b, c;
    face >> k >> a >> b >> c;
    flipped[2 + nv] = "3 " + std::to_string(a) + " " + std::to_string(c) + " " + std::to_string(b);
    expect_file(scratch("flipped.off", join(flipped, 0, flipped.size())), SMSP::ERROR_INCONSISTENT_ORIENTATION, "3 edge(s)");

    std::vector<std::string> repeated = lines;
    repeated[2 + nv] = "3 " + std::to_string(a) + " " + std::to_string(a) + " " + std::to_string(c);
    expect_file(scratch("repeated.off", join(repeated, 0, repeated.size())), SMSP::ERROR_REPEATED_VERTEX_IN_FACE);

    // Two copies: second one shifted, indices offset.
    std::string two = "OFF\n" + std::to_string(2 * nv) + " " + std::to_string(2 * nf) + " 0\n";
    two += join(lines, 2, 2 + nv);
    for(std::size_t i = 2; i < 2 + nv; ++i)
    {
      std::istringstream p(lines[i]);
      double x, y, z;
      p >> x >> y >> z;
      std::ostringstream q;
      q.precision(17);
      q << x + 10 << " " << y << " " << z;
      two += q.str() + "\n";
    }
    two += join(lines, 2 + nv, 2 + nv + nf);
    for(std::size_t i = 2 + nv; i < 2 + nv + nf; ++i)
    {
      std::istringstream f(lines[i]);
      f >> k >> a >> b >> c;
      two += "3 " + std::to_string(a + nv) + " " + std::to_string(b + nv) + " " + std::to_string(c + nv) + "\n";
    }
    expect_file(scratch("two.off", two), SMSP::ERROR_MULTIPLE_COMPONENTS, "2 components");

    // An unwelded soup: every face has its own three vertices.
    std::string soup = "OFF\n" + std::to_string(3 * nf) + " " + std::to_string(nf) + " 0\n", soup_faces;
    for(std::size_t i = 2 + nv; i < 2 + nv + nf; ++i)
    {
      std::istringstream f(lines[i]);
      f >> k >> a >> b >> c;
      soup += lines[2 + a] + "\n" + lines[2 + b] + "\n" + lines[2 + c] + "\n";
      const std::size_t base = 3 * (i - 2 - nv);
      soup_faces += "3 " + std::to_string(base) + " " + std::to_string(base + 1) + " " + std::to_string(base + 2) + "\n";
    }
    expect_file(scratch("soup.off", soup + soup_faces), SMSP::ERROR_BOUNDARY, "unwelded triangle soup");

    // An extra vertex that no face uses.
    std::vector<std::string> extra = lines;
    extra[1] = std::to_string(nv + 1) + " " + std::to_string(nf) + " 0";
    extra.insert(extra.begin() + 2 + nv, "5 5 5");
    expect_file(scratch("isolated.off", join(extra, 0, extra.size())), SMSP::ERROR_ISOLATED_VERTEX, "vertex 161");
  }

  // OBJ diagnosis.
  expect_file(scratch("nan.obj", "v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n"), SMSP::ERROR_NON_FINITE_COORDINATE, "vertex 2");
  expect_file(scratch("range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n"), SMSP::ERROR_INDEX_OUT_OF_RANGE);

  // Zero-area face: split a face of a tetrahedron 1-to-3 with the new vertex on an edge midpoint.
  expect_file(scratch("zero_area.off",
                      "OFF\n5 6 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n0.5 0 0\n"
                      "3 0 2 1\n3 0 3 2\n3 1 2 3\n3 0 4 3\n3 4 1 3\n3 0 1 4\n"),
              SMSP::ERROR_DEGENERATE_FACE, "collinear");

  // validate_triangle_mesh() on meshes built in memory.
  {
    Mesh ico;
    CGAL::make_icosahedron(ico, Point_3(0, 0, 0), 1.);
    SMSP_CHECK(SMSP::validate_triangle_mesh(ico).is_valid(), "icosahedron is valid");
    SMSP_CHECK(SMSP::validate_triangle_mesh(ico).genus == 0, "icosahedron has genus 0");
    Mesh grid;
    CGAL::make_grid(3, 3, grid, true);
    SMSP_CHECK(SMSP::validate_triangle_mesh(grid).status == SMSP::ERROR_BOUNDARY, "grid has boundary");
    Mesh cube;
    CGAL::make_hexahedron(Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(1, 1, 0), Point_3(0, 1, 0), Point_3(0, 1, 1),
                          Point_3(0, 0, 1), Point_3(1, 0, 1), Point_3(1, 1, 1), cube);
    SMSP_CHECK(SMSP::validate_triangle_mesh(cube).status == SMSP::ERROR_NOT_TRIANGLE_MESH, "cube has quads");
    CGAL::Polygon_mesh_processing::triangulate_faces(cube);
    SMSP_CHECK(SMSP::validate_triangle_mesh(cube).is_valid(), "triangulated cube is valid");
    Mesh empty;
    SMSP_CHECK(SMSP::validate_triangle_mesh(empty).status == SMSP::ERROR_EMPTY_MESH, "empty mesh");
    Mesh bad = ico;
    bad.point(*vertices(bad).begin()) = Point_3(std::numeric_limits<double>::quiet_NaN(), 0, 0);
    SMSP_CHECK(SMSP::validate_triangle_mesh(bad).status == SMSP::ERROR_NON_FINITE_COORDINATE, "NaN in memory");
    Mesh two = ico;
    CGAL::make_icosahedron(two, Point_3(5, 0, 0), 1.);
    SMSP_CHECK(SMSP::validate_triangle_mesh(two).status == SMSP::ERROR_MULTIPLE_COMPONENTS, "two icosahedra");
    // parameterize() refuses invalid input without touching the output map.
    auto spm = grid.add_property_map<Mesh::Vertex_index, Point_3>("v:s", Point_3(7, 7, 7)).first;
    const SMSP::Parameterization_result r = SMSP::parameterize(grid, spm);
    SMSP_CHECK(r.status == SMSP::ERROR_BOUNDARY && spm[*vertices(grid).begin()] == Point_3(7, 7, 7),
               "parameterize refuses a grid and leaves the map alone");
  }

  // Every message is defined, and the table has one per code.
  for(int c = 0; c < SMSP::NUMBER_OF_ERROR_CODES; ++c)
    SMSP_CHECK(std::string(SMSP::get_error_message(c)).size() > 5, "message of code " << c);
  SMSP_CHECK(std::string(SMSP::get_error_message(SMSP::NUMBER_OF_ERROR_CODES)) == "unknown error code", "sentinel");

  // The version string and number agree.
  {
    int major = -1, minor = -1, patch = -1;
    char dot1 = 0, dot2 = 0;
    std::istringstream(CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_VERSION) >> major >> dot1 >> minor >> dot2 >> patch;
    SMSP_CHECK(dot1 == '.' && dot2 == '.' && CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_VERSION_NR == 10000 * major + 100 * minor + patch,
               "version " << CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_VERSION);
  }

  // The shared broken inputs: each its own precise error.
  const std::string shared = shared_meshes();
  if(shared.empty())
    std::cout << "SKIPPED: ../shared/meshes not found; shared bad inputs not tested" << std::endl;
  else
  {
    const std::map<std::string, std::pair<SMSP::Error_code, std::string>> expected = {
      {"bad_boundary_mushroom.off", {SMSP::ERROR_BOUNDARY, "64 of"}},
      {"bad_empty.off", {SMSP::ERROR_EMPTY_FILE, ""}},
      {"bad_genus1_bob.off", {SMSP::ERROR_GENUS, "genus 1"}},
      {"bad_genus3_elephant.off", {SMSP::ERROR_GENUS, "genus 3"}},
      {"bad_header_only.off", {SMSP::ERROR_EMPTY_MESH, ""}},
      {"bad_holes_stanford_bunny.obj", {SMSP::ERROR_BOUNDARY, "223 of"}},
      {"bad_inconsistent_orientation_tet.off", {SMSP::ERROR_INCONSISTENT_ORIENTATION, ""}},
      {"bad_index_out_of_range_tet.off", {SMSP::ERROR_INDEX_OUT_OF_RANGE, "vertex 4"}},
      {"bad_inf_knight.off", {SMSP::ERROR_NON_FINITE_COORDINATE, "vertex 0"}},
      {"bad_nan_knight.off", {SMSP::ERROR_NON_FINITE_COORDINATE, "vertex 0"}},
      {"bad_nonmanifold_edge_cubes.off", {SMSP::ERROR_NON_MANIFOLD_EDGE, "4 faces"}},
      {"bad_nonmanifold_vertex_cow.obj", {SMSP::ERROR_NON_MANIFOLD_VERTEX, "1 non-manifold"}},
      {"bad_nonmanifold_vertex_two_tets.off", {SMSP::ERROR_NON_MANIFOLD_VERTEX, "2 fans"}},
      {"bad_one_face_flipped_knight.off", {SMSP::ERROR_INCONSISTENT_ORIENTATION, "3 edge(s)"}},
      {"bad_quads_only_cube.off", {SMSP::ERROR_NOT_TRIANGLE_MESH, "6 of 6"}},
      {"bad_quads_only_spot.obj", {SMSP::ERROR_NOT_TRIANGLE_MESH, "2928 of 2928"}},
      {"bad_triangle_soup_knight.off", {SMSP::ERROR_BOUNDARY, "unwelded triangle soup"}},
      {"bad_truncated_knight.off", {SMSP::ERROR_MALFORMED_FILE, "truncated"}},
      {"bad_two_components_knight.off", {SMSP::ERROR_MULTIPLE_COMPONENTS, "2 components"}},
      {"edgecase_zero_area_faces_knight.off", {SMSP::ERROR_DEGENERATE_FACE, "2 face(s)"}}};
    for(const auto& e : expected)
    {
      std::ifstream probe(shared + "/bad/" + e.first);
      if(!probe) { std::cout << "SKIPPED: " << e.first << " not in shared/meshes/bad" << std::endl; continue; }
      expect_file(shared + "/bad/" + e.first, e.second.first, e.second.second);
    }
    expect_file(shared + "/horse.off", SMSP::OK);  // inward-oriented faces are valid input
  }
}

static bool near(double a, double b) { return std::abs(a - b) <= 1e-12 * (1 + std::abs(b)); }

static void check_weights()
{
  // The corner tetrahedron O=(0,0,0), A=(1,0,0), B=(0,1,0), C=(0,0,1), outward faces.
  Mesh m;
  const auto O = m.add_vertex(Point_3(0, 0, 0)), A = m.add_vertex(Point_3(1, 0, 0)),
             B = m.add_vertex(Point_3(0, 1, 0)), C = m.add_vertex(Point_3(0, 0, 1));
  m.add_face(O, B, A);
  m.add_face(O, A, C);
  m.add_face(O, C, B);
  m.add_face(A, B, C);
  SMSP_CHECK(SMSP::validate_triangle_mesh(m).is_valid(), "corner tetrahedron is valid");
  auto edge_of = [&](Mesh::Vertex_index u, Mesh::Vertex_index v) { return m.edge(m.halfedge(u, v)); };
  const auto OA = edge_of(O, A), AB = edge_of(A, B);
  auto wm = m.add_property_map<Mesh::Edge_index, double>("e:w", 0.).first;
  const double s3 = std::sqrt(3.);

  // Cotangent, by hand: OA is opposite 45 degrees at B and at C: (1 + 1)/2 = 1.
  // AB is opposite 90 degrees at O and 60 degrees at C: (0 + 1/sqrt 3)/2. Nothing is negative.
  SMSP::Weights_report r = SMSP::compute_edge_weights(m, m.points(), wm, SMSP::Weight_type::COTANGENT, 0.);
  SMSP_CHECK(near(wm[OA], 1.), "cotangent OA = " << wm[OA]);
  SMSP_CHECK(near(wm[AB], 0.5 / s3), "cotangent AB = " << wm[AB]);
  SMSP_CHECK(r.replaced == 0 && r.status == SMSP::OK, "no cotangent weight replaced");

  // Inverse length: |OA| = 1, |AB| = sqrt 2.
  SMSP::compute_edge_weights(m, m.points(), wm, SMSP::Weight_type::INVERSE_LENGTH);
  SMSP_CHECK(near(wm[OA], 1.) && near(wm[AB], 1. / std::sqrt(2.)), "inverse length " << wm[OA] << " " << wm[AB]);

  // Authalic: chi_OA uses the angles at A (45, 45): 2 / 1; chi_AO the angles at O (90, 90): 0;
  // symmetrized 1. AB: the angles at B are 45 and 60 degrees, so chi_AB = (1 + 1/sqrt 3) / 2
  // (|AB|^2 = 2), and chi_BA is the same by symmetry.
  SMSP::compute_edge_weights(m, m.points(), wm, SMSP::Weight_type::AUTHALIC);
  SMSP_CHECK(near(wm[OA], 1.), "authalic OA = " << wm[OA]);
  SMSP_CHECK(near(wm[AB], (1 + 1 / s3) / 2), "authalic AB = " << wm[AB]);

  SMSP::compute_edge_weights(m, m.points(), wm, SMSP::Weight_type::TUTTE);
  SMSP_CHECK(wm[OA] == 1. && wm[AB] == 1., "tutte");

  // An obtuse pair: the flat bipyramid over a long thin triangle gives a negative cotangent
  // weight, replaced by the floor (1e-2 times the mean positive weight).
  Mesh flat;
  const auto p = flat.add_vertex(Point_3(-1, 0, 0)), q = flat.add_vertex(Point_3(1, 0, 0)),
             t = flat.add_vertex(Point_3(0, 0.1, 0)), n = flat.add_vertex(Point_3(0, 0, 0.1)),
             s = flat.add_vertex(Point_3(0, 0, -0.1));
  flat.add_face(p, q, n);
  flat.add_face(q, t, n);
  flat.add_face(t, p, n);
  flat.add_face(q, p, s);
  flat.add_face(t, q, s);
  flat.add_face(p, t, s);
  auto fw = flat.add_property_map<Mesh::Edge_index, double>("e:w", 0.).first;
  SMSP::Weights_report raw = SMSP::compute_edge_weights(flat, flat.points(), fw, SMSP::Cotangent_weights(), -1e300);
  const double pq = fw[flat.edge(flat.halfedge(p, q))];
  SMSP_CHECK(pq < 0 && raw.replaced == 0, "edge pq has a negative cotangent weight " << pq);
  r = SMSP::compute_edge_weights(flat, flat.points(), fw, SMSP::Weight_type::COTANGENT);
  SMSP_CHECK(r.replaced >= 1 && r.floor > 0 && fw[flat.edge(flat.halfedge(p, q))] == r.floor,
             "negative weight replaced by the floor: " << r.replaced << " edges, floor " << r.floor);
  SMSP_CHECK(r.min_weight > 0, "all weights positive after the policy");

  // User weights must be finite and positive.
  fw[flat.edge(flat.halfedge(p, q))] = -1;
  SMSP_CHECK(SMSP::check_edge_weights(flat, fw).status == SMSP::ERROR_INVALID_WEIGHTS, "negative user weight");
  fw[flat.edge(flat.halfedge(p, q))] = std::numeric_limits<double>::quiet_NaN();
  SMSP_CHECK(SMSP::check_edge_weights(flat, fw).status == SMSP::ERROR_INVALID_WEIGHTS, "NaN user weight");
  auto spm = flat.add_property_map<Mesh::Vertex_index, Point_3>("v:s").first;
  SMSP_CHECK(SMSP::parameterize(flat, spm, SMSP::user_edge_weights(fw)).status == SMSP::ERROR_INVALID_WEIGHTS,
             "parameterize refuses invalid user weights");
  for(auto e : edges(flat)) fw[e] = 2.;
  const SMSP::Parameterization_result ok = SMSP::parameterize(flat, spm, SMSP::user_edge_weights(fw));
  SMSP_CHECK(ok.is_valid(), "user weights: " << ok.message);
}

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

static void check_certificate()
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
}

int main()
{
  check_validation();
  check_weights();
  check_certificate();
  return smsp_finish();
}
