// The paper's two baselines give the documented embeddings: stereographic (cut face on a circle of
// latitude >= 37 degrees around a pole), two hemispheres (cut on the equator, one side per
// hemisphere, automatic or user-given cut; bad cuts rejected with an error code), and
// parameterize() runs them as whole methods, certified; parameterize() and the optimizers on
// other graphs (Polyhedron_3) and kernels (exact constructions, Simple_cartesian<double>).
#include "test_support.h"

#include <CGAL/surface_mesh_spherical_parameterization.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/generators.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <vector>

namespace SMSP = CGAL::Surface_mesh_spherical_parameterization;
typedef Mesh::Vertex_index V;
typedef Mesh::Property_map<V, Point_3> Sphere_map;

static Sphere_map sphere_map(Mesh& m) { return m.add_property_map<V, Point_3>("v:smsp_sphere", Point_3(0, 0, 0)).first; }

// dragknob with the points of `Kernel`: the nullspace map and both optimizers' maps certified.
template <typename Kernel>
static void check_kernel(const char* name)
{
  typedef CGAL::Surface_mesh<typename Kernel::Point_3> Kernel_mesh;
  Kernel_mesh m;
  SMSP_CHECK(SMSP::IO::read_triangle_mesh("data/dragknob.off", m).is_valid(), name << ": dragknob read");
  auto spm = m.template add_property_map<typename Kernel_mesh::Vertex_index, typename Kernel::Point_3>("v:s").first;
  const SMSP::Parameterization_result runs[3] = {
    SMSP::parameterize(m, spm),
    SMSP::parameterize(m, spm, SMSP::distortion_optimizer(SMSP::Area_preserving_optimizer<>())),
    SMSP::parameterize(m, spm, SMSP::distortion_optimizer(SMSP::Conformal_optimizer<>()))};
  for(int k = 0; k < 3; ++k)
    SMSP_CHECK(runs[k].is_valid() && runs[k].certificate.is_bijective
                 && (k == 0 ? runs[k].solved : runs[k].returned_map == SMSP::Returned_map::OPTIMIZER_BUILD),
               name << (k == 0 ? ", nullspace: " : k == 1 ? ", area: " : ", conformal: ") << runs[k].message);
}

static Mesh::Property_map<Mesh::Edge_index, double> unit_weights(Mesh& m)
{
  return m.add_property_map<Mesh::Edge_index, double>("e:w", 1.).first;
}

static double norm(const Point_3& p) { return std::sqrt(CGAL::to_double(p.x() * p.x() + p.y() * p.y() + p.z() * p.z())); }

// Checks the documented two-hemispheres embedding: loop on the equator (z == 0, unit norm), each
// side strictly in one hemisphere, and the loop really is the given set / a chordless cycle.
static void check_hemispheres(Mesh& m, Sphere_map spm, const std::vector<std::size_t>& loop, const std::string& what)
{
  std::set<std::size_t> on_loop(loop.begin(), loop.end());
  SMSP_CHECK(on_loop.size() == loop.size() && loop.size() >= 3, what << ": loop of " << loop.size());
  bool equator = true;
  for(std::size_t i : loop)
    equator = equator && spm[V(i)].z() == 0 && std::abs(norm(spm[V(i)]) - 1) < 1e-15;
  SMSP_CHECK(equator, what << ": every loop vertex exactly on the equator");
  bool consecutive = true, chordless = true;
  for(std::size_t k = 0; k < loop.size(); ++k)
    consecutive = consecutive && m.halfedge(V(loop[k]), V(loop[(k + 1) % loop.size()])) != Mesh::null_halfedge();
  for(auto e : edges(m))
  {
    const std::size_t a = source(e, m).idx(), b = target(e, m).idx();
    if(!on_loop.count(a) || !on_loop.count(b)) continue;
    const std::size_t ia = std::find(loop.begin(), loop.end(), a) - loop.begin(),
                      ib = std::find(loop.begin(), loop.end(), b) - loop.begin();
    const std::size_t gap = (ia + loop.size() - ib) % loop.size();
    chordless = chordless && (gap == 1 || gap == loop.size() - 1);
  }
  SMSP_CHECK(consecutive && chordless, what << ": loop is a cycle of edges without chord");
  // Each edge off the loop joins two vertices of the same hemisphere (or one on the loop).
  bool separated = true;
  std::size_t north = 0, south = 0;
  for(V v : vertices(m))
    if(!on_loop.count(v.idx())) (spm[v].z() > 0 ? north : south) += 1;
  for(auto e : edges(m))
  {
    const double za = spm[source(e, m)].z(), zb = spm[target(e, m)].z();
    separated = separated && za * zb >= 0;
  }
  SMSP_CHECK(separated && north > 0 && south > 0, what << ": sides in opposite hemispheres (" << north << " north, "
                                                       << south << " south)");
}

// An irregular tetrahedron: face (0, 1, 2) is strictly the largest.
static Mesh tetrahedron()
{
  Mesh m;
  CGAL::make_tetrahedron(Point_3(0, 0, 0), Point_3(3, 0, 0), Point_3(0, 3, 0), Point_3(0.5, 0.5, 1), m);
  return m;
}

