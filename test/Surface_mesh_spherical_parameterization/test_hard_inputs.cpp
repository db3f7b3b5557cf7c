// Hard but valid inputs get a certified embedding; limits stop the solver with a defined result.
#include "test_support.h"

#include <CGAL/surface_mesh_spherical_parameterization.h>
#include <CGAL/boost/graph/generators.h>

#include <cmath>
#include <vector>

namespace SMSP = CGAL::Surface_mesh_spherical_parameterization;
typedef Mesh::Vertex_index V;

static SMSP::Parameterization_result certify(Mesh& m, const std::string& what,
                                             SMSP::Weight_type w = SMSP::Weight_type::TUTTE)
{
  auto spm = m.add_property_map<V, Point_3>("v:smsp_sphere").first;
  const SMSP::Parameterization_result r = SMSP::parameterize(m, spm, SMSP::weight_type(w));
  std::cout << what << " (" << SMSP::weight_type_name(w) << "): " << r.message << std::endl;
  SMSP_CHECK(r.is_valid() && r.certificate.is_bijective, what << " certified");
  return r;
}

static Mesh transformed(const Mesh& in, double scale, double shift)
{
  Mesh m = in;
  for(V v : vertices(m))
  {
    const Point_3 p = m.point(v);
    m.point(v) = Point_3(scale * p.x() + shift, scale * p.y() + shift, scale * p.z() + shift);
  }
  return m;
}

