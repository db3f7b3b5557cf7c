// Every error code of the input path, on bundled files, on files mutated from a bundled
// mesh, on meshes built in memory, and on ../shared/meshes/bad when it is present.
#include "test_support.h"

#include <CGAL/surface_mesh_spherical_parameterization.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>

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

int main()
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
  return smsp_finish();
}