int main()
{
  // Stereographic on a tetrahedron: the cut face (largest area) has its corners at one latitude,
  // >= 36.8 degrees (z >= 0.6), 120 degrees apart around the pole; the map is bijective.
  {
    Mesh m = tetrahedron();
    Sphere_map spm = sphere_map(m);
    SMSP::Stereographic_initializer<> init;
    SMSP_CHECK(init.initialize(m, get(CGAL::vertex_index, m), m.points(), unit_weights(m), spm) == SMSP::OK, "stereographic");
    double best = -1;
    Mesh::Face_index cut;
    for(auto f : faces(m))
    {
      auto h = halfedge(f, m);
      const double a = std::sqrt(CGAL::to_double(CGAL::squared_area(m.point(source(h, m)), m.point(target(h, m)),
                                                                    m.point(target(next(h, m), m)))));
      if(a > best) { best = a; cut = f; }
    }
    std::vector<Point_3> c;
    for(V v : vertices_around_face(halfedge(cut, m), m)) c.push_back(spm[v]);
    const double z = CGAL::to_double(c[0].z());
    SMSP_CHECK(std::abs(z) >= 0.6 && std::abs(c[1].z() - z) < 1e-12 && std::abs(c[2].z() - z) < 1e-12,
               "cut face at one latitude, |z| = " << z);
    const double d01 = std::sqrt(CGAL::to_double(CGAL::squared_distance(c[0], c[1])));
    const double d12 = std::sqrt(CGAL::to_double(CGAL::squared_distance(c[1], c[2])));
    SMSP_CHECK(std::abs(d01 - d12) < 1e-12, "cut face corners 120 degrees apart");
    SMSP_CHECK(SMSP::certify_spherical_embedding(m, spm).is_bijective, "stereographic tetrahedron bijective");

    // Two hemispheres: every cycle of a tetrahedron is a face or has a chord.
    SMSP::Two_hemispheres_initializer<> two;
    const SMSP::Error_code e = two.initialize(m, get(CGAL::vertex_index, m), m.points(), unit_weights(m), spm);
    SMSP_CHECK(e == SMSP::ERROR_INVALID_PARAMETER && two.message().find("no valid automatic cut") != std::string::npos,
               "tetrahedron has no valid cut: " << two.message());
    const SMSP::Parameterization_result r = SMSP::parameterize(m, spm, SMSP::method(SMSP::Method::TWO_HEMISPHERES));
    SMSP_CHECK(r.status == SMSP::ERROR_INVALID_PARAMETER && r.message.find("two-hemispheres") != std::string::npos,
               "parameterize reports it: " << r.message);

    // Used on its own, on a mesh with a boundary: an error, not a crash.
    CGAL::Euler::remove_face(halfedge(*faces(m).begin(), m), m);
    const SMSP::Error_code open = two.initialize(m, get(CGAL::vertex_index, m), m.points(), unit_weights(m), spm);
    SMSP_CHECK(open == SMSP::ERROR_INVALID_PARAMETER && two.message().find("not a closed") != std::string::npos,
               "open mesh rejected: " << two.message());
  }

  // Automatic two-hemisphere cut on the bundled meshes: the documented embedding, halves of
  // comparable size, and a certified map through parameterize().
  for(const char* name : {"dragknob", "spot"})
  {
    Mesh m;
    SMSP_CHECK(SMSP::IO::read_triangle_mesh(std::string("data/") + name + ".off", m).is_valid(), "read " << name);
    Sphere_map spm = sphere_map(m);
    SMSP::Two_hemispheres_initializer<> two;
    SMSP_CHECK(two.initialize(m, get(CGAL::vertex_index, m), m.points(), unit_weights(m), spm) == SMSP::OK,
               name << ": automatic cut " << two.message());
    check_hemispheres(m, spm, two.cut_loop(), std::string(name) + " automatic");
    std::size_t north = 0;
    for(V v : vertices(m)) north += spm[v].z() > 0;
    SMSP_CHECK(4 * north > num_vertices(m) && 4 * north < 3 * num_vertices(m),
               name << ": halves of comparable size (" << north << " of " << num_vertices(m) << " north)");

    for(SMSP::Method method : {SMSP::Method::STEREOGRAPHIC, SMSP::Method::TWO_HEMISPHERES})
    {
      const SMSP::Parameterization_result r = SMSP::parameterize(m, spm, SMSP::method(method));
      SMSP_CHECK(r.is_valid() && r.certificate.is_bijective && r.solver.sweeps == 0 && r.solver.newton_iterations == 0
                 && r.timings.solve == 0 && r.solver.residual > 0,
                 name << " " << SMSP::method_name(method) << ": " << r.message);
      SMSP_CHECK(r.message.find(std::string(SMSP::method_name(method)) + " baseline") != std::string::npos,
                 "message names the method: " << r.message);
    }
  }

  // A user-given cut is honoured: the link of a vertex (any order) leaves that vertex alone on
  // its side; given through parameterize() as the initializer of the method.
  {
    Mesh m;
    SMSP::IO::read_triangle_mesh("data/spot.off", m);
    Sphere_map spm = sphere_map(m);
    const V centre(100);
    std::vector<std::size_t> link;
    for(V v : vertices_around_target(m.halfedge(centre), m)) link.push_back(v.idx());
    std::reverse(link.begin(), link.end());
    std::rotate(link.begin(), link.begin() + 2, link.end());
    const SMSP::Parameterization_result r = SMSP::parameterize(
      m, spm, SMSP::method(SMSP::Method::TWO_HEMISPHERES, SMSP::initializer(SMSP::Two_hemispheres_initializer<>(link))));
    SMSP_CHECK(r.status == SMSP::OK || r.status == SMSP::ERROR_NOT_BIJECTIVE, "user cut accepted: " << r.message);
    check_hemispheres(m, spm, link, "user cut (vertex link)");
    std::size_t alone = 0;
    for(V v : vertices(m)) alone += (spm[v].z() * spm[centre].z() > 0);
    SMSP_CHECK(alone == 1, "the centre vertex is alone in its hemisphere (" << alone << ")");
    SMSP_CHECK(r.certificate.is_bijective, "vertex-link cut certified: " << r.certificate.verdict());

    // Bad cuts: an error code and a reason, spm untouched.
    const Point_3 before = spm[V(0)];
    struct Bad { std::vector<std::size_t> cut; const char* reason; };
    std::vector<std::size_t> face;
    for(V v : vertices_around_face(m.halfedge(*faces(m).begin()), m)) face.push_back(v.idx());
    std::vector<std::size_t> with_chord = link;
    with_chord.push_back(centre.idx());
    std::vector<std::size_t> open_path(link.begin(), link.end() - 1);
    std::vector<std::size_t> repeated = link;
    repeated.push_back(link[0]);
    for(const Bad& bad : {Bad{{0, 1, 99999}, "out of range"}, Bad{face, "no vertex off the cut"},
                          Bad{with_chord, "neighbours on the cut"}, Bad{open_path, "neighbours on the cut"},
                          Bad{repeated, "given twice"}, Bad{{5, 6}, "neighbours on the cut"}})
    {
      SMSP::Two_hemispheres_initializer<> two(bad.cut);
      const SMSP::Error_code e = two.initialize(m, get(CGAL::vertex_index, m), m.points(), unit_weights(m), spm);
      SMSP_CHECK(e == SMSP::ERROR_INVALID_PARAMETER && two.message().find(bad.reason) != std::string::npos,
                 "bad cut rejected (" << bad.reason << "): " << two.message());
    }
    SMSP_CHECK(spm[V(0)] == before, "a rejected cut writes nothing");

    // An initializer that does not match the method is an invalid parameter.
    const SMSP::Parameterization_result wrong = SMSP::parameterize(
      m, spm, SMSP::method(SMSP::Method::STEREOGRAPHIC, SMSP::initializer(SMSP::Two_hemispheres_initializer<>())));
    SMSP_CHECK(wrong.status == SMSP::ERROR_INVALID_PARAMETER, "mismatched initializer: " << wrong.message);
  }

  // Both baselines through the BGL interface of Polyhedron_3, and on an inward-oriented mesh
  // (the construction follows the face orientation, not the geometry).
  {
    Mesh m;
    SMSP::IO::read_triangle_mesh("data/dragknob.off", m);
    CGAL::Polygon_mesh_processing::reverse_face_orientations(m);
    typedef CGAL::Polyhedron_3<K> Polyhedron;
    Polyhedron poly;
    CGAL::copy_face_graph(m, poly);
    for(SMSP::Method method : {SMSP::Method::STEREOGRAPHIC, SMSP::Method::TWO_HEMISPHERES})
    {
      std::map<Polyhedron::Vertex_handle, Point_3> sphere;
      const SMSP::Parameterization_result r =
        SMSP::parameterize(poly, boost::make_assoc_property_map(sphere), SMSP::method(method));
      SMSP_CHECK(r.is_valid(), "inward Polyhedron_3, " << SMSP::method_name(method) << ": " << r.message);
    }
  }

  check_kernel<CGAL::Exact_predicates_exact_constructions_kernel>("exact constructions");
  check_kernel<CGAL::Simple_cartesian<double> >("Simple_cartesian<double>");

  // The two-hemisphere map is a valid start of the nullspace solver.
  {
    Mesh m;
    SMSP::IO::read_triangle_mesh("data/dragknob.off", m);
    Sphere_map spm = sphere_map(m);
    const SMSP::Parameterization_result r =
      SMSP::parameterize(m, spm, SMSP::initializer(SMSP::Two_hemispheres_initializer<>()));
    SMSP_CHECK(r.is_valid() && r.solver.residual <= 1e-10, "nullspace from two hemispheres: " << r.message);
  }
  return smsp_finish();
}