int main()
{
  // The smallest input.
  Mesh tet;
  CGAL::make_tetrahedron(Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(0, 1, 0), Point_3(0, 0, 1), tet);
  for(SMSP::Weight_type w : {SMSP::Weight_type::TUTTE, SMSP::Weight_type::COTANGENT, SMSP::Weight_type::INVERSE_LENGTH,
                             SMSP::Weight_type::AUTHALIC})
  {
    Mesh t = tet;
    certify(t, "tetrahedron", w);
  }

  // Vertices of valence 1200: a double cone over a 1200-gon.
  {
    Mesh cone;
    std::vector<V> ring;
    const int k = 1200;
    for(int j = 0; j < k; ++j)
    {
      const double a = 2 * 3.14159265358979323846 * j / k;
      ring.push_back(cone.add_vertex(Point_3(std::cos(a), std::sin(a), 0)));
    }
    const V n = cone.add_vertex(Point_3(0, 0, 1)), s = cone.add_vertex(Point_3(0, 0, -1));
    for(int j = 0; j < k; ++j)
    {
      cone.add_face(n, ring[j], ring[(j + 1) % k]);
      cone.add_face(s, ring[(j + 1) % k], ring[j]);
    }
    // Known limit of Relaxation_Newton_solver: relaxation along the 1200-cycle is slow (after
    // 20,000 sweeps Newton stalls at a residual of about 2e-3; after 5,000 the iterate is still
    // tangled). What must hold: bounded work, an honest status.
    auto spm = cone.add_property_map<V, Point_3>("v:smsp_sphere").first;
    const SMSP::Parameterization_result r =
      SMSP::parameterize(cone, spm, SMSP::nonlinear_solver(SMSP::Relaxation_Newton_solver<>(),
                                                          CGAL::parameters::number_of_iterations(5000)));
    std::cout << "double cone, valence 1200: " << r.message << std::endl;
    SMSP_CHECK(r.is_valid() || r.status == SMSP::ERROR_NOT_CONVERGED, "double cone: converged or says it did not");
    SMSP_CHECK(r.solver.sweeps <= 5020 && r.certificate.faces == 2400, "double cone: bounded, certificate computed");
    // Coarse to fine, the valence-1200 vertices are built up level by level: certified.
    std::vector<SMSP::Weight_type> cone_weights = {SMSP::Weight_type::TUTTE};
#ifdef SMSP_SANITIZED_BUILD
    // Under the sanitizers, this test took 649 s in CI with these two, 46 s without them; the
    // Release build of the same CI run checks them.
    std::cout << "double cone, multilevel, cotangent and authalic weights: not run in the sanitized build" << std::endl;
#else
    cone_weights.push_back(SMSP::Weight_type::COTANGENT);
    cone_weights.push_back(SMSP::Weight_type::AUTHALIC);
#endif
    for(SMSP::Weight_type w : cone_weights)
    {
      const SMSP::Parameterization_result m =
        SMSP::parameterize(cone, spm, SMSP::weight_type(w, SMSP::nonlinear_solver(SMSP::Multilevel_solver<>())));
      std::cout << "double cone, valence 1200, multilevel (" << SMSP::weight_type_name(w) << "): " << m.message << std::endl;
      SMSP_CHECK(m.is_valid(), "double cone: certified by the multilevel solver");
    }
  }

  // The multilevel solver on the smallest input (no collapse at all) and on dragknob.
  {
    Mesh t = tet;
    auto spm = t.add_property_map<V, Point_3>("v:smsp_sphere").first;
    const SMSP::Parameterization_result r =
      SMSP::parameterize(t, spm, SMSP::nonlinear_solver(SMSP::Multilevel_solver<>()));
    SMSP_CHECK(r.is_valid() && r.solver.levels.size() == 1, "tetrahedron, multilevel: " << r.message);
    Mesh k;
    SMSP::IO::read_triangle_mesh("data/dragknob.off", k);
    auto kpm = k.add_property_map<V, Point_3>("v:smsp_sphere").first;
    // With inverse-length weights, a face nearly flat after re-insertion turned over for every
    // Newton step length until the Newton steps froze its vertices (residual 0.13 before).
    for(SMSP::Weight_type w : {SMSP::Weight_type::TUTTE, SMSP::Weight_type::INVERSE_LENGTH,
                               SMSP::Weight_type::AUTHALIC, SMSP::Weight_type::COTANGENT})
    {
      const SMSP::Parameterization_result q =
        SMSP::parameterize(k, kpm, SMSP::weight_type(w, SMSP::nonlinear_solver(SMSP::Multilevel_solver<>())));
      SMSP_CHECK(q.is_valid() && q.solver.levels.back().vertices == 161,
                 "dragknob, multilevel (" << SMSP::weight_type_name(w) << "): " << q.message);
    }
  }

  Mesh knob;
  SMSP_CHECK(SMSP::IO::read_triangle_mesh("data/dragknob.off", knob).is_valid(), "read dragknob");
  for(SMSP::Weight_type w : {SMSP::Weight_type::TUTTE, SMSP::Weight_type::INVERSE_LENGTH})
  {
    Mesh tiny = transformed(knob, 1e-30, 0), huge = transformed(knob, 1e30, 0), far = transformed(knob, 1, 1e8);
    certify(tiny, "dragknob scaled by 1e-30", w);
    certify(huge, "dragknob scaled by 1e+30", w);
    certify(far, "dragknob translated by 1e8", w);
  }

  // Two distinct vertices at one position (not in a common face): valid input.
  {
    Mesh dup = knob;
    const V a(0);
    V far_vertex(0);
    double best = -1;
    for(V v : vertices(dup))
    {
      const double d = CGAL::squared_distance(dup.point(v), dup.point(a));
      if(d > best) { best = d; far_vertex = v; }
    }
    dup.point(a) = dup.point(far_vertex);
    SMSP_CHECK(SMSP::validate_triangle_mesh(dup).is_valid(), "duplicate positions are valid input");
    certify(dup, "dragknob with two vertices at one position");
  }

  // Polygonal input triangulated on request.
  {
    Mesh cube;
    SMSP_CHECK(SMSP::IO::read_triangle_mesh("data/bad_quads_only_cube.off", cube).status == SMSP::ERROR_NOT_TRIANGLE_MESH,
               "quads refused by default");
    const SMSP::Validation_report r = SMSP::IO::read_triangle_mesh("data/bad_quads_only_cube.off", cube, true);
    SMSP_CHECK(r.is_valid() && num_faces(cube) == 12 && num_vertices(cube) == 8, "quads triangulated: " << r.message);
    certify(cube, "triangulated cube");
    Mesh cubes;
    SMSP_CHECK(SMSP::IO::read_triangle_mesh("data/bad_nonmanifold_edge_cubes.off", cubes, true).status
                 == SMSP::ERROR_NON_MANIFOLD_EDGE, "triangulation keeps other errors");
  }

  // An iteration limit stops the solver: not converged, the last iterate in the map, certified or not.
  {
    Mesh m;
    SMSP::IO::read_triangle_mesh("data/fandisk.off", m);
    auto spm = m.add_property_map<V, Point_3>("v:smsp_sphere").first;
    // Newton alone may converge from the start, so its steps are limited too.
    SMSP::Relaxation_Newton_solver<> solver;
    solver.options().max_newton_iterations = 2;
    const SMSP::Parameterization_result r = SMSP::parameterize(
      m, spm, SMSP::nonlinear_solver(solver, CGAL::parameters::number_of_iterations(20)));
    SMSP_CHECK(r.status == SMSP::ERROR_NOT_CONVERGED && r.solver.sweeps <= 40 && r.solver.newton_iterations <= 2,
               "iteration limit: " << r.message);
    SMSP_CHECK(r.certificate.faces == num_faces(m), "a certificate of the last iterate");
    bool unit = true;
    for(V v : vertices(m))
      unit = unit && std::abs(std::sqrt(CGAL::squared_distance(spm[v], Point_3(0, 0, 0))) - 1) < 1e-12;
    SMSP_CHECK(unit, "the last iterate is on the unit sphere");
    const SMSP::Parameterization_result t = SMSP::parameterize(m, spm, CGAL::parameters::maximum_running_time(1e-3));
    SMSP_CHECK(t.status == SMSP::ERROR_NOT_CONVERGED && t.solver.cancelled, "time limit: " << t.message);
  }
  return smsp_finish();
}
